#include "server/head_server.hpp"

#include <stdexcept>

#include "common/config_checker.hpp"
#include "common/log.hpp"

namespace naoxcs::server {
namespace {

enum Token : std::intptr_t { kStop = 1, kCommand, kSpeech, kChange };

}  // namespace

void HeadServerOptions::Validate() const {
  ConfigChecker check;
  check.AtLeast("status_period_ms", static_cast<double>(status_period.count()), 0, true);
  check.ThrowIfAny("invalid server options");
  executor.Validate();
}

namespace {

const HeadServerOptions& Validated(const HeadServerOptions& options) {
  options.Validate();
  return options;
}

}  // namespace

HeadServer::HeadServer(std::unique_ptr<RobotBackend> backend, HeadServerOptions options)
    : backend_(backend ? std::move(backend)
                       : throw std::invalid_argument("HeadServer needs a backend")),
      options_(Validated(options)),
      executor_(*backend_, options.executor),
      participant_(options.domain_id),
      topics_(participant_),
      camera_writer_(participant_, topics_.camera),
      state_writer_(participant_, topics_.state),
      status_writer_(participant_, topics_.status),
      command_reader_(participant_, topics_.command),
      speech_reader_(participant_, topics_.speech),
      change_reader_(participant_, topics_.change),
      command_ready_(command_reader_.handle()),
      speech_ready_(speech_reader_.handle()),
      change_ready_(change_reader_.handle()),
      stop_(participant_),
      wait_set_(participant_) {
  wait_set_.Attach(stop_.handle(), kStop);
  wait_set_.Attach(command_ready_.handle(), kCommand);
  wait_set_.Attach(speech_ready_.handle(), kSpeech);
  wait_set_.Attach(change_ready_.handle(), kChange);
}

HeadServer::~HeadServer() = default;

void HeadServer::RequestStop() {
  stop_requested_.store(true);
  executor_.Interrupt();  // a command in progress (a slow or paced move) ends now
  stop_.Trigger();
}

msg::ServerStatus HeadServer::status() const {
  std::lock_guard lock(status_mutex_);
  return published_status_;
}

void HeadServer::Run() {
  if (ran_) throw std::logic_error("HeadServer::Run called twice");
  ran_ = true;
  executor_.StartBackend();
  NAOXCS_LOG(kInfo,
             "serving backend '" << backend_->name() << "' on domain " << options_.domain_id);
  try {
    // Late joiners get the current pose and a frame at once (transient-local topics).
    Publish(executor_.Snapshot());
    PublishStatus();
    auto next_status = std::chrono::steady_clock::now() + options_.status_period;
    while (!stop_requested_.load()) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= next_status) {
        PublishStatus();
        next_status = now + options_.status_period;
      }
      for (std::intptr_t token : wait_set_.Wait(next_status - now)) {
        switch (token) {
          case kCommand:
            ServeCommands();
            break;
          case kSpeech:
            ServeSpeech();
            break;
          case kChange:
            ServeEnvironmentChanges();
            PublishStatus();
            break;
          default:
            break;
        }
      }
    }
  } catch (...) {
    executor_.StopBackend();
    throw;
  }
  executor_.StopBackend();
  PublishStatus();
  NAOXCS_LOG(kInfo, "stopped; " << published_status_.commands_received << " commands, "
                                << published_status_.commands_rejected << " rejected, "
                                << published_status_.malformed_messages << " malformed messages");
}

void HeadServer::ServeCommands() {
  auto taken = command_reader_.Take();
  if (taken.malformed > 0) {
    executor_.CountMalformed(taken.malformed);
    NAOXCS_LOG(kWarn, taken.malformed << " malformed head commands dropped");
  }
  const std::uint64_t rejected_before = executor_.Status().commands_rejected;
  for (const msg::HeadCommand& command : taken.samples) {
    if (stop_requested_.load()) break;
    Publish(executor_.Execute(command));
  }
  if (taken.malformed > 0 || executor_.Status().commands_rejected != rejected_before) {
    PublishStatus();
  }
}

void HeadServer::ServeSpeech() {
  auto taken = speech_reader_.Take();
  executor_.CountMalformed(taken.malformed);
  for (const msg::Speech& speech : taken.samples) executor_.Say(speech);
}

void HeadServer::ServeEnvironmentChanges() {
  auto taken = change_reader_.Take();
  executor_.CountMalformed(taken.malformed);
  for (const msg::EnvironmentChange& change : taken.samples) {
    executor_.ApplyEnvironmentChange(change);
  }
}

void HeadServer::Publish(const CommandOutcome& outcome) {
  // State first: a client that sees the frame then finds the state already there.
  state_writer_.Write(outcome.state);
  if (outcome.frame) {
    camera_writer_.Write(*outcome.frame);
    executor_.CountPublishedFrame();
  }
}

void HeadServer::PublishStatus() {
  msg::ServerStatus status = executor_.Status();
  status_writer_.Write(status);
  std::lock_guard lock(status_mutex_);
  published_status_ = std::move(status);
}

}  // namespace naoxcs::server
