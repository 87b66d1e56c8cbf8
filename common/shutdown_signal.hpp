#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace naoxcs {

/// Turns SIGINT and SIGTERM into an orderly shutdown request.
///
/// Construct it first thing in main(), before any other thread exists: it blocks both signals in
/// the calling thread (so every thread created later inherits the mask) and waits for them on a
/// thread of its own with sigwait(). Callbacks therefore run on an ordinary thread and may do
/// anything, such as triggering a DDS guard condition. A second signal while shutting down
/// restores the default action and re-raises it, so a stuck process can still be interrupted.
class ShutdownSignal final {
 public:
  ShutdownSignal();
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  /// True once a signal arrived or RequestShutdown() was called.
  bool requested() const { return requested_.load(); }

  /// Number of the signal that arrived, 0 if none did.
  int signal_number() const { return signal_number_.load(); }

  /// Keeps a shutdown callback registered while it lives. Destroying it unregisters the callback
  /// and, if the callback is running on the signal thread, waits for it to return, so a callback
  /// may capture locals declared before its registration. It may outlive the ShutdownSignal.
  class Registration {
   public:
    Registration() = default;
    ~Registration();
    Registration(Registration&&) noexcept = default;
    Registration& operator=(Registration&& other) noexcept;
    Registration(const Registration&) = delete;
    Registration& operator=(const Registration&) = delete;

   private:
    friend class ShutdownSignal;
    struct State {
      std::mutex mutex;
      std::function<void()> callback;
    };
    explicit Registration(std::shared_ptr<State> state) : state_(std::move(state)) {}
    void Reset();
    std::shared_ptr<State> state_;
  };

  /// Registers a callback run once on shutdown while the returned registration lives (at once if
  /// shutdown was already requested).
  [[nodiscard]] Registration OnShutdown(std::function<void()> callback);

  /// Requests shutdown from inside the program, as a signal would.
  void RequestShutdown();

 private:
  void Fire();

  std::atomic<bool> requested_{false};
  std::atomic<int> signal_number_{0};
  std::mutex mutex_;
  std::vector<std::weak_ptr<Registration::State>> callbacks_;
  std::thread waiter_;
};

}  // namespace naoxcs
