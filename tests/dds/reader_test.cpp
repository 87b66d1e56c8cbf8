// Reader<T>: every loan returned, samples that do not convert counted, not passed on.
#include "common/dds/reader.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::dds {
namespace {

using namespace std::chrono_literals;

constexpr auto kMatchTimeout = 5s;

// A full-size camera frame (320x240 BGR), the largest sample naoxcs sends.
msg::CameraFrame Frame() {
  msg::CameraFrame frame;
  frame.width = 320;
  frame.height = 240;
  frame.step_bytes = 960;
  frame.pixels.assign(std::size_t{960} * 240, 0x5a);
  return frame;
}

class ReaderTest : public ::testing::Test {
 protected:
  ReaderTest() { naoxcs::testing::IsolateDds(); }
  Participant participant_{0};
};

// Each Take() borrows Cyclone's sample buffers in batches; a loan not returned would show as a
// leak of large frames in the sanitizer build. Every sample must come back, in order, across
// takes larger than one batch.
TEST_F(ReaderTest, ReturnsEveryLoanAcrossManyTakes) {
  Topic<msg::CameraFrame> topic(participant_, "naoxcs_test/frames");
  Writer<msg::CameraFrame> writer(participant_, topic, qos::Request());
  Reader<msg::CameraFrame> reader(participant_, topic, qos::Request());
  ASSERT_TRUE(writer.WaitForReaders(1, kMatchTimeout));
  msg::CameraFrame frame = Frame();
  std::uint64_t next = 1;
  std::uint64_t expected = 1;
  for (int round = 0; round < 20; ++round) {
    for (int i = 0; i < 40; ++i) {
      frame.seq = next++;
      writer.Write(frame);
    }
    const TakeResult<msg::CameraFrame> taken = reader.Take();  // 40 > one batch of 16
    ASSERT_EQ(taken.samples.size(), 40u) << "round " << round;
    for (const auto& sample : taken.samples) EXPECT_EQ(sample.seq, expected++);
  }
}

TEST_F(ReaderTest, CountsSamplesThatDoNotConvert) {
  Topic<msg::CameraFrame> topic(participant_, "naoxcs_test/bad_frames");
  Writer<msg::CameraFrame> writer(participant_, topic, qos::Request());
  Reader<msg::CameraFrame> reader(participant_, topic, qos::Request());
  ASSERT_TRUE(writer.WaitForReaders(1, kMatchTimeout));
  msg::CameraFrame good = Frame();
  msg::CameraFrame bad = good;
  bad.pixels.resize(10);  // header says 320x240
  writer.Write(good);
  writer.Write(bad);
  writer.Write(good);
  const TakeResult<msg::CameraFrame> taken = reader.Take();
  EXPECT_EQ(taken.samples.size(), 2u);
  EXPECT_EQ(taken.malformed, 1u);
}

}  // namespace
}  // namespace naoxcs::dds
