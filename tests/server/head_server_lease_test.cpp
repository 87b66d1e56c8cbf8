// One controller per robot on DDS: the lease, and what the server does with commands that do not
// come from its holder, replay old seqs, flood it or carry oversized texts.
#include <gtest/gtest.h>

#include <cmath>
#include <future>
#include <optional>
#include <thread>

#include "client/link/dds_robot_link.hpp"
#include "common/dds/partition.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/writer.hpp"
#include "server/backends/mock_backend.hpp"
#include "server/head_server.hpp"
#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::server {
namespace {

using namespace std::chrono_literals;

constexpr auto kBound = 10s;
constexpr const char* kRobot = "lease-test";

msg::HeadCommand Look(double yaw) {
  msg::HeadCommand command;
  command.kind = msg::HeadCommandKind::kSetAngles;
  command.target = {yaw, 0.0};
  command.speed_rad_per_s = 1.0;
  return command;
}

class RunningServer {
 public:
  RunningServer() {
    naoxcs::testing::IsolateDds();
    HeadServerOptions options;
    options.robot_name = kRobot;
    server_ =
        std::make_unique<HeadServer>(std::make_unique<MockBackend>(BackendOptions{}), options);
    done_ = std::async(std::launch::async, [this] { server_->Run(); });
  }
  ~RunningServer() {
    server_->RequestStop();
    done_.get();
  }
  HeadServer& server() { return *server_; }

 private:
  std::unique_ptr<HeadServer> server_;
  std::future<void> done_;
};

std::unique_ptr<client::DdsRobotLink> Link(const std::string& role) {
  client::DdsLinkOptions options{0, kBound, {}};
  options.role = role;
  return std::make_unique<client::DdsRobotLink>(options);
}

// Waits (bounded) until the server's published status satisfies `accept`.
template <typename Accept>
msg::ServerStatus AwaitServer(HeadServer& server, Accept accept) {
  const auto deadline = std::chrono::steady_clock::now() + kBound;
  for (;;) {
    const msg::ServerStatus status = server.status();
    if (accept(status) || std::chrono::steady_clock::now() >= deadline) return status;
    std::this_thread::sleep_for(10ms);
  }
}

// A participant written against the IDL, not through DdsRobotLink: it writes head commands in
// the robot's partition with whatever session and seq it likes.
class RogueWriter {
 public:
  RogueWriter()
      : participant_(0),
        robot_(participant_, dds::RobotPartition(kRobot)),
        topic_(participant_),
        speech_topic_(participant_),
        writer_(robot_, topic_),
        speech_(robot_, speech_topic_) {
    if (!writer_.WaitForReaders(1, kBound)) throw std::runtime_error("rogue never matched");
  }
  void Send(std::uint64_t session, std::uint64_t seq, double yaw) {
    msg::HeadCommand command = Look(yaw);
    command.session_id = session;
    command.seq = seq;
    writer_.Write(command);
  }
  void Say(std::string text) { speech_.Write(msg::Speech{1, std::move(text)}); }

