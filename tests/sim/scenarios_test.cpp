// The shipped scenarios: each parses, and its solution is exactly as long as the shortest way to
// the goal, with the target in view from the start so the 9 bits carry information.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "client/vision/red_grid_encoder.hpp"
#include "sim/scenario_file.hpp"
#include "sim/simulated_robot.hpp"

namespace naoxcs::sim {
namespace {

std::string Counts(const vision::GridObservation& o) {
  std::ostringstream out;
  out << o.ToString() << " [";
  for (int i = 0; i < 9; ++i) out << (i ? " " : "") << o.red_pixels[static_cast<std::size_t>(i)];
  out << "]";
  return out.str();
}

class ShippedScenarioTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenarioTest, SolutionIsTheShortestWayToTheGoal) {
  const Scenario scenario = LoadScenario(GetParam());
  ASSERT_FALSE(scenario.solution.empty()) << GetParam() << " has no solution line";
  for (const int width : {320, 640}) {
    SimulatedRobotConfig config;
    config.camera.width = width;
    config.camera.height = width * 3 / 4;
    config.seed = 7;
    SimulatedRobot robot(config, scenario);
    const vision::RedGridEncoder encoder;
    const int n = static_cast<int>(scenario.solution.size());
    // Every pose of the step lattice closer than n steps to (0, 0) must not be a goal (checked at
    // the paper's resolution; 640x480 follows the solution path only, to keep the test fast).
    for (int i = -n; i <= n && width == 320; ++i) {
      for (int j = -n; j <= n; ++j) {
        if (std::abs(i) + std::abs(j) >= n) continue;
        const msg::HeadPose pose{0.1 * i, 0.1 * j};
        const auto o = encoder.Encode(robot.RenderAt(pose));
        EXPECT_FALSE(vision::IsGoal(o))
            << GetParam() << " at " << width << "px: pose (yaw " << pose.yaw_rad << ", pitch "
            << pose.pitch_rad << ") is a goal after only " << std::abs(i) + std::abs(j)
            << " steps: " << Counts(o);
      }
    }
    // Following the solution step by step: no goal before the end, the goal at the end.
    const auto start = encoder.Encode(robot.Capture());
    EXPECT_GT(vision::Reward(start), 0.0)
        << GetParam()
        << ": the target should be at least partly in view at (0, 0): " << Counts(start);
    for (int k = 0; k < n; ++k) {
      robot.Step(scenario.solution[static_cast<std::size_t>(k)]);
      const auto o = encoder.Encode(robot.Capture());
      if (k + 1 < n) {
        EXPECT_FALSE(vision::IsGoal(o)) << GetParam() << ": goal after step " << k + 1;
      } else {
        EXPECT_TRUE(vision::IsGoal(o))
            << GetParam() << " at " << width << "px: no goal after the solution: " << Counts(o);
        EXPECT_EQ(vision::Reward(o), 1000.0);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedScenarioTest, ::testing::ValuesIn(ListScenarios()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (auto& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

TEST(ShippedScenariosTest, IncludeThePapersTasks) {
  const auto names = ListScenarios();
  for (const char* required : {"two-left", "two-up-two-left", "three-right"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  }
  EXPECT_EQ(LoadScenario("two-left").solution.size(), 2u);
  EXPECT_EQ(LoadScenario("two-up-two-left").solution.size(), 4u);
  EXPECT_EQ(LoadScenario("three-right").solution.size(), 3u);
}

}  // namespace
}  // namespace naoxcs::sim
