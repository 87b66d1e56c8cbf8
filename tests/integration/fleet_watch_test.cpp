// One controller per robot, over processes: a console watches a robot that another client
// controls (frames, head state, server status) and is refused when it tries to move the head.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>

#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "client/link/dds_robot_link.hpp"
#include "tests/integration/console_state.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

// Generous for a sanitizer build on a busy 2-core machine; each step takes well under a second.
constexpr auto kBound = 60s;
constexpr auto kPoll = 20ms;

// The console started with `--port 0 --json`: its first stdout line names the port and token.
struct Console {
  int port = 0;
  std::string token;
};

std::optional<Console> AwaitConsole(ChildProcess& console) {
  const auto deadline = std::chrono::steady_clock::now() + kBound;
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string out = console.ReadStdout();
    const auto end = out.find('\n');
    if (end != std::string::npos) {
      const json line = json::parse(out.substr(0, end));
      return Console{line.at("port").get<int>(), line.at("token").get<std::string>()};
    }
    if (console.WaitExit(0ms).has_value()) return std::nullopt;  // it died before serving
    std::this_thread::sleep_for(kPoll);
  }
  return std::nullopt;
}

class FleetWatchTest : public ServerFixture {
 protected:
  httplib::Client Client() const {
    httplib::Client c("127.0.0.1", console_.port);
    c.set_read_timeout(10, 0);
    return c;
  }

  // GET /api/state until `accept` holds (bounded); the last state read, null if none answered.
  json AwaitState(const std::function<bool(const json&)>& accept) const {
    return AwaitConsoleState(
        [this]() -> std::optional<json> {
          auto res = Client().Get("/api/state");
          if (!res || res->status != 200) return std::nullopt;
          return json::parse(res->body);
        },
        accept, kBound, kPoll);
  }

  Console console_;
};

TEST_F(FleetWatchTest, AConsoleWatchesBesideTheControllerAndIsRefusedTheHead) {
  auto server = StartServer({"--backend", "mock", "--robot-name", "watched"});
  ChildProcess probe({Binary("naoxcs-client"), "probe", "--robot", "watched", "--steps",
                      "100000000", "--connect-timeout-ms", "30000"},
                     OutputPrefix("probe"));
  client::DdsRobotLink watch(client::DdsLinkOptions{0, kBound, {}, "watched"});
  const auto busy = watch.AwaitStatus([](const msg::ServerStatus& s) { return s.busy; }, kBound);
  ASSERT_TRUE(busy.has_value()) << "the probe never took the lease\n" << Describe(probe);
  const std::string holder = busy->lease_holder;
  ASSERT_NE(holder.find("pid " + std::to_string(probe.pid())), std::string::npos) << holder;

  ChildProcess console({Binary("naoxcs-client"), "console", "--robot", "watched", "--port", "0",
                        "--json", "--connect-timeout-ms", "30000", "--log-level", "warn"},
                       OutputPrefix("console"));
  const auto started = AwaitConsole(console);
  ASSERT_TRUE(started.has_value()) << "the console did not start\n" << Describe(console);
  console_ = *started;

  // It watches: connected, the controller's frames arriving and the server's counters growing.
  const json first = AwaitState([](const json& s) {
    return s["connection"]["server"] == "connected" && FrameSeq(s) > 0 && CommandsReceived(s) > 0;
  });
  ASSERT_EQ(first["connection"]["server"], "connected") << first.dump();
  ASSERT_GT(FrameSeq(first), 0u) << "the console saw no frame\n" << first.dump();
  const json later = AwaitState([&first](const json& s) {
    return FrameSeq(s) >= FrameSeq(first) + 20 && CommandsReceived(s) > CommandsReceived(first);
  });
  EXPECT_GE(FrameSeq(later), FrameSeq(first) + 20)
      << "the console did not follow the controller's frames\n"
      << later.dump();
  EXPECT_TRUE(later["head"].is_object()) << later.dump();
  auto frame = Client().Get("/api/frame.jpg");
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->status, 200) << frame->body;
  EXPECT_EQ(frame->get_header_value("Content-Type"), "image/jpeg");

  // Moving the head needs the lease: refused, naming the holder; the controller goes on.
  const json move = {{"yaw_rad", 0.1}, {"pitch_rad", 0.0}};
  auto refused = Client().Post("/api/command/head", {{"X-Naoxcs-Token", console_.token}},
                               move.dump(), "application/json");
  ASSERT_TRUE(refused) << "the console did not answer the move";
  EXPECT_EQ(refused->status, 503) << refused->body;
  EXPECT_NE(refused->body.find("robot 'watched' is controlled by " + holder), std::string::npos)
      << refused->body;

  const json after =
      AwaitState([&later](const json& s) { return FrameSeq(s) >= FrameSeq(later) + 20; });
  EXPECT_GE(FrameSeq(after), FrameSeq(later) + 20)
      << "the console stopped watching after its refused move\n"
      << after.dump();
  EXPECT_FALSE(probe.WaitExit(0ms).has_value()) << "the controller ended\n" << Describe(probe);
  const auto status = watch.LatestStatus();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->lease_holder, holder) << "the refused console took the lease";

  console.Signal(SIGTERM);
  EXPECT_EQ(console.WaitExit(kBound).value_or(-1), 0) << Describe(console);
  probe.Signal(SIGTERM);
  EXPECT_TRUE(probe.WaitExit(kBound).has_value()) << Describe(probe);
}

}  // namespace
}  // namespace naoxcs::testing