 private:
  dds::Participant participant_;
  dds::Partition robot_;
  dds::Topic<msg::HeadCommand> topic_;
  dds::Topic<msg::Speech> speech_topic_;
  dds::Writer<msg::HeadCommand> writer_;
  dds::Writer<msg::Speech> speech_;
};

TEST(HeadServerLeaseTest, ASecondControllerIsRefusedNamingTheHolderAndAWatcherStillSees) {
  RunningServer running;
  auto controller = Link("experiment");
  ASSERT_EQ(controller->Execute(Look(0.2), kBound).state.status, msg::CommandStatus::kOk);
  EXPECT_TRUE(controller->holds_lease());
  EXPECT_TRUE(running.server().status().busy);
  EXPECT_EQ(running.server().status().lease_holder, controller->holder());

  auto second = Link("probe");
  try {
    second->Execute(Look(-0.2), kBound);
    FAIL() << "a second controller was let through";
  } catch (const client::LinkError& e) {
    EXPECT_NE(std::string(e.what()).find(controller->holder()), std::string::npos) << e.what();
  }
  // The refused client still watches: it sees the controller's frames.
  ASSERT_EQ(controller->Execute(Look(0.4), kBound).state.status, msg::CommandStatus::kOk);
  // It arrives at the watcher shortly after the controller has it; wait for it, bounded.
  std::optional<msg::CameraFrame> frame;
  const auto deadline = std::chrono::steady_clock::now() + kBound;
  while ((!(frame = second->LatestFrame()) || std::abs(frame->pose.yaw_rad - 0.4) > 1e-9) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_TRUE(frame.has_value());
  EXPECT_NEAR(frame->pose.yaw_rad, 0.4, 1e-9) << "the watcher never saw the controller's frame";

  // Once the holder leaves, the lease is free for the next.
  controller.reset();
  AwaitServer(running.server(), [](const msg::ServerStatus& s) { return !s.busy; });
  EXPECT_EQ(second->Execute(Look(-0.2), kBound).state.status, msg::CommandStatus::kOk);
}

TEST(HeadServerLeaseTest, CommandsWithoutTheLeaseAreDroppedAndCounted) {
  RunningServer running;
  auto controller = Link("experiment");
  ASSERT_EQ(controller->Execute(Look(0.1), kBound).state.status, msg::CommandStatus::kOk);
  RogueWriter rogue;
  for (std::uint64_t seq = 1; seq <= 20; ++seq) rogue.Send(0x1234, 1000 + seq, -1.0);
  const auto status = AwaitServer(
      running.server(), [](const msg::ServerStatus& s) { return s.commands_unleased >= 20; });
  EXPECT_EQ(status.commands_unleased, 20u);
  EXPECT_EQ(status.commands_received, 1u) << "a rogue command reached the executor";
  // The head did not move and the controller's session goes on.
  const auto step = controller->Execute(Look(0.3), kBound);
  EXPECT_EQ(step.state.last_command_seq, 2u);
  EXPECT_NEAR(step.state.pose.yaw_rad, 0.3, 1e-9);
}

TEST(HeadServerLeaseTest, ReplayedAndOldSeqsOfTheHolderAreRefused) {
  RunningServer running;
  auto controller = Link("experiment");
  for (int i = 1; i <= 20; ++i) controller->Execute(Look(0.01 * i), kBound);
  RogueWriter rogue;  // forges the holder's session id
  rogue.Send(controller->session_id(), 20, -1.0);
  rogue.Send(controller->session_id(), 1, -1.0);
  const auto status = AwaitServer(
      running.server(), [](const msg::ServerStatus& s) { return s.commands_out_of_order >= 2; });
  EXPECT_EQ(status.commands_out_of_order, 2u);
  EXPECT_EQ(status.commands_received, 20u);
  EXPECT_EQ(controller->Execute(Look(0.5), kBound).state.last_command_seq, 21u);
}

TEST(HeadServerLeaseTest, AFloodIsBoundedAndCounted) {
  RunningServer running;
  auto controller = Link("experiment");
  controller->Execute(Look(0.1), kBound);
  RogueWriter rogue;
  constexpr std::uint64_t kFlood = 3000;
  for (std::uint64_t seq = 2; seq < 2 + kFlood; ++seq) {
    rogue.Send(controller->session_id(), seq, 0.001 * static_cast<double>(seq % 100));
  }
  const auto status = AwaitServer(running.server(), [&](const msg::ServerStatus& s) {
    return s.commands_received + s.commands_rate_limited >= kFlood + 1;
  });
  EXPECT_EQ(status.commands_received + status.commands_rate_limited, kFlood + 1);
  // Written in a few ms, so the token bucket (burst 50 at 5000/s) let far fewer through.
  EXPECT_GT(status.commands_rate_limited, 0u);
  EXPECT_LT(status.commands_received, kFlood);
}

TEST(HeadServerLeaseTest, OversizedSpeechIsDroppedAndCounted) {
  RunningServer running;
  RogueWriter rogue;
  rogue.Say(std::string(1u << 20, 'a'));  // 1 MB
  rogue.Say("hello");
  const auto status = AwaitServer(running.server(),
                                  [](const msg::ServerStatus& s) { return s.texts_too_long >= 1; });
  EXPECT_EQ(status.texts_too_long, 1u);
}

}  // namespace
}  // namespace naoxcs::server
