#include "server/command_executor.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
#include <thread>

#include "common/config_checker.hpp"
#include "common/log.hpp"
#include "server/command_validator.hpp"

namespace naoxcs::server {

void ExecutorOptions::Validate() const {
  ConfigChecker check;
  check.AtLeast("motion_margin_ms", static_cast<double>(motion_margin.count()), 0);
  check.AtLeast("frame_timeout_ms", static_cast<double>(frame_timeout.count()), 0, true);
  check.AtLeast("realtime_factor", realtime_factor, 0);
  check.ThrowIfAny("invalid command core options");
}

CommandExecutor::CommandExecutor(RobotBackend& backend, ExecutorOptions options)
    : backend_(backend), options_(options), limits_(backend.limits()) {
  options_.Validate();
  status_.backend = std::string(backend.name());
  status_.capabilities = backend.capabilities();
  status_.clock_mode = backend.clock_mode();
  status_.realtime_factor = options.realtime_factor;
}

CommandExecutor::~CommandExecutor() {
  try {
    StopBackend();
  } catch (const std::exception& e) {
    NAOXCS_LOG(kError, "stopping backend '" << backend_.name() << "' failed: " << e.what());
  }
}

void CommandExecutor::StartBackend() {
  if (backend_started_) return;
  backend_.Start();
  backend_started_ = true;
}

void CommandExecutor::StopBackend() {
  if (!backend_started_) return;
  backend_started_ = false;
  backend_.Stop();
}

CommandOutcome CommandExecutor::Execute(const msg::HeadCommand& command) {
  ++status_.commands_received;
  const HeadReading before = backend_.ReadHead();
  const Validation verdict = ValidateCommand(command, before.pose, limits_);
  if (verdict.status == msg::CommandStatus::kRejected) {
    ++status_.commands_rejected;
    NAOXCS_LOG(kWarn, "rejected command " << command.seq << ": " << verdict.reason);
    return Answer(command.seq, verdict.status, verdict.reason);
  }
  if (verdict.status == msg::CommandStatus::kClamped) {
    ++status_.commands_clamped;
    NAOXCS_LOG(kDebug, "clamped command " << command.seq << ": " << verdict.reason);
  }
  msg::CommandStatus status = verdict.status;
  std::string reason = verdict.reason;
  try {
    if (command.kind == msg::HeadCommandKind::kHalt) {
      backend_.HaltHead();
    } else {
      NAOXCS_LOG(kDebug, "command " << command.seq << ": moving to yaw " << verdict.target.yaw_rad
                                    << ", pitch " << verdict.target.pitch_rad << " at "
                                    << verdict.speed_rad_per_s << " rad/s");
      backend_.MoveHeadTo(verdict.target, verdict.speed_rad_per_s);
      // A move that ended short of its target is reported, never passed off as arrived.
      if (std::string note = WaitForMotion(before.pose, verdict.target, verdict.speed_rad_per_s);
          !note.empty()) {
        NAOXCS_LOG(kWarn, "command " << command.seq << ": " << note);
        status = msg::CommandStatus::kClamped;
        reason += (reason.empty() ? "" : "; ") + note;
      }
    }
  } catch (const std::exception& e) {
    // The robot refused or failed the move: the client still gets its answer, with the reason.
    ++status_.commands_rejected;
    NAOXCS_LOG(kError, "backend failed command " << command.seq << ": " << e.what());
    return Answer(command.seq, msg::CommandStatus::kRejected,
                  std::string("backend failed: ") + e.what());
  }
  last_seq_ = command.seq;
  return Answer(command.seq, status, std::move(reason));
}

CommandOutcome CommandExecutor::Snapshot() {
  return Answer(last_seq_, msg::CommandStatus::kOk, {});
}

std::string CommandExecutor::WaitForMotion(const msg::HeadPose& from, const msg::HeadPose& to,
                                           double speed) {
  if (!backend_.ReadHead().moving) {
    return backend_.LastMoveNote();  // a synchronous backend has already arrived
  }
  const double distance =
      std::max(std::abs(to.yaw_rad - from.yaw_rad), std::abs(to.pitch_rad - from.pitch_rad));
  const auto nominal = std::chrono::duration<double>(distance / speed);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(nominal) +
                        options_.motion_margin;
  // A streaming robot reports joint states at its own rate; poll it at a few milliseconds.
  while (backend_.ReadHead().moving) {
    if (interrupted_.load()) {
      backend_.HaltHead();
      return "interrupted: the server is stopping";
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      backend_.HaltHead();
      std::ostringstream note;
      note << "halted: head still moving after the nominal " << nominal.count() << " s plus margin";
      return note.str();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return backend_.LastMoveNote();
}

void CommandExecutor::Interrupt() {
  interrupted_.store(true);
  backend_.Interrupt();
}

CommandOutcome CommandExecutor::Answer(std::uint64_t seq, msg::CommandStatus status,
                                       std::string reason) {
  CommandOutcome outcome;
  const std::int64_t settled_ns = backend_.NowNs();
  outcome.frame = backend_.CaptureFrame(settled_ns, options_.frame_timeout);
  const HeadReading reading = backend_.ReadHead();
  outcome.state.stamp_ns = backend_.NowNs();
  outcome.state.pose = reading.pose;
  outcome.state.moving = reading.moving;
  outcome.state.last_command_seq = seq;
  outcome.state.status = status;
  outcome.state.reason = std::move(reason);
  if (outcome.frame) {
    outcome.frame->answers_command_seq = seq;
  } else {
    NAOXCS_LOG(kError, "no camera frame within " << options_.frame_timeout.count()
                                                 << " ms for command " << seq);
  }
  return outcome;
}

msg::ChangeOutcome CommandExecutor::ApplyEnvironmentChange(const msg::EnvironmentChange& change) {
  ChangeResult result;
  try {
    result = backend_.ApplyEnvironmentChange(change);
  } catch (const std::exception& e) {
    result = ChangeResult{msg::ChangeOutcome::kRejected, e.what()};
  }
  status_.last_change_seq = change.seq;
  status_.last_change_outcome = result.outcome;
  status_.last_change_detail = result.detail;
  status_.last_change_robot_time_ns = backend_.NowNs();
  NAOXCS_LOG(kInfo, "environment change " << change.seq << " (" << msg::ToString(change.kind)
                                          << "): " << msg::ToString(result.outcome) << ", "
                                          << result.detail);
  return result.outcome;
}

void CommandExecutor::Say(const msg::Speech& speech) {
  backend_.Say(speech.text);
}

msg::ServerStatus CommandExecutor::Status() {
  status_.robot_time_ns = backend_.NowNs();
  status_.driver = backend_.DriverStatus();
  return status_;
}

}  // namespace naoxcs::server
