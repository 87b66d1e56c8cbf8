#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

/// The domain messages naoxcs exchanges between its processes, as plain C++ value types.
///
/// These mirror the IDL topic types in idl/ but own their memory; the conversion to and from the
/// generated C structs lives in one place (common/dds/conversion.cpp). Units are SI and written
/// into the field names. Robot time is nanoseconds on the robot's clock: the simulated clock for
/// the sim backend, the robot's own clock for a real one.
namespace naoxcs::msg {

enum class PixelEncoding : std::uint8_t { kBgr8 = 0, kRgb8 = 1 };

/// Head joint angles. Positive yaw turns the head to the robot's left, positive pitch tilts it down
/// (NAO's joint conventions).
struct HeadPose {
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
  friend bool operator==(const HeadPose&, const HeadPose&) = default;
};

/// One camera image. `answers_command_seq` is the seq of the last head command whose motion had
/// completed when the image was captured (0 before any command): the lockstep client waits for the
/// first frame that answers its command.
struct CameraFrame {
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  PixelEncoding encoding = PixelEncoding::kBgr8;
  std::uint32_t step_bytes = 0;  ///< bytes per image row
  HeadPose pose;                 ///< head pose at capture
  std::uint64_t answers_command_seq = 0;
  std::vector<std::uint8_t> pixels;
  friend bool operator==(const CameraFrame&, const CameraFrame&) = default;
};

enum class HeadCommandKind : std::uint8_t {
  kStep = 0,       ///< move `step_rad` in `direction`
  kSetAngles = 1,  ///< move to `target`
  kReset = 2,      ///< move to (0, 0)
  kHalt = 3,       ///< stop at once wherever the head is (emergency stop)
};

/// The paper's four head moves, in its action coding (00 up, 01 right, 10 down, 11 left).
enum class Direction : std::uint8_t { kUp = 0, kRight = 1, kDown = 2, kLeft = 3 };

struct HeadCommand {
  std::uint64_t seq = 0;  ///< > 0, increasing per client
  HeadCommandKind kind = HeadCommandKind::kStep;
  Direction direction = Direction::kUp;
  double step_rad = 0.1;
  double speed_rad_per_s = 0.05;
  HeadPose target;  ///< for kSetAngles
  /// The controlling client's session (its lease); 0 is never a session.
  std::uint64_t session_id = 0;
  friend bool operator==(const HeadCommand&, const HeadCommand&) = default;
};

enum class CommandStatus : std::uint8_t {
  kOk = 0,
  kClamped = 1,   ///< executed, but the target was limited to the joint range
  kRejected = 2,  ///< not executed; `reason` says why
};

struct HeadState {
  std::int64_t stamp_ns = 0;
  HeadPose pose;
  bool moving = false;
  std::uint64_t last_command_seq = 0;  ///< the command this state reports on
  CommandStatus status = CommandStatus::kOk;
  std::string reason;  ///< empty when status is kOk
  friend bool operator==(const HeadState&, const HeadState&) = default;
};

struct Speech {
  std::uint64_t seq = 0;
  std::string text;
  friend bool operator==(const Speech&, const Speech&) = default;
};

enum class EnvironmentChangeKind : std::uint8_t {
  kMoveTarget = 0,  ///< put the target at direction (yaw_rad, pitch_rad) from the robot
  kRotateBody = 1,  ///< turn the robot's body by yaw_rad (the paper's way of changing the task)
  kScenario = 2,    ///< switch to the scenario named `scenario`
  kRandomize = 3,   ///< move the target to a random direction drawn with `seed`
};

struct EnvironmentChange {
  std::uint64_t seq = 0;
  EnvironmentChangeKind kind = EnvironmentChangeKind::kMoveTarget;
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
  std::string scenario;
  std::uint64_t seed = 0;
  friend bool operator==(const EnvironmentChange&, const EnvironmentChange&) = default;
};

enum class ClockMode : std::uint8_t {
  kSimulatedFast = 0,   ///< simulated clock, runs as fast as the client asks
  kSimulatedPaced = 1,  ///< simulated clock paced against wall time by a realtime factor
  kRobot = 2,           ///< a real robot's clock
};

enum class ChangeOutcome : std::uint8_t {
  kNone = 0,             ///< no change requested yet
  kApplied = 1,          ///< the backend applied it
  kOperatorMustAct = 2,  ///< a real robot: a person must make the change and confirm
  kRejected = 3,         ///< invalid or unsupported; see the reason
};

/// Capability bits of a backend, as published in ServerStatus::capabilities.
enum Capability : std::uint32_t {
  kCapSimulatedClock = 1u << 0,
  kCapAppliesEnvironmentChanges = 1u << 1,
  kCapSpeech = 1u << 2,
  kCapStreaming = 1u << 3,  ///< frames arrive at the camera rate whether asked for or not
};

struct ServerStatus {
  std::string backend;
  std::uint32_t capabilities = 0;
  ClockMode clock_mode = ClockMode::kSimulatedFast;
  double realtime_factor = 0.0;  ///< 0 for as fast as possible
  std::int64_t robot_time_ns = 0;
  std::uint64_t frames_published = 0;
  std::uint64_t commands_received = 0;
  std::uint64_t commands_rejected = 0;
  std::uint64_t commands_clamped = 0;
  std::uint64_t malformed_messages = 0;
  std::uint64_t last_change_seq = 0;
  ChangeOutcome last_change_outcome = ChangeOutcome::kNone;
  std::string last_change_detail;  ///< what was applied, or why not
  std::int64_t last_change_robot_time_ns = 0;
  std::string robot_name;    ///< unique on the domain; the DDS partition of the robot's topics
  bool busy = false;         ///< a controlling client holds the lease
  std::string lease_holder;  ///< Lease::holder of that client, empty when free
  std::string scenario;      ///< the sim's current scenario, empty for other backends
  std::string host;          ///< where the server runs: "host pid N"
  std::uint64_t commands_unleased = 0;      ///< from a session that does not hold the lease
  std::uint64_t commands_out_of_order = 0;  ///< seq not above the session's last one
  std::uint64_t commands_rate_limited = 0;  ///< dropped beyond the command rate bound
  std::uint64_t texts_too_long = 0;         ///< speech or scenario names over the limit
  std::uint64_t samples_rejected = 0;       ///< Cyclone's sample-rejected count on our readers
  std::uint64_t samples_lost = 0;           ///< Cyclone's sample-lost count on our readers
  /// Drawn once (random, non-zero) when the server starts: a client that sees it change knows
  /// the server restarted.
  std::uint64_t incarnation = 0;
  /// Backends driving a robot through a driver process (naoqi-ros2): "present", or "missing: "
  /// and which topics are missing. Empty for backends without one.
  std::string driver;
  friend bool operator==(const ServerStatus&, const ServerStatus&) = default;
};

/// A controlling client's claim on a robot (naoxcs/lease): one instance per session, alive as
/// long as the client's writer is.
struct Lease {
  std::uint64_t session_id = 0;
  std::string holder;  ///< who: "experiment on host pid N session 0x..."
  friend bool operator==(const Lease&, const Lease&) = default;
};

/// One finished trial, published by the learning client for consoles and loggers.
struct LearningProgress {
  std::string experiment;  ///< e.g. "table2/consistent-paper"
  std::uint32_t run = 0;
  std::uint32_t trial = 0;
  bool exploit = false;
  bool reached_goal = false;
  std::uint32_t steps = 0;
  double payoff = 0.0;
  std::uint32_t macro_population = 0;
  std::uint32_t micro_population = 0;
  double robot_seconds = 0.0;
  std::string framework_state;  ///< e.g. "learning", "learned", "relearning"
  friend bool operator==(const LearningProgress&, const LearningProgress&) = default;
};

/// The pose one step of `step_rad` from `pose` in `direction`, in NAO's conventions: up is
/// pitch - step, down pitch + step, left yaw + step, right yaw - step. Not limited to any range.
HeadPose StepPose(const HeadPose& pose, Direction direction, double step_rad);

std::string_view ToString(HeadCommandKind kind);
std::string_view ToString(Direction direction);
std::string_view ToString(CommandStatus status);
std::string_view ToString(EnvironmentChangeKind kind);
std::string_view ToString(ClockMode mode);
std::string_view ToString(ChangeOutcome outcome);
std::string_view ToString(PixelEncoding encoding);

}  // namespace naoxcs::msg
