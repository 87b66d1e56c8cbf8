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

void ShutdownSignal::OnShutdown(std::function<void()> callback) {
  std::unique_lock lock(mutex_);
  if (requested_.load()) {
    lock.unlock();
    callback();
    return;
  }
  callbacks_.push_back(std::move(callback));
}

void ShutdownSignal::RequestShutdown() {
  Fire();
}

void ShutdownSignal::Fire() {
  std::vector<std::function<void()>> callbacks;
  {
    std::lock_guard lock(mutex_);
    if (requested_.exchange(true)) return;
    callbacks.swap(callbacks_);
  }
  for (auto& callback : callbacks) callback();
}

}  // namespace naoxcs
