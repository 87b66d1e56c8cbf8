#pragma once

#include <functional>
#include <memory>
#include <mutex>

#include "common/shutdown_signal.hpp"

namespace naoxcs::client {

/// Runs `action` on shutdown (Ctrl-C, SIGTERM) while this object lives, and never after: a
/// subcommand hooks objects it owns (e.g. interrupting a link) without outliving them.
class ShutdownHook {
 public:
  ShutdownHook(ShutdownSignal& signal, std::function<void()> action)
      : state_(std::make_shared<State>()) {
    state_->action = std::move(action);
    signal.OnShutdown([state = state_] {
      std::lock_guard lock(state->mutex);
      if (state->action) state->action();
    });
  }
  ~ShutdownHook() {
    std::lock_guard lock(state_->mutex);
    state_->action = nullptr;
  }
  ShutdownHook(const ShutdownHook&) = delete;
  ShutdownHook& operator=(const ShutdownHook&) = delete;

 private:
  struct State {
    std::mutex mutex;
    std::function<void()> action;
  };
  std::shared_ptr<State> state_;
};

}  // namespace naoxcs::client
