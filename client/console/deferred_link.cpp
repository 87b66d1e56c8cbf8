#include "client/console/deferred_link.hpp"

#include <exception>
#include <stdexcept>
#include <utility>

#include "common/log.hpp"

namespace naoxcs::console {

DeferredLink::DeferredLink(Opener open, OnOpen on_open, std::chrono::milliseconds retry)
    : open_(std::move(open)), on_open_(std::move(on_open)), retry_(retry) {
  if (!open_) throw std::invalid_argument("deferred link: the opener is empty");
  if (retry_.count() < 0) {
    throw std::invalid_argument("deferred link: retry must not be negative (got " +
                                std::to_string(retry_.count()) + " ms)");
  }
  thread_ = std::thread([this] { Run(); });
}

DeferredLink::~DeferredLink() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void DeferredLink::Run() {
  while (true) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
    }
    std::unique_ptr<client::RobotLink> link;
    std::string error;
    try {
      link = open_();
      if (link == nullptr) error = "the opener returned no link";
    } catch (const std::exception& e) {
      error = e.what();
    }
    if (link != nullptr) {
      if (on_open_) {
        try {
          on_open_(*link);
        } catch (const std::exception& e) {
          NAOXCS_LOG(kWarn, "console: " << e.what());
        }
      }
      {
        std::lock_guard lock(mutex_);
        inner_ = std::move(link);
      }
      changed_.notify_all();
      NAOXCS_LOG(kInfo, "console: connected to the robot");
      return;
    }
    std::unique_lock lock(mutex_);
    if (failed_++ == 0) {
      NAOXCS_LOG(kWarn, "console: waiting for the robot: " << error << "; trying again");
    }
    last_error_ = error;
    changed_.notify_all();
    changed_.wait_for(lock, retry_, [this] { return stopping_; });
  }
}

client::RobotLink* DeferredLink::Inner() const {
  std::lock_guard lock(mutex_);
  return inner_.get();
}

client::RobotLink& DeferredLink::Required() const {
  client::RobotLink* link = Inner();
  if (link == nullptr) {
    throw client::LinkError("waiting for the robot: no naoxcs-server has answered yet");
  }
  return *link;
}

client::StepResult DeferredLink::Execute(msg::HeadCommand command,
                                         std::chrono::milliseconds timeout) {
  return Required().Execute(std::move(command), timeout);
}

std::optional<msg::CameraFrame> DeferredLink::LatestFrame() {
  client::RobotLink* link = Inner();
  return link ? link->LatestFrame() : std::nullopt;
}

void DeferredLink::Say(const std::string& text) {
  Required().Say(text);
}

msg::ServerStatus DeferredLink::RequestEnvironmentChange(msg::EnvironmentChange change,
                                                         std::chrono::milliseconds timeout) {
  return Required().RequestEnvironmentChange(std::move(change), timeout);
}

std::optional<msg::ServerStatus> DeferredLink::LatestStatus() {
  client::RobotLink* link = Inner();
  return link ? link->LatestStatus() : std::nullopt;
}

bool DeferredLink::ServerAlive() {
  client::RobotLink* link = Inner();
  return link != nullptr && link->ServerAlive();
}

bool DeferredLink::is_open() const {
  return Inner() != nullptr;
}

bool DeferredLink::WaitUntilOpen(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [this] { return inner_ != nullptr; });
}

std::uint64_t DeferredLink::attempts_failed() const {
  std::lock_guard lock(mutex_);
  return failed_;
}

std::string DeferredLink::last_error() const {
  std::lock_guard lock(mutex_);
  return last_error_;
}

}  // namespace naoxcs::console
