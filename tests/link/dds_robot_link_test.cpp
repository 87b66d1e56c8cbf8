// The client side of the lockstep protocol against a hand-driven fake server, so the link's
// choices (which frame answers, what counts as malformed, when to give up) are tested directly.
#include "client/link/dds_robot_link.hpp"

#include <gtest/gtest.h>

#include <future>
#include <thread>

#include "common/dds/participant.hpp"
#include "common/dds/partition.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/wait_set.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::client {
namespace {

using namespace std::chrono_literals;

msg::CameraFrame Frame(std::uint64_t answers, std::uint32_t width = 4, std::uint32_t height = 2) {
  msg::CameraFrame frame;
  frame.seq = answers + 100;
  frame.width = width;
  frame.height = height;
  frame.step_bytes = width * 3;
  frame.answers_command_seq = answers;
  frame.pixels.assign(std::size_t{frame.step_bytes} * height, 7);
  return frame;
}

msg::HeadState State(std::uint64_t seq) {
  msg::HeadState state;
  state.last_command_seq = seq;
  return state;
}

// Publishes what a naoxcs-server would, but only what each test tells it to.
class FakeServer {
 public:
  FakeServer()
      : participant_((naoxcs::testing::IsolateDds(), 0)),
        robot_(participant_, dds::RobotPartition("fake")),
        directory_(participant_, dds::kDirectoryPartition),
        camera_topic_(participant_),
        state_topic_(participant_),
        status_topic_(participant_),
        command_topic_(participant_),
        speech_topic_(participant_),
        change_topic_(participant_),
        lease_topic_(participant_),
        camera_(robot_, camera_topic_),
        state_(robot_, state_topic_),
        status_(robot_, status_topic_),
        directory_status_(directory_, status_topic_),
        commands_(robot_, command_topic_),
        speech_(robot_, speech_topic_),
        changes_(robot_, change_topic_),
        claims_(robot_, lease_topic_) {
    msg::ServerStatus status;
    status.backend = "fake";
    status.robot_name = "fake";
    status_.Write(status);
    directory_status_.Write(status);
    state_.Write(State(10));  // a previous session ended at command 10
    camera_.Write(Frame(10));
  }

  /// Waits for the next command (bounded) and returns it.
  msg::HeadCommand NextCommand() {
    dds::ReadCondition ready(commands_.handle());
    dds::WaitSet wait_set(participant_);
    wait_set.Attach(ready.handle(), 1);
    if (wait_set.Wait(10s).empty()) throw std::runtime_error("no command arrived");
    auto taken = commands_.Take();
    if (taken.samples.size() != 1) throw std::runtime_error("expected exactly one command");
    return taken.samples[0];
  }

  /// Waits (bounded) for a lease claim.
  void AwaitClaim() {
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (claims_.Take().samples.empty()) {
      if (std::chrono::steady_clock::now() >= deadline) throw std::runtime_error("no claim");
      std::this_thread::sleep_for(5ms);
    }
  }

  /// Announces `holder` as the lease holder, as a server granting a claim would.
  void Grant(const std::string& holder) {
    msg::ServerStatus status;
    status.backend = "fake";
    status.robot_name = "fake";
    status.busy = true;
    status.lease_holder = holder;
    status_.Write(status);
  }

