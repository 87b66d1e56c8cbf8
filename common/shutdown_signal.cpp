#include "common/shutdown_signal.hpp"

#include <pthread.h>
#include <signal.h>

#include <cerrno>
#include <system_error>

namespace naoxcs {
namespace {

sigset_t ShutdownSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  // SIGUSR2 is used only to wake the waiter thread when the object is destroyed.
  sigaddset(&set, SIGUSR2);
  return set;
}

}  // namespace

ShutdownSignal::ShutdownSignal() {
  sigset_t set = ShutdownSignals();
  if (int rc = pthread_sigmask(SIG_BLOCK, &set, nullptr); rc != 0) {
    throw std::system_error(rc, std::generic_category(), "pthread_sigmask");
  }
  waiter_ = std::thread([this, set] {
    for (;;) {
      int number = 0;
      if (sigwait(&set, &number) != 0) continue;
      if (number == SIGUSR2) return;
      if (requested_.load()) {
        // Second request: give the user their interrupt back.
        signal(number, SIG_DFL);
        sigset_t one;
        sigemptyset(&one);
        sigaddset(&one, number);
        pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
        raise(number);
        return;
      }
      signal_number_.store(number);
      Fire();
    }
  });
}

ShutdownSignal::~ShutdownSignal() {
  pthread_kill(waiter_.native_handle(), SIGUSR2);
  waiter_.join();
}

ShutdownSignal::Registration::~Registration() {
  Reset();
}

ShutdownSignal::Registration& ShutdownSignal::Registration::operator=(
    Registration&& other) noexcept {
  if (this != &other) {
    Reset();
    state_ = std::move(other.state_);
  }
  return *this;
}

void ShutdownSignal::Registration::Reset() {
  if (!state_) return;
  // Taking the lock waits out a callback that is running right now.
  std::lock_guard lock(state_->mutex);
  state_->callback = nullptr;
}

ShutdownSignal::Registration ShutdownSignal::OnShutdown(std::function<void()> callback) {
  std::unique_lock lock(mutex_);
  if (requested_.load()) {
    lock.unlock();
    callback();
    return Registration();
  }
  auto state = std::make_shared<Registration::State>();
  state->callback = std::move(callback);
  std::erase_if(callbacks_, [](const auto& weak) { return weak.expired(); });
  callbacks_.push_back(state);
  return Registration(std::move(state));
}

void ShutdownSignal::RequestShutdown() {
  Fire();
}

void ShutdownSignal::Fire() {
  std::vector<std::weak_ptr<Registration::State>> callbacks;
  {
    std::lock_guard lock(mutex_);
    if (requested_.exchange(true)) return;
    callbacks.swap(callbacks_);
  }
  for (const auto& weak : callbacks) {
    const std::shared_ptr<Registration::State> state = weak.lock();
    if (!state) continue;
    std::lock_guard lock(state->mutex);
    if (state->callback) state->callback();
  }
}

}  // namespace naoxcs
