#include "server/backends/sim_backend.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/log.hpp"
#include "common/world_image_scenario.hpp"
#include "sim/scenario_file.hpp"
#include "sim/world_image.hpp"

namespace naoxcs::server {
namespace {

sim::SimulatedRobotConfig ConfigFrom(const BackendOptions& options) {
  options.camera.Validate();
  options.sim.Validate();
  sim::SimulatedRobotConfig config;
  config.camera.width = options.camera.width;
  config.camera.height = options.camera.height;
  config.frame_rate_hz = options.camera.frame_rate_hz;
  config.seed = options.sim.seed;
  try {
    config.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("sim backend: ") + e.what());
  }
  return config;
}

sim::Scenario ScenarioFrom(const BackendOptions& options) {
  try {
    return sim::LoadScenario(options.sim.scenario);
  } catch (const sim::ScenarioError& e) {
    throw std::invalid_argument(std::string("sim backend: ") + e.what());
  }
}

std::string Seconds(std::int64_t ns) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  out << static_cast<double>(ns) * 1e-9 << " s";
  return out.str();
}

}  // namespace

SimBackend::SimBackend(const BackendOptions& options)
    : sim_(options.sim), robot_(ConfigFrom(options), ScenarioFrom(options)) {
  if (!options.sim.world_image.empty()) {
    try {
      photo_ = sim::LoadWorldImage(options.sim.world_image);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(std::string("sim backend: cannot use the world image: ") +
                                  e.what());
    }
    robot_.world().SetPhoto(photo_, sim::PanoramaBackground::kDefaultSpanRad,
                            options.sim.world_image);
  }
  NAOXCS_LOG(kInfo, "sim backend: " << (robot_.world().has_photo()
                                            ? "world image " + options.sim.world_image
                                            : "scenario " + robot_.world().scenario().name)
                                    << ", " << options.camera.width << "x" << options.camera.height
                                    << ", seed " << options.sim.seed << ", realtime factor "
                                    << options.sim.realtime_factor);
}

std::uint32_t SimBackend::capabilities() const {
  return msg::kCapSimulatedClock | msg::kCapAppliesEnvironmentChanges;
}

HeadLimits SimBackend::limits() const {
  const sim::HeadConfig& head = robot_.head().config();
  HeadLimits limits;
  limits.yaw_min_rad = head.yaw_min_rad;
  limits.yaw_max_rad = head.yaw_max_rad;
  limits.pitch_min_rad = head.pitch_min_rad;
  limits.pitch_max_rad = head.pitch_max_rad;
  return limits;
}

msg::ClockMode SimBackend::clock_mode() const {
  return sim_.realtime_factor > 0.0 ? msg::ClockMode::kSimulatedPaced
                                    : msg::ClockMode::kSimulatedFast;
}

void SimBackend::Start() {
  if (started_) throw std::logic_error("sim backend started twice");
  started_ = true;
  wall_start_ = std::chrono::steady_clock::now();
  sim_start_ns_ = robot_.now_ns();
}

void SimBackend::Stop() {
  started_ = false;
}

void SimBackend::Pace() {
  if (sim_.realtime_factor <= 0.0 || !started_) return;
  const double wall_s =
      static_cast<double>(robot_.now_ns() - sim_start_ns_) * 1e-9 / sim_.realtime_factor;
  const auto until = wall_start_ + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                       std::chrono::duration<double>(wall_s));
  std::unique_lock lock(pace_mutex_);
  pace_wake_.wait_until(lock, until, [this] { return interrupted_; });
}

void SimBackend::Interrupt() {
  {
    std::lock_guard lock(pace_mutex_);
    interrupted_ = true;
  }
  pace_wake_.notify_all();
}

void SimBackend::MoveHeadTo(const msg::HeadPose& target, double speed_rad_per_s) {
  robot_.MoveTo(target, speed_rad_per_s);
  Pace();
}

std::optional<msg::CameraFrame> SimBackend::CaptureFrame(std::int64_t not_before_ns,
                                                         std::chrono::milliseconds /*timeout*/) {
  // A simulated camera always has a frame: it is rendered on demand, never older than asked.
  robot_.clock().AdvanceTo(not_before_ns);
  msg::CameraFrame frame = robot_.Capture();
  Pace();
  return frame;
}

void SimBackend::Say(std::string_view text) {
  NAOXCS_LOG(kInfo, "simulated robot says: " << text);
  spoken_.emplace_back(text);
}

ChangeResult SimBackend::ApplyEnvironmentChange(const msg::EnvironmentChange& change) {
  if (change.kind == msg::EnvironmentChangeKind::kScenario &&
      change.scenario == msg::kWorldImageScenario) {
    if (photo_.empty()) {
      return {msg::ChangeOutcome::kRejected,
              "this sim backend has no world image (start it with --world-image FILE)"};
    }
    sim::World& world = robot_.world();
    world.RotateBody(-world.body_yaw_rad());
    world.SetPhoto(photo_, sim::PanoramaBackground::kDefaultSpanRad, sim_.world_image);
    return {msg::ChangeOutcome::kApplied, "back to the world image " + sim_.world_image +
                                              " at robot time " + Seconds(robot_.now_ns())};
  }
  try {
    const std::string detail = robot_.ApplyChange(change);
    return {msg::ChangeOutcome::kApplied, detail + " at robot time " + Seconds(robot_.now_ns())};
  } catch (const std::exception& e) {
    return {msg::ChangeOutcome::kRejected, e.what()};
  }
}

}  // namespace naoxcs::server