  dds::Participant participant_;
  dds::Partition robot_;
  dds::Partition directory_;
  dds::Topic<msg::CameraFrame> camera_topic_;
  dds::Topic<msg::HeadState> state_topic_;
  dds::Topic<msg::ServerStatus> status_topic_;
  dds::Topic<msg::HeadCommand> command_topic_;
  dds::Topic<msg::Speech> speech_topic_;
  dds::Topic<msg::EnvironmentChange> change_topic_;
  dds::Topic<msg::Lease> lease_topic_;
  dds::Writer<msg::CameraFrame> camera_;
  dds::Writer<msg::HeadState> state_;
  dds::Writer<msg::ServerStatus> status_;
  dds::Writer<msg::ServerStatus> directory_status_;
  dds::Reader<msg::HeadCommand> commands_;
  dds::Reader<msg::Speech> speech_;
  dds::Reader<msg::EnvironmentChange> changes_;
  dds::Reader<msg::Lease> claims_;
};

DdsLinkOptions Options() {
  return DdsLinkOptions{0, 10s, {}};
}

// Takes the lease the fake server grants at once.
void TakeLease(FakeServer& server, DdsRobotLink& link) {
  auto taken = std::async(std::launch::async, [&] { link.AcquireLease(10s); });
  server.AwaitClaim();
  server.Grant(link.holder());
  taken.get();
}

TEST(DdsRobotLinkTest, NumbersOnFromTheServersLastCommand) {
  FakeServer server;
  DdsRobotLink link(Options());
  TakeLease(server, link);
  auto pending = std::async(std::launch::async, [&] { return link.Execute({}, 10s); });
  const msg::HeadCommand command = server.NextCommand();
  EXPECT_EQ(command.seq, 11u);
  server.state_.Write(State(11));
  server.camera_.Write(Frame(11));
  const StepResult result = pending.get();
  EXPECT_EQ(result.frame.answers_command_seq, 11u);
  EXPECT_EQ(result.state.last_command_seq, 11u);
}

// Only a well-formed frame tagged with the pending command's seq answers it: a frame answering an
// older command, or one whose pixels disagree with its header, must leave the link waiting.
TEST(DdsRobotLinkTest, StaleOrMalformedFramesDoNotAnswer) {
  FakeServer server;
  DdsRobotLink link(Options());
  TakeLease(server, link);
  for (int variant = 0; variant < 2; ++variant) {
    auto pending = std::async(std::launch::async, [&] { return link.Execute({}, 300ms); });
    const std::uint64_t seq = server.NextCommand().seq;
    server.state_.Write(State(seq));
    msg::CameraFrame frame = Frame(variant == 0 ? seq - 1 : seq);
    if (variant == 1) frame.pixels.resize(3);  // disagrees with 4x2
    server.camera_.Write(frame);
    EXPECT_THROW(pending.get(), LinkError)
        << (variant == 0 ? "stale" : "malformed") << " frame was taken as the answer";
  }
  auto pending = std::async(std::launch::async, [&] { return link.Execute({}, 10s); });
  const std::uint64_t seq = server.NextCommand().seq;
  server.state_.Write(State(seq));
  server.camera_.Write(Frame(seq));
  EXPECT_EQ(pending.get().frame.answers_command_seq, seq) << "the session goes on";
}

TEST(DdsRobotLinkTest, MissingFrameEndsInLinkErrorNamingWhatArrived) {
  FakeServer server;
  DdsRobotLink link(Options());
  TakeLease(server, link);
  auto pending = std::async(std::launch::async, [&] { return link.Execute({}, 300ms); });
  const std::uint64_t seq = server.NextCommand().seq;
  server.state_.Write(State(seq));
  try {
    pending.get();
    FAIL() << "expected LinkError";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("camera frame did not"), std::string::npos) << e.what();
  }
}

TEST(DdsRobotLinkTest, InterruptEndsAPendingWait) {
  FakeServer server;
  DdsRobotLink link(Options());
  TakeLease(server, link);
  auto pending = std::async(std::launch::async, [&] { return link.Execute({}, 60s); });
  server.NextCommand();
  link.Interrupt();
  EXPECT_THROW(pending.get(), LinkError);
}

TEST(DdsRobotLinkTest, RefusesCommandsTheWireCannotCarry) {
  FakeServer server;
  DdsRobotLink link(Options());
  TakeLease(server, link);
  msg::HeadCommand command;
  command.kind = static_cast<msg::HeadCommandKind>(17);
  EXPECT_THROW(link.Execute(command, 1s), std::invalid_argument);
}

TEST(DdsLinkOptionsTest, NonPositiveConnectTimeoutIsRefusedBeforeAnyDds) {
  EXPECT_NO_THROW(DdsLinkOptions{}.Validate());
  DdsLinkOptions options;
  options.connect_timeout = std::chrono::milliseconds(0);
  try {
    DdsRobotLink link(options);
    FAIL() << "a zero connect timeout was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("connect_timeout_ms = 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace naoxcs::client
