#include "common/dds/wait_set.hpp"

#include <gtest/gtest.h>

#include <future>
#include <thread>

#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::dds {
namespace {

class WaitSetTest : public ::testing::Test {
 protected:
  WaitSetTest() { naoxcs::testing::IsolateDds(); }
  Participant participant_{0};
};

TEST_F(WaitSetTest, TimesOutWithNothingFired) {
  GuardCondition guard(participant_);
  WaitSet wait_set(participant_);
  wait_set.Attach(guard.handle(), 5);
  EXPECT_TRUE(wait_set.Wait(std::chrono::milliseconds(10)).empty());
}

TEST_F(WaitSetTest, GuardTriggeredFromAnotherThreadWakesTheWait) {
  GuardCondition guard(participant_);
  WaitSet wait_set(participant_);
  wait_set.Attach(guard.handle(), 42);
  auto waiting = std::async(std::launch::async, [&] {
    // Bounded: if the trigger were lost, the test fails after 10 s instead of hanging.
    return wait_set.Wait(std::chrono::seconds(10));
  });
  guard.Trigger();
  const auto fired = waiting.get();
  ASSERT_EQ(fired.size(), 1u);
  EXPECT_EQ(fired[0], 42);
  EXPECT_TRUE(guard.triggered());
  guard.Reset();
  EXPECT_FALSE(guard.triggered());
}

TEST_F(WaitSetTest, EntitiesAreMoveOnlyOwners) {
  GuardCondition a(participant_);
  const dds_entity_t handle = a.handle();
  GuardCondition b = std::move(a);
  EXPECT_EQ(b.handle(), handle);
  b.Trigger();
  EXPECT_TRUE(b.triggered());
}

}  // namespace
}  // namespace naoxcs::dds
