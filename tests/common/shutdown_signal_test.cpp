#include "common/shutdown_signal.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace naoxcs {
namespace {

TEST(ShutdownSignalTest, RequestRunsEveryCallbackOnce) {
  ShutdownSignal shutdown;
  int calls = 0;
  const auto first = shutdown.OnShutdown([&] { ++calls; });
  const auto second = shutdown.OnShutdown([&] { ++calls; });
  EXPECT_FALSE(shutdown.requested());
  shutdown.RequestShutdown();
  shutdown.RequestShutdown();
  EXPECT_TRUE(shutdown.requested());
  EXPECT_EQ(calls, 2);
  const auto late = shutdown.OnShutdown([&] { ++calls; });  // late registration runs at once
  EXPECT_EQ(calls, 3);
}

TEST(ShutdownSignalTest, DestroyedRegistrationIsNeverCalled) {
  ShutdownSignal shutdown;
  int kept = 0;
  int dropped = 0;
  const auto keep = shutdown.OnShutdown([&] { ++kept; });
  {
    const auto gone = shutdown.OnShutdown([&] { ++dropped; });
  }
  ShutdownSignal::Registration moved_from = shutdown.OnShutdown([&] { ++dropped; });
  ShutdownSignal::Registration replaced = std::move(moved_from);
  replaced = ShutdownSignal::Registration();
  shutdown.RequestShutdown();
  EXPECT_EQ(kept, 1);
  EXPECT_EQ(dropped, 0) << "a callback ran after its registration was destroyed";
}

TEST(ShutdownSignalTest, RegistrationMayOutliveTheSignal) {
  int calls = 0;
  ShutdownSignal::Registration registration;
  {
    ShutdownSignal shutdown;
    registration = shutdown.OnShutdown([&] { ++calls; });
  }
  registration = ShutdownSignal::Registration();
  EXPECT_EQ(calls, 0);
}

TEST(ShutdownSignalTest, SigtermRequestsShutdown) {
  ShutdownSignal shutdown;
  std::mutex mutex;
  std::condition_variable cv;
  bool fired = false;
  const auto registration = shutdown.OnShutdown([&] {
    std::lock_guard lock(mutex);
    fired = true;
    cv.notify_all();
  });
  ASSERT_EQ(kill(getpid(), SIGTERM), 0);
  std::unique_lock lock(mutex);
  ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(10), [&] { return fired; }))
      << "SIGTERM did not reach the shutdown callback within 10 s";
  EXPECT_EQ(shutdown.signal_number(), SIGTERM);
}

}  // namespace
}  // namespace naoxcs
