// Three test hosts on one bridge: naoxcs-server in `s`, a controlling client in `c`, and an
// operator console in each of `c` and `w` watching the same robot from two machines.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "tests/integration/console_state.hpp"
#include "tests/integration/network/host_session.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

// Generous for a sanitizer build on a busy 2-core machine; each step is well under a second.
constexpr auto kBound = 60s;
constexpr auto kPoll = 50ms;
constexpr const char* kRobot = "watched";

struct Answer {
  int status = 0;
  std::string body;
};

// GET `path` from a console on 127.0.0.1:`port` of network namespace `ns`. The request runs on a
// thread of its own, which alone enters the namespace (setns changes only the calling thread's),
// so the test process itself stays where it is.
std::optional<Answer> GetIn(const std::string& ns, int port, const std::string& path) {
  std::optional<Answer> answer;
  std::string error;
  std::thread request([&] {
    const std::string file = "/run/netns/" + ns;
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
      error = "cannot open " + file;
      return;
    }
    const int entered = ::setns(fd, CLONE_NEWNET);
    ::close(fd);
    if (entered != 0) {
      error = "cannot enter " + file;
      return;
    }
    httplib::Client client("127.0.0.1", port);
    client.set_connection_timeout(5, 0);
    client.set_read_timeout(10, 0);
    if (auto res = client.Get(path)) answer = Answer{res->status, res->body};
  });
  request.join();
  EXPECT_TRUE(error.empty()) << error;
  return answer;
}

// A console started with `--port 0 --json` in host `host`: its first stdout line names the port.
struct Console {
  char host = 0;
  std::unique_ptr<ChildProcess> process;
  int port = 0;
};

class ThreeHostsTest : public TestHostsTest {
 protected:
  Console StartConsole(HostSession& session, char host) {
    Console console{host, nullptr, 0};
    console.process = std::make_unique<ChildProcess>(
        session.hosts().InHost(
            host, {Binary("naoxcs-client"), "console", "--robot", kRobot, "--port", "0", "--json",
                   "--connect-timeout-ms", "30000", "--log-level", "warn"}),
        OutputPrefix(std::string("console-") + host));
    const auto deadline = std::chrono::steady_clock::now() + kBound;
    while (std::chrono::steady_clock::now() < deadline) {
      const std::string out = console.process->ReadStdout();
      if (const auto end = out.find('\n'); end != std::string::npos) {
        console.port = json::parse(out.substr(0, end)).at("port").get<int>();
        break;
      }
      if (console.process->WaitExit(0ms).has_value()) break;  // it died before serving
      std::this_thread::sleep_for(kPoll);
    }
    EXPECT_GT(console.port, 0) << "the console in host " << host << " did not start\n"
                               << Describe(*console.process);
    return console;
  }

  // GET /api/state of `console` until `accept` holds (bounded); the last state read.
  json AwaitState(HostSession& session, const Console& console,
                  const std::function<bool(const json&)>& accept) const {
    return AwaitConsoleState(
        [&]() -> std::optional<json> {
          const auto answer =
              GetIn(session.hosts().Namespace(console.host), console.port, "/api/state");
          if (!answer || answer->status != 200) return std::nullopt;
          return json::parse(answer->body);
        },
        accept, kBound, kPoll);
  }
};

TEST_F(ThreeHostsTest, TwoConsolesOnTwoHostsWatchOneServer) {
  HostSession session(TestHosts::Layout::kBridged, tag_);
  ChildProcess server(session.hosts().InHost('s', {Binary("naoxcs-server"), "--backend", "sim",
                                                   "--robot-name", kRobot, "--log-level", "warn"}),
                      OutputPrefix("server"));
  auto controller = session.StartClient(
      {"probe", "--robot", kRobot, "--steps", "100000000", "--connect-timeout-ms", "30000"}, 0,
      "controller");
  Console near = StartConsole(session, 'c');
  Console far = StartConsole(session, 'w');
  ASSERT_GT(near.port, 0);
  ASSERT_GT(far.port, 0);

  // Each console is connected, sees the controller's frames and the server's counters, and
  // keeps following them: both watch the one robot over the bridge.
  for (Console* console : {&near, &far}) {
    const json first = AwaitState(session, *console, [](const json& s) {
      return s["connection"]["server"] == "connected" && FrameSeq(s) > 0 && CommandsReceived(s) > 0;
    });
    ASSERT_EQ(first["connection"]["server"], "connected")
        << "host " << console->host << ": " << first.dump() << "\nserver " << Describe(server);
    const json later = AwaitState(session, *console, [&first](const json& s) {
      return FrameSeq(s) >= FrameSeq(first) + 20 && CommandsReceived(s) > CommandsReceived(first);
    });
    EXPECT_GE(FrameSeq(later), FrameSeq(first) + 20)
        << "the console in host " << console->host << " did not follow the frames\n"
        << later.dump();
    EXPECT_GT(CommandsReceived(later), CommandsReceived(first)) << later.dump();
    const auto frame =
        GetIn(session.hosts().Namespace(console->host), console->port, "/api/frame.jpg");
    ASSERT_TRUE(frame.has_value()) << "host " << console->host << " served no frame";
    EXPECT_EQ(frame->status, 200) << frame->body;
  }
  EXPECT_FALSE(controller->WaitExit(0ms).has_value()) << "the controller ended while watched\n"
                                                      << Describe(*controller);

  for (Console* console : {&near, &far}) {
    console->process->Signal(SIGTERM);
    EXPECT_EQ(console->process->WaitExit(kBound).value_or(-1), 0) << Describe(*console->process);
  }
  controller->Signal(SIGTERM);
  EXPECT_TRUE(controller->WaitExit(kBound).has_value()) << Describe(*controller);
  server.Signal(SIGTERM);
  EXPECT_TRUE(server.WaitExit(kBound).has_value()) << Describe(server);
}

}  // namespace
}  // namespace naoxcs::testing
