// The shipped scenarios: each parses, and its solution is exactly as long as the shortest way to
// the goal. A scenario shows the target at the start pose (so the 9 bits carry information from
// the first step) unless its file says `start = hidden`: then not a single red pixel is in view.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <utility>
#include <vector>

#include "client/vision/red_grid_encoder.hpp"
#include "sim/scenario_file.hpp"
#include "sim/simulated_robot.hpp"

namespace naoxcs::sim {
namespace {

int RedPixels(const vision::GridObservation& o) {
  int total = 0;
  for (const int n : o.red_pixels) total += n;
  return total;
}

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
    if (scenario.start == StartView::kHidden) {
      // Not one red pixel, not merely fewer than M in every cell (the file's margins keep the
      // target's nearest edge 0.07 rad or more outside the image: docs/scenarios.md).
      EXPECT_EQ(vision::Reward(start), 0.0)
          << GetParam() << " at " << width << "px: " << Counts(start);
      EXPECT_EQ(RedPixels(start), 0)
          << GetParam() << " at " << width
          << "px: the target should be out of view at (0, 0): " << Counts(start);
    } else {
      EXPECT_GT(vision::Reward(start), 0.0)
          << GetParam() << " at " << width
          << "px: the target should be at least partly in view at (0, 0): " << Counts(start);
    }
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

TEST(ShippedScenariosTest, IncludeHiddenStartWorlds) {
  const auto hidden_four_up = LoadScenario("hidden-four-up");
  EXPECT_EQ(hidden_four_up.start, StartView::kHidden);
  EXPECT_EQ(hidden_four_up.solution, std::vector<msg::Direction>(4, msg::Direction::kUp));
  EXPECT_EQ(LoadScenario("hidden-up-left").start, StartView::kHidden);
  EXPECT_EQ(LoadScenario("hidden-down-right").start, StartView::kHidden);
  EXPECT_EQ(LoadScenario("two-left").start, StartView::kVisible);
}

// The relearn pair: what one world teaches misleads in the other. Following one's solution in
// the other never shows a single red pixel, so the old moves only lead away from the new goal.
TEST(ShippedScenariosTest, HiddenRelearnPairMisleads) {
  const Scenario up_left = LoadScenario("hidden-up-left");
  const Scenario down_right = LoadScenario("hidden-down-right");
  const vision::RedGridEncoder encoder;
  for (const auto& [learned, changed] :
       {std::pair{&up_left, &down_right}, std::pair{&down_right, &up_left}}) {
    SimulatedRobotConfig config;
    config.seed = 7;
    SimulatedRobot robot(config, *changed);
    for (const auto d : learned->solution) {
      robot.Step(d);
      const auto o = encoder.Encode(robot.Capture());
      EXPECT_EQ(RedPixels(o), 0) << learned->name << "'s solution in " << changed->name
                                 << " at (yaw " << robot.pose().yaw_rad << ", pitch "
                                 << robot.pose().pitch_rad << "): " << Counts(o);
    }
  }
}

}  // namespace
}  // namespace naoxcs::sim
