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
  shutdown.OnShutdown([&] { ++calls; });
  shutdown.OnShutdown([&] { ++calls; });
  EXPECT_FALSE(shutdown.requested());
  shutdown.RequestShutdown();
  shutdown.RequestShutdown();
  EXPECT_TRUE(shutdown.requested());
  EXPECT_EQ(calls, 2);
  shutdown.OnShutdown([&] { ++calls; });  // late registration runs at once
  EXPECT_EQ(calls, 3);
}

TEST(ShutdownSignalTest, SigtermRequestsShutdown) {
  ShutdownSignal shutdown;
  std::mutex mutex;
  std::condition_variable cv;
  bool fired = false;
  shutdown.OnShutdown([&] {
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
