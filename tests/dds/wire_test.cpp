// Every message type through Cyclone and back: two participants, so samples are serialized.
#include <gtest/gtest.h>

#include <chrono>

#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/wait_set.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::dds {
namespace {

using namespace std::chrono_literals;

constexpr auto kMatchTimeout = 5s;

msg::CameraFrame Sample(msg::CameraFrame*) {
  msg::CameraFrame frame;
  frame.seq = 3;
  frame.stamp_ns = 1'000'000'007;
  frame.width = 320;
  frame.height = 240;
  frame.encoding = msg::PixelEncoding::kBgr8;
  frame.step_bytes = 960;
  frame.pose = {0.3, -0.2};
  frame.answers_command_seq = 2;
  frame.pixels.resize(960 * 240);
  for (std::size_t i = 0; i < frame.pixels.size(); ++i) frame.pixels[i] = std::uint8_t(i * 31);
  return frame;
}
msg::HeadState Sample(msg::HeadState*) {
  return {5, {1.0, 0.5}, false, 9, msg::CommandStatus::kRejected, "speed_rad_per_s is not finite"};
}
msg::HeadCommand Sample(msg::HeadCommand*) {
  msg::HeadCommand command;
  command.seq = 8;
  command.kind = msg::HeadCommandKind::kStep;
  command.direction = msg::Direction::kDown;
  command.step_rad = 0.1;
  command.speed_rad_per_s = 0.05;
  return command;
}
msg::Speech Sample(msg::Speech*) {
  return {1, "Please move the target"};
}
msg::EnvironmentChange Sample(msg::EnvironmentChange*) {
  return {4, msg::EnvironmentChangeKind::kRotateBody, 1.5708, 0.0, "", 0};
}
msg::ServerStatus Sample(msg::ServerStatus*) {
  msg::ServerStatus status;
  status.backend = "mock";
  status.capabilities = msg::kCapSimulatedClock;
  status.commands_received = 100;
  status.commands_rejected = 3;
  status.last_change_outcome = msg::ChangeOutcome::kApplied;
  status.last_change_detail = "target moved";
  return status;
}
msg::LearningProgress Sample(msg::LearningProgress*) {
  return {"table2/consistent", 1, 2, false, true, 12, 1000.0, 30, 150, 24.0, "learning"};
}

template <typename Message>
class WireTest : public ::testing::Test {
 protected:
  WireTest() { naoxcs::testing::IsolateDds(); }
  Participant sender_{0};
  Participant receiver_{0};
};

using MessageTypes =
    ::testing::Types<msg::CameraFrame, msg::HeadState, msg::HeadCommand, msg::Speech,
                     msg::EnvironmentChange, msg::ServerStatus, msg::LearningProgress>;
TYPED_TEST_SUITE(WireTest, MessageTypes);

TYPED_TEST(WireTest, RoundTripsThroughCyclone) {
  Topic<TypeParam> send_topic(this->sender_);
  Topic<TypeParam> receive_topic(this->receiver_);
  Writer<TypeParam> writer(this->sender_, send_topic);
  Reader<TypeParam> reader(this->receiver_, receive_topic);
  ASSERT_TRUE(writer.WaitForReaders(1, kMatchTimeout)) << "reader never matched";
  ASSERT_TRUE(reader.WaitForWriters(1, kMatchTimeout)) << "writer never matched";

  const TypeParam sent = Sample(static_cast<TypeParam*>(nullptr));
  writer.Write(sent);

  ReadCondition ready(reader.handle());
  WaitSet wait_set(this->receiver_);
  wait_set.Attach(ready.handle(), 1);
  ASSERT_FALSE(wait_set.Wait(kMatchTimeout).empty()) << "sample never arrived";
  const TakeResult<TypeParam> taken = reader.Take();
  EXPECT_EQ(taken.malformed, 0u);
  ASSERT_EQ(taken.samples.size(), 1u);
  EXPECT_EQ(taken.samples[0], sent);
  EXPECT_TRUE(reader.Take().samples.empty()) << "take must consume";
}

}  // namespace
}  // namespace naoxcs::dds
