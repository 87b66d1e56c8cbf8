#include "client/console/deferred_link.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <stdexcept>

#include "client/console/frame_monitor.hpp"
#include "client/console/session.hpp"
#include "client/console/supervised_link.hpp"
#include "client/link/forwarding_robot_link.hpp"
#include "tests/console/fake_robot.hpp"

namespace naoxcs::console {
namespace {

using testing::FakeLearner;
using testing::FakeRobotLink;
using testing::WaitFor;

// A robot that is not there until the test says so: the opener fails until `up`.
struct LateRobot {
  FakeRobotLink robot;
  std::atomic<bool> up{false};
  std::atomic<int> opened{0};
  std::atomic<int> on_open_calls{0};

  DeferredLink::Opener Opener() {
    return [this]() -> std::unique_ptr<client::RobotLink> {
      if (!up.load()) throw client::LinkError("no naoxcs-server answered within 1 ms");
      ++opened;
      return std::make_unique<client::ForwardingRobotLink>(robot);
    };
  }
};

TEST(ConsoleDeferredLinkTest, WaitsForTheRobotThenForwardsEveryCall) {
  LateRobot late;
  DeferredLink link(
      late.Opener(),
      [&](client::RobotLink& opened) {
        ++late.on_open_calls;
        EXPECT_TRUE(opened.LatestStatus().has_value());
      },
      std::chrono::milliseconds(1));
  // Waiting: nothing to report, and a command is refused with the reason.
  ASSERT_TRUE(WaitFor([&] { return link.attempts_failed() >= 2; }))
      << "a failed attempt is retried after 1 ms";
  EXPECT_FALSE(link.is_open());
  EXPECT_FALSE(link.LatestStatus().has_value());
  EXPECT_FALSE(link.LatestFrame().has_value());
  EXPECT_FALSE(link.ServerAlive());
  EXPECT_NE(link.last_error().find("no naoxcs-server"), std::string::npos) << link.last_error();
  msg::HeadCommand step;
  step.kind = msg::HeadCommandKind::kStep;
  step.direction = msg::Direction::kLeft;
  EXPECT_THROW(link.Execute(step, std::chrono::milliseconds(10)), client::LinkError);
  EXPECT_THROW(link.RequestEnvironmentChange({}, std::chrono::milliseconds(10)), client::LinkError);
  EXPECT_THROW(link.Say("hello"), client::LinkError);
  EXPECT_TRUE(late.robot.commands().empty());

  late.up = true;
  ASSERT_TRUE(link.WaitUntilOpen(std::chrono::seconds(5)));
  EXPECT_EQ(late.opened.load(), 1);
  EXPECT_EQ(late.on_open_calls.load(), 1);
  EXPECT_TRUE(link.ServerAlive());
  EXPECT_EQ(link.LatestStatus()->backend, "fake");
  link.Execute(step, std::chrono::milliseconds(1000));
  EXPECT_EQ(late.robot.commands().size(), 1u);
}

TEST(ConsoleDeferredLinkTest, AFailingOnOpenStillOpensTheLink) {
  LateRobot late;
  late.up = true;
  DeferredLink link(
      late.Opener(),
      [](client::RobotLink&) { throw std::runtime_error("the server did not switch scenario"); },
      std::chrono::milliseconds(1));
  EXPECT_TRUE(link.WaitUntilOpen(std::chrono::seconds(5)));
}

TEST(ConsoleDeferredLinkTest, BadArgumentsAreNamed) {
  EXPECT_THROW(DeferredLink({}, {}, std::chrono::milliseconds(1)), std::invalid_argument);
  LateRobot late;
  try {
    DeferredLink link(late.Opener(), {}, std::chrono::milliseconds(-5));
    FAIL() << "a negative retry must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-5"), std::string::npos) << e.what();
  }
}

TEST(ConsoleDeferredLinkTest, TheSessionSaysWaitingUntilTheRobotComes) {
  LateRobot late;
  DeferredLink deferred(late.Opener(), {}, std::chrono::milliseconds(1));
  SupervisedLink link(deferred);
  FakeLearner learner(link);
  FrameMonitor frames(link);
  SessionConfig config;
  config.population_dir = std::filesystem::temp_directory_path() / "naoxcs-deferred-link-test";
  {
    Session session(learner, link, frames, config);
    nlohmann::json c = session.State()["connection"];
    EXPECT_EQ(c["server"], "waiting");
    ASSERT_EQ(c["warnings"].size(), 1u) << c.dump();
    EXPECT_NE(c["warnings"][0].get<std::string>().find("waiting for the robot"), std::string::npos);
    late.up = true;
    ASSERT_TRUE(WaitFor([&] { return session.State()["connection"]["server"] == "connected"; }))
        << session.State()["connection"].dump();
    EXPECT_EQ(session.Execute("step", {})["steps_total"], 1);
  }
  frames.Stop();
}

}  // namespace
}  // namespace naoxcs::console
