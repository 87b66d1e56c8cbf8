#include "server/head_server.hpp"

#include <initializer_list>
#include <random>
#include <stdexcept>

#include "common/config_checker.hpp"
#include "common/log.hpp"
#include "common/world_image_scenario.hpp"
#include "server/robot_identity.hpp"

namespace naoxcs::server {
namespace {

enum Token : std::intptr_t { kStop = 1, kCommand, kSpeech, kChange, kLease };

}  // namespace

void HeadServerOptions::Validate() const {
  ConfigChecker check;
  check.AtLeast("status_period_ms", static_cast<double>(status_period.count()), 0, true);
  check.AtLeast("max_text_bytes", static_cast<double>(max_text_bytes), 0, true);
  check.ThrowIfAny("invalid server options");
  if (!robot_name.empty()) ValidateRobotName(robot_name);
  executor.Validate();
  admission.Validate();
}

namespace {

HeadServerOptions Validated(HeadServerOptions options, const RobotBackend* backend) {
  options.Validate();
  if (options.robot_name.empty() && backend) {
    options.robot_name = DefaultRobotName(backend->name());
  }
  return options;
}

std::uint64_t SamplesLost(std::initializer_list<std::uint64_t> counts) {
  std::uint64_t sum = 0;
  for (std::uint64_t c : counts) sum += c;
  return sum;
}

std::uint64_t DrawIncarnation() {
  std::random_device device;
  std::uint64_t value = 0;
  while (value == 0) value = (std::uint64_t{device()} << 32) ^ device();
  return value;
}

}  // namespace

HeadServer::HeadServer(std::unique_ptr<RobotBackend> backend, HeadServerOptions options)
    : backend_(backend ? std::move(backend)
                       : throw std::invalid_argument("HeadServer needs a backend")),
      options_(Validated(std::move(options), backend_.get())),
      executor_(*backend_, options_.executor),
      participant_(options_.domain_id),
      partition_(participant_, dds::RobotPartition(options_.robot_name)),
      directory_(participant_, dds::kDirectoryPartition),
      topics_(participant_),
      lease_topic_(participant_),
      camera_writer_(partition_, topics_.camera),
      state_writer_(partition_, topics_.state),
      status_writer_(partition_, topics_.status),
      directory_writer_(directory_, topics_.status),
      lease_reader_(partition_, lease_topic_),
      command_reader_(partition_, topics_.command),
      speech_reader_(partition_, topics_.speech),
      change_reader_(partition_, topics_.change),
      command_ready_(command_reader_.handle()),
      speech_ready_(speech_reader_.handle()),
      change_ready_(change_reader_.handle()),
      // New claims and ended ones (an invalid sample when the writer goes) arrive unread.
      lease_changed_(lease_reader_.handle(),
                     DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ANY_INSTANCE_STATE),
      stop_(participant_),
      wait_set_(participant_),
      incarnation_(DrawIncarnation()),
      admission_(options_.admission),
      scenario_(options_.scenario),
      host_(ThisProcess()) {
  wait_set_.Attach(stop_.handle(), kStop);
  wait_set_.Attach(command_ready_.handle(), kCommand);
  wait_set_.Attach(speech_ready_.handle(), kSpeech);
  wait_set_.Attach(change_ready_.handle(), kChange);
  wait_set_.Attach(lease_changed_.handle(), kLease);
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
  NAOXCS_LOG(kInfo, "serving robot '" << options_.robot_name << "' (backend '" << backend_->name()
                                      << "') on domain " << options_.domain_id);
  try {
    // Late joiners get the current pose and a frame at once (transient-local topics).
    Publish(executor_.Snapshot());
    PublishStatus();
    auto next_status = std::chrono::steady_clock::now() + options_.status_period;
    while (!stop_requested_.load()) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= next_status) {
        UpdateLease();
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
          case kLease:
            UpdateLease();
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
  std::size_t refused = 0;
  const auto now = std::chrono::steady_clock::now();
  for (const msg::HeadCommand& command : taken.samples) {
    if (stop_requested_.load()) break;
    const Admission verdict = admission_.Admit(command, lease_.holder_session(), now);
    if (verdict != Admission::kAdmitted) {
      ++refused;
      continue;
    }
    Publish(executor_.Execute(command));
  }
  if (refused > 0) {
    NAOXCS_LOG(kWarn, refused << " head commands dropped (not the lease holder's, an old seq, or "
                                 "beyond the rate bound; see server_status)");
  }
  if (taken.malformed > 0 || refused > 0 ||
      executor_.Status().commands_rejected != rejected_before) {
    PublishStatus();
  }
}

void HeadServer::ServeSpeech() {
  auto taken = speech_reader_.Take();
  executor_.CountMalformed(taken.malformed);
  for (const msg::Speech& speech : taken.samples) {
    if (speech.text.size() > options_.max_text_bytes) {
      ++texts_too_long_;
      NAOXCS_LOG(kWarn, "speech " << speech.seq << " of " << speech.text.size()
                                  << " bytes dropped (limit " << options_.max_text_bytes << ")");
      continue;
    }
    executor_.Say(speech);
  }
}

void HeadServer::ServeEnvironmentChanges() {
  auto taken = change_reader_.Take();
  executor_.CountMalformed(taken.malformed);
  for (const msg::EnvironmentChange& change : taken.samples) {
    const msg::ChangeOutcome outcome = executor_.ApplyEnvironmentChange(change);
    if (change.kind == msg::EnvironmentChangeKind::kScenario &&
        outcome == msg::ChangeOutcome::kApplied) {
      // Back to the photograph: keep its file in the name, as at the start.
      const bool back_to_photo = change.scenario == msg::kWorldImageScenario &&
                                 msg::ParseWorldImageScenario(options_.scenario).photo;
      scenario_ = back_to_photo ? options_.scenario : change.scenario;
    }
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

void HeadServer::UpdateLease() {
  const std::size_t claims_before = lease_.claims();
  const bool changed = lease_.Update(lease_reader_.ReadAlive());
  if (changed) {
    if (lease_.busy()) {
      NAOXCS_LOG(kInfo, "leased to " << lease_.holder());
    } else {
      NAOXCS_LOG(kInfo, "lease released");
    }
  }
  // A new claim is answered at once, granted or not, so its client need not wait a period.
  if (changed || lease_.claims() != claims_before) PublishStatus();
}

void HeadServer::PublishStatus() {
  msg::ServerStatus status = executor_.Status();
  status.robot_name = options_.robot_name;
  status.busy = lease_.busy();
  status.lease_holder = lease_.holder();
  status.scenario = scenario_;
  status.host = host_;
  admission_.Report(status);
  status.texts_too_long = texts_too_long_;
  status.samples_rejected =
      SamplesLost({command_reader_.samples_rejected(), speech_reader_.samples_rejected(),
                   change_reader_.samples_rejected()});
  status.samples_lost = SamplesLost({command_reader_.samples_lost(), speech_reader_.samples_lost(),
                                     change_reader_.samples_lost()});
  status.incarnation = incarnation_;
  status_writer_.Write(status);
  directory_writer_.Write(status);
  std::lock_guard lock(status_mutex_);
  published_status_ = std::move(status);
}

}  // namespace naoxcs::server
