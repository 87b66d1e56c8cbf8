#include "client/commands/observe_command.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "client/commands/link_options.hpp"
#include "client/vision/image_output.hpp"
#include "client/vision/red_grid_encoder.hpp"
#include "common/atomic_file.hpp"

namespace naoxcs::client {
namespace {

struct ObserveOptions {
  std::vector<std::string> moves;
  std::string save_frame;
  bool raw_frame = false;
  bool reset = false;
  double step_rad = 0.1;
  double speed_rad_per_s = 0.05;
  int min_pixels = vision::GridConfig{}.min_pixels_per_cell;
  int timeout_ms = 10000;
  LinkOptions link{.link = "dds",
                   .backend = "sim",
                   .connect_timeout_ms = 5000,
                   .robot = {},
                   .lease_at_open = false,
                   .role = "observe"};
};

msg::Direction ParseMove(const std::string& word) {
  if (word == "up") return msg::Direction::kUp;
  if (word == "right") return msg::Direction::kRight;
  if (word == "down") return msg::Direction::kDown;
  if (word == "left") return msg::Direction::kLeft;
  throw CLI::ValidationError("--moves", "unknown move '" + word + "' (up, right, down, left)");
}

// Encodes in memory, then writes atomically (common/atomic_file.hpp), so a reader never sees
// half an image; the extension decides the image format.
void WriteImageAtomically(const std::string& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  bool encoded = false;
  try {
    encoded = cv::imencode(std::filesystem::path(path).extension().string(), image, bytes);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  if (!encoded) {
    throw std::runtime_error("cannot write " + path +
                             " (is the extension an image format, e.g. .png?)");
  }
  WriteFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

struct Observation {
  std::string move;
  msg::CameraFrame frame;
  vision::GridObservation bits;
  msg::CommandStatus status = msg::CommandStatus::kOk;
  std::string reason;
};

int RunObserve(const ObserveOptions& options, CommandContext& context) {
  std::vector<msg::Direction> moves;
  for (const auto& m : options.moves) moves.push_back(ParseMove(m));
  vision::GridConfig grid;
  grid.min_pixels_per_cell = options.min_pixels;
  const vision::RedGridEncoder encoder(grid);

  const OpenedLink opened = OpenLink(options.link, context);
  RobotLink& link = *opened.link;
  const auto timeout = std::chrono::milliseconds(options.timeout_ms);

  std::vector<Observation> observations;
  auto execute = [&](msg::HeadCommand command, std::string label) {
    command.step_rad = options.step_rad;
    command.speed_rad_per_s = options.speed_rad_per_s;
    StepResult result = link.Execute(command, timeout);
    Observation o{
        std::move(label), std::move(result.frame), {}, result.state.status, result.state.reason};
    o.bits = encoder.Encode(o.frame);
    observations.push_back(std::move(o));
  };
  if (options.reset) {
    msg::HeadCommand reset;
    reset.kind = msg::HeadCommandKind::kReset;
    execute(reset, "reset");
  } else if (auto frame = link.LatestFrame()) {
    Observation o{"start", std::move(*frame), {}, msg::CommandStatus::kOk, {}};
    o.bits = encoder.Encode(o.frame);
    observations.push_back(std::move(o));
  }
  for (std::size_t i = 0; i < moves.size(); ++i) {
    msg::HeadCommand step;
    step.kind = msg::HeadCommandKind::kStep;
    step.direction = moves[i];
    execute(step, options.moves[i]);
  }
  if (observations.empty()) {
    throw std::runtime_error("the server has published no frame yet; give --moves or --reset");
  }
  if (!options.save_frame.empty()) {
    const Observation& last = observations.back();
    const cv::Mat image = options.raw_frame ? vision::FrameToBgr(last.frame)
                                            : encoder.DebugImage(last.frame, last.bits);
    WriteImageAtomically(options.save_frame, image);
  }

  if (context.common.json) {
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& o : observations) {
      steps.push_back({{"move", o.move},
                       {"status", std::string(msg::ToString(o.status))},
                       {"reason", o.reason},
                       {"bits", o.bits.ToString()},
                       {"red_pixels", o.bits.red_pixels},
                       {"reward", vision::Reward(o.bits)},
                       {"goal", vision::IsGoal(o.bits)},
                       {"yaw_rad", o.frame.pose.yaw_rad},
                       {"pitch_rad", o.frame.pose.pitch_rad},
                       {"robot_time_s", static_cast<double>(o.frame.stamp_ns) * 1e-9},
                       {"frame_seq", o.frame.seq}});
    }
    nlohmann::json figures{{"steps", steps}, {"min_pixels", observations.back().bits.min_pixels}};
    if (const auto status = link.LatestStatus()) {
      figures["robot"] = status->robot_name;
      figures["scenario"] = status->scenario;
    }
    if (!options.save_frame.empty()) figures["saved_frame"] = options.save_frame;
    cli::PrintJson(figures);
  } else {
    std::printf("%-6s %-9s %7s %8s %8s %9s\n", "move", "bits", "reward", "yaw", "pitch", "robot_s");
    for (const auto& o : observations) {
      std::printf("%-6s %-9s %7.0f %8.3f %8.3f %9.3f%s%s\n", o.move.c_str(),
                  o.bits.ToString().c_str(), vision::Reward(o.bits), o.frame.pose.yaw_rad,
                  o.frame.pose.pitch_rad, static_cast<double>(o.frame.stamp_ns) * 1e-9,
                  vision::IsGoal(o.bits) ? "  goal" : "",
                  o.status == msg::CommandStatus::kOk
                      ? ""
                      : ("  " + std::string(msg::ToString(o.status)) + ": " + o.reason).c_str());
    }
    if (!options.save_frame.empty()) std::printf("wrote %s\n", options.save_frame.c_str());
  }
  return 0;
}

}  // namespace

void AddObserveCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<ObserveOptions>();
  CLI::App* observe = app.add_subcommand(
      "observe", "move the head and print what the robot sees: 9 bits, reward and pose");
  observe->add_option("--moves", options->moves, "head moves, e.g. left,left,up")
      ->delimiter(',')
      ->check(CLI::IsMember({"up", "right", "down", "left"}));
  observe
      ->add_option("--save-frame", options->save_frame,
                   "write the last frame with the grid overlay to this image file (.png)")
      ->check(vision::ImageFileToWrite());
  observe->add_flag("--raw-frame", options->raw_frame,
                    "with --save-frame, write the camera image without the overlay");
  observe->add_flag("--reset", options->reset, "move the head to (0, 0) first");
  observe->add_option("--step-rad", options->step_rad, "size of each head step (rad)")
      ->check(CLI::Range(0.001, 1.0))
      ->capture_default_str();
  observe->add_option("--speed", options->speed_rad_per_s, "head speed (rad/s)")
      ->check(CLI::Range(0.01, 8.0))
      ->capture_default_str();
  observe
      ->add_option("--min-pixels", options->min_pixels,
                   "the threshold M: red pixels a cell needs (at 320x240; scaled with size)")
      ->check(CLI::Range(0, 8533))
      ->capture_default_str();
  observe->add_option("--timeout-ms", options->timeout_ms, "longest wait for one answer")
      ->check(CLI::Range(1, 600000))
      ->capture_default_str();
  AddLinkOptions(*observe, options->link, LinkKinds::kDdsOnly);
  observe->callback([options, &context] {
    context.run = [options, &context] { return RunObserve(*options, context); };
  });
}

}  // namespace naoxcs::client
