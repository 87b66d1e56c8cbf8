#include "client/link/dds_robot_link.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "client/link/robot_selection.hpp"
#include "client/link/session_identity.hpp"
#include "common/config_checker.hpp"
#include "common/log.hpp"

namespace naoxcs::client {
namespace {

// How often a wait wakes to check on the server even when nothing arrives.
constexpr std::chrono::milliseconds kHealthPeriod{50};

std::string Ms(std::chrono::milliseconds ms) {
  return std::to_string(ms.count()) + " ms";
}

}  // namespace

void DdsLinkOptions::Validate() const {
  ConfigChecker check;
  check.AtLeast("connect_timeout_ms", static_cast<double>(connect_timeout.count()), 0, true);
  check.ThrowIfAny("invalid DDS link options");
}

namespace {

const DdsLinkOptions& Validated(const DdsLinkOptions& options) {
  options.Validate();
  return options;
}

}  // namespace

DdsRobotLink::DdsRobotLink(DdsLinkOptions options)
    : options_(Validated(options)),
      participant_(options.domain_id),
      robot_(
          SelectRobot(participant_, options.robot, options.connect_timeout, options.should_stop)),
      partition_(participant_, dds::RobotPartition(robot_)),
      topics_(participant_),
      lease_topic_(participant_),
      camera_reader_(partition_, topics_.camera),
      state_reader_(partition_, topics_.state),
      status_reader_(partition_, topics_.status),
      command_writer_(partition_, topics_.command),
      speech_writer_(partition_, topics_.speech),
      change_writer_(partition_, topics_.change),
      camera_ready_(camera_reader_.handle()),
      state_ready_(state_reader_.handle()),
      status_ready_(status_reader_.handle()),
      interrupt_(participant_),
      wait_set_(participant_),
      session_id_(NewSessionId()),
      holder_(SessionHolder(options.role, session_id_)) {
  wait_set_.Attach(camera_ready_.handle(), 1);
  wait_set_.Attach(state_ready_.handle(), 2);
  wait_set_.Attach(status_ready_.handle(), 3);
  wait_set_.Attach(interrupt_.handle(), 4);

  const auto deadline = std::chrono::steady_clock::now() + options.connect_timeout;
  for (;;) {
    Drain();
    const bool matched =
        ServerProblem().empty() && speech_writer_.matched() > 0 && change_writer_.matched() > 0;
    if (matched && latest_state_ && latest_status_) break;
    if (interrupted_.load() || (options.should_stop && options.should_stop())) {
      throw LinkError("interrupted while waiting for naoxcs-server");
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      std::ostringstream out;
      out << "no naoxcs-server answered on DDS domain " << options.domain_id << " within "
          << Ms(options.connect_timeout) << " (is it running, on the same domain, with the same "
          << "CYCLONEDDS_URI and NAOXCS_DDS_TAG?)";
      if (const std::string problem = ServerProblem(); !problem.empty()) out << "; " << problem;
      throw LinkError(out.str());
    }
    WaitOnce(deadline);
  }
  next_command_seq_ = FirstCommandSeq(latest_state_->last_command_seq,
                                      latest_frame_ ? latest_frame_->answers_command_seq : 0);
  next_change_seq_ = latest_status_->last_change_seq + 1;
  incarnation_ = latest_status_->incarnation;
  NAOXCS_LOG(kInfo, "connected to robot '" << robot_ << "' (backend '" << latest_status_->backend
                                           << "'); next command seq " << next_command_seq_);
}

void DdsRobotLink::Interrupt() {
  interrupted_.store(true);
  interrupt_.Trigger();
}

void DdsRobotLink::Drain() {
  auto frames = camera_reader_.Take();
  counters_.malformed_samples += frames.malformed;
  if (!frames.samples.empty()) latest_frame_ = std::move(frames.samples.back());
  auto states = state_reader_.Take();
  counters_.malformed_samples += states.malformed;
  if (!states.samples.empty()) latest_state_ = std::move(states.samples.back());
  auto statuses = status_reader_.Take();
  counters_.malformed_samples += statuses.malformed;
  if (!statuses.samples.empty()) latest_status_ = std::move(statuses.samples.back());
}

std::string DdsRobotLink::ServerProblem() const {
  std::string missing;
  auto add = [&](const char* what) {
    if (!missing.empty()) missing += ", ";
    missing += what;
  };
  if (command_writer_.matched() == 0) add("nobody reads head_command");
  if (camera_reader_.matched() == 0) add("nobody publishes camera");
  if (state_reader_.matched() == 0) add("nobody publishes head_state");
  if (status_reader_.alive_writers() == 0) add("no live server_status publisher");
  return missing;
}

void DdsRobotLink::WaitOnce(std::chrono::steady_clock::time_point deadline) {
  const auto now = std::chrono::steady_clock::now();
  const auto wait = std::clamp<std::chrono::steady_clock::duration>(
      deadline - now, std::chrono::steady_clock::duration::zero(), kHealthPeriod);
  wait_set_.Wait(wait);
}

StepResult DdsRobotLink::Execute(msg::HeadCommand command, std::chrono::milliseconds timeout) {
  // The IDL enums cannot carry other values: Cyclone's deserializer would drop such a sample
  // silently and the command would never be answered.
  if (static_cast<int>(command.kind) > static_cast<int>(msg::HeadCommandKind::kHalt) ||
      static_cast<int>(command.direction) > static_cast<int>(msg::Direction::kLeft)) {
    throw std::invalid_argument(
        "head command kind " + std::to_string(static_cast<int>(command.kind)) + " / direction " +
        std::to_string(static_cast<int>(command.direction)) + " cannot be encoded on the wire");
  }
  if (!holds_lease_) AcquireLease(timeout);
  command.seq = next_command_seq_++;
  command.session_id = session_id_;
  command_writer_.Write(command);
  ++counters_.commands_sent;

  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::optional<msg::CameraFrame> frame;
  std::optional<msg::HeadState> state;
  for (;;) {
    auto frames = camera_reader_.Take();
    counters_.malformed_samples += frames.malformed;
    for (auto& f : frames.samples) {
      if (f.answers_command_seq == command.seq && !frame) {
        frame = f;
      } else if (f.answers_command_seq < command.seq) {
        ++counters_.stale_frames;
      }
      latest_frame_ = std::move(f);
    }
    auto states = state_reader_.Take();
    counters_.malformed_samples += states.malformed;
    for (auto& s : states.samples) {
      if (s.last_command_seq == command.seq) state = s;
      latest_state_ = std::move(s);
    }
    auto statuses = status_reader_.Take();
    counters_.malformed_samples += statuses.malformed;
    if (!statuses.samples.empty()) latest_status_ = std::move(statuses.samples.back());

    if (frame && state) return StepResult{std::move(*frame), std::move(*state)};
    if (interrupted_.load()) throw LinkError("interrupted");
    if (latest_status_ && latest_status_->incarnation != incarnation_) {
      throw LinkError("naoxcs-server restarted while command " + std::to_string(command.seq) +
                      " was pending");
    }
    if (const std::string problem = ServerProblem(); !problem.empty()) {
      throw LinkError("naoxcs-server went away while command " + std::to_string(command.seq) +
                      " was pending: " + problem);
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      throw LinkError("no answer to command " + std::to_string(command.seq) + " within " +
                      Ms(timeout) + (state ? " (head_state arrived, camera frame did not)" : ""));
    }
    WaitOnce(deadline);
  }
}

std::optional<msg::ServerStatus> DdsRobotLink::AwaitStatus(
    const std::function<bool(const msg::ServerStatus&)>& accept,
    std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    Drain();
    if (latest_status_ && accept(*latest_status_)) return latest_status_;
    if (interrupted_.load() || std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    WaitOnce(deadline);
  }
}

std::optional<msg::CameraFrame> DdsRobotLink::LatestFrame() {
  Drain();
  return latest_frame_;
}

std::optional<msg::ServerStatus> DdsRobotLink::LatestStatus() {
  Drain();
  return latest_status_;
}

void DdsRobotLink::Say(const std::string& text) {
  speech_writer_.Write(msg::Speech{next_speech_seq_++, text});
}

msg::ServerStatus DdsRobotLink::RequestEnvironmentChange(msg::EnvironmentChange change,
                                                         std::chrono::milliseconds timeout) {
  change.seq = next_change_seq_++;
  change_writer_.Write(change);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    auto statuses = status_reader_.Take();
    counters_.malformed_samples += statuses.malformed;
    for (auto& s : statuses.samples) {
      latest_status_ = std::move(s);
      if (latest_status_->last_change_seq == change.seq) return *latest_status_;
    }
    if (interrupted_.load()) throw LinkError("interrupted");
    if (const std::string problem = ServerProblem(); !problem.empty()) {
      throw LinkError("naoxcs-server went away while environment change " +
                      std::to_string(change.seq) + " was pending: " + problem);
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      throw LinkError("no outcome for environment change " + std::to_string(change.seq) +
                      " within " + Ms(timeout));
    }
    WaitOnce(deadline);
  }
}

}  // namespace naoxcs::client
