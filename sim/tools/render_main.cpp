// naoxcs-sim-render: renders what the simulated head sees in a scenario at given poses, writes
// the images and prints the 9 bits, so a scenario can be looked at and checked by a person.
#include <CLI/CLI.hpp>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "client/vision/image_output.hpp"
#include "client/vision/red_grid_encoder.hpp"
#include "client/vision/vision_options.hpp"
#include "common/cli.hpp"
#include "common/cli_checks.hpp"
#include "sim/scenario_file.hpp"
#include "sim/simulated_robot.hpp"
#include "sim/world_image.hpp"

namespace {

struct Options {
  naoxcs::cli::CommonOptions common;
  std::string scenario;
  std::string world_image;
  std::vector<std::string> moves;
  std::string out;
  int width = 320;
  int height = 240;
  std::uint64_t seed = 1;
  bool debug = false;
  bool list = false;
  naoxcs::vision::VisionOptions vision;
};

naoxcs::msg::Direction ParseDirection(const std::string& word) {
  if (word == "up") return naoxcs::msg::Direction::kUp;
  if (word == "right") return naoxcs::msg::Direction::kRight;
  if (word == "down") return naoxcs::msg::Direction::kDown;
  if (word == "left") return naoxcs::msg::Direction::kLeft;
  throw std::invalid_argument("unknown move '" + word + "' (up, right, down, left)");
}

int RunRender(const Options& options) {
  using namespace naoxcs;
  if (options.list) {
    for (const auto& name : sim::ListScenarios()) {
      const auto s = sim::LoadScenario(name);
      std::cout << name << "\t" << s.solution.size() << " steps\t" << s.description << "\n";
    }
    return 0;
  }
  std::vector<msg::Direction> moves;
  for (const auto& m : options.moves) moves.push_back(ParseDirection(m));
  sim::SimulatedRobotConfig config;
  config.camera.width = options.width;
  config.camera.height = options.height;
  config.seed = options.seed;
  sim::SimulatedRobot robot(config, sim::LoadScenario(options.scenario));
  if (!options.world_image.empty()) {
    const cv::Mat photo = sim::LoadWorldImage(options.world_image);
    robot.world().SetPhoto(photo, sim::PanoramaBackground::kDefaultSpanRad, options.world_image);
  }
  const vision::RedGridEncoder encoder(options.vision.Resolve());
  nlohmann::json steps = nlohmann::json::array();
  msg::CameraFrame frame = robot.Capture();
  auto report = [&](const std::string& move) {
    const auto o = encoder.Encode(frame);
    steps.push_back({{"move", move},
                     {"yaw_rad", frame.pose.yaw_rad},
                     {"pitch_rad", frame.pose.pitch_rad},
                     {"bits", o.ToString()},
                     {"reward", vision::Reward(o)},
                     {"robot_time_s", frame.stamp_ns * 1e-9}});
    if (!options.common.json) {
      std::cout << (move.empty() ? "start" : move) << "\tyaw " << frame.pose.yaw_rad << "\tpitch "
                << frame.pose.pitch_rad << "\t" << o.ToString() << "\treward " << vision::Reward(o)
                << "\n";
    }
    return o;
  };
  auto observation = report("");
  for (std::size_t i = 0; i < moves.size(); ++i) {
    robot.Step(moves[i]);
    frame = robot.Capture();
    observation = report(options.moves[i]);
  }
  if (!options.out.empty()) {
    const cv::Mat bgr = vision::FrameToBgr(frame);
    const cv::Mat image = options.debug ? encoder.DebugImage(bgr, observation) : bgr;
    bool written = false;
    try {
      written = cv::imwrite(options.out, image);
    } catch (const cv::Exception&) {
      written = false;  // OpenCV's own text names its source lines, not the problem
    }
    if (!written) throw std::runtime_error("cannot write " + options.out);
  }
  if (options.common.json)
    cli::PrintJson({{"scenario", robot.world().scenario().name}, {"steps", steps}});
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Renders the simulated NAO camera view of a scenario after head moves",
               "naoxcs-sim-render"};
  Options options;
  naoxcs::cli::AddCommonOptions(app, options.common);
  app.add_option("--scenario", options.scenario, "scenario name or file (default: two-left)");
  app.add_option("--world-image", options.world_image, "a photograph wrapped around the robot")
      ->check(naoxcs::cli::RegularFile());
  app.add_option("--moves", options.moves, "head moves from (0, 0): up, right, down, left")
      ->delimiter(',')
      ->check(CLI::IsMember({"up", "right", "down", "left"}));
  app.add_option("--out", options.out, "write the last frame to this image file")
      ->check(naoxcs::vision::ImageFileToWrite());
  app.add_flag("--debug", options.debug, "write the vision debug picture (mask and grid) instead");
  app.add_option("--width", options.width, "image width")->check(CLI::Range(3, 4096));
  app.add_option("--height", options.height, "image height")->check(CLI::Range(3, 4096));
  app.add_option("--seed", options.seed, "seed of noise and flicker");
  app.add_flag("--list", options.list, "list the shipped scenarios and exit");
  options.vision.AddTo(app);
  return naoxcs::cli::Run(app, argc, argv, options.common, [&] { return RunRender(options); });
}
