#include "sim/simulated_robot.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/scenario_file.hpp"

namespace naoxcs::sim {

namespace {

// Distinct streams for rendering noise and for randomized changes, both from the one seed.
constexpr std::uint64_t kChangeStream = 0x5851f42d4c957f2dull;

std::string Fixed(double v) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  out << v;
  return out.str();
}

}  // namespace

void SimulatedRobotConfig::Validate() const {
  std::ostringstream errors;
  try {
    camera.Validate();
  } catch (const std::invalid_argument& e) {
    errors << " camera: " << e.what() << ";";
  }
  try {
    head.Validate();
  } catch (const std::invalid_argument& e) {
    errors << " head: " << e.what() << ";";
  }
  if (!std::isfinite(frame_rate_hz) || frame_rate_hz <= 0.0 || frame_rate_hz > 1000.0) {
    errors << " frame_rate_hz=" << frame_rate_hz << " (must be in (0, 1000]);";
  }
  const std::string text = errors.str();
  if (!text.empty()) {
    throw std::invalid_argument("invalid SimulatedRobotConfig:" + text.substr(0, text.size() - 1));
  }
}

SimulatedRobot::SimulatedRobot(SimulatedRobotConfig config, Scenario scenario)
    : config_((config.Validate(), config)),
      head_(config_.head),
      world_(std::move(scenario)),
      renderer_(config_.camera, config_.seed),
      change_rng_(config_.seed ^ kChangeStream),
      frame_period_ns_(std::llround(1e9 / config_.frame_rate_hz)) {}

MoveOutcome SimulatedRobot::Step(msg::Direction direction) {
  const msg::HeadPose target = SimulatedHead::StepFrom(pose(), direction, config_.head.step_rad);
  return MoveTo(target, config_.head.speed_rad_per_s);
}

MoveOutcome SimulatedRobot::MoveTo(const msg::HeadPose& target, double speed_rad_per_s) {
  const MoveOutcome outcome = head_.BeginMove(target, speed_rad_per_s, clock_.now_ns());
  clock_.AdvanceTo(outcome.end_ns);
  return outcome;
}

MoveOutcome SimulatedRobot::Reset() {
  return MoveTo({0.0, 0.0}, config_.head.speed_rad_per_s);
}

msg::CameraFrame SimulatedRobot::Capture() {
  clock_.Advance(frame_period_ns_);
  msg::CameraFrame frame;
  frame.seq = ++frame_seq_;
  frame.stamp_ns = clock_.now_ns();
  frame.width = static_cast<std::uint32_t>(config_.camera.width);
  frame.height = static_cast<std::uint32_t>(config_.camera.height);
  frame.encoding = msg::PixelEncoding::kBgr8;
  frame.step_bytes = frame.width * 3;
  frame.pose = pose();
  frame.pixels.resize(static_cast<std::size_t>(frame.step_bytes) * frame.height);
  renderer_.RenderInto(world_, frame.pose, frame.stamp_ns, frame.pixels.data(), frame.step_bytes);
  return frame;
}

cv::Mat SimulatedRobot::RenderAt(const msg::HeadPose& pose) {
  return renderer_.Render(world_, pose, clock_.now_ns());
}

std::string SimulatedRobot::ApplyChange(const msg::EnvironmentChange& change) {
  switch (change.kind) {
    case msg::EnvironmentChangeKind::kMoveTarget:
      world_.MoveTarget(change.yaw_rad, change.pitch_rad);
      return "moved the target to yaw " + Fixed(change.yaw_rad) + " rad, pitch " +
             Fixed(change.pitch_rad) + " rad";
    case msg::EnvironmentChangeKind::kRotateBody:
      world_.RotateBody(change.yaw_rad);
      return "rotated the body by " + Fixed(change.yaw_rad) + " rad (now " +
             Fixed(world_.body_yaw_rad()) + " rad)";
    case msg::EnvironmentChangeKind::kScenario: {
      Scenario next;
      try {
        next = LoadNamedScenario(change.scenario);
      } catch (const ScenarioError& e) {
        throw std::invalid_argument(e.what());
      }
      const std::string name = next.name;
      world_.SetScenario(std::move(next));
      return "switched to scenario " + name;
    }
    case msg::EnvironmentChangeKind::kRandomize: {
      if (world_.has_photo()) {
        throw std::logic_error("the world is a photograph: its target cannot be moved");
      }
      // Uniform within the paper's movement boundary [-0.5, 0.5]^2, away from the start view's
      // centre cell so a trial from (0, 0) does not begin at the goal.
      std::mt19937_64 rng(change.seed != 0 ? change.seed : change_rng_());
      std::uniform_real_distribution<double> angle(-0.5, 0.5);
      double yaw = 0.0;
      double pitch = 0.0;
      do {
        yaw = angle(rng);
        pitch = angle(rng);
      } while (std::abs(yaw) < 0.3 && std::abs(pitch) < 0.25);
      world_.MoveTarget(yaw, pitch);
      return "randomized the target to yaw " + Fixed(yaw) + " rad, pitch " + Fixed(pitch) +
             " rad (seed " + std::to_string(change.seed) + ")";
    }
  }
  throw std::invalid_argument("unknown environment change kind");
}

}  // namespace naoxcs::sim
