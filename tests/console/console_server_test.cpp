#include "client/console/console_server.hpp"

#include <gtest/gtest.h>
#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <thread>
#include <vector>

#include "tests/console/rig.hpp"

namespace naoxcs::console {
namespace {

using nlohmann::json;

cv::Mat FakeMask(const msg::CameraFrame& frame) {
  return cv::Mat(static_cast<int>(frame.height), static_cast<int>(frame.width), CV_8UC3,
                 cv::Scalar(0, 0, 255));
}

class ConsoleServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ServerConfig config;
    config.port = 0;
    server_ = std::make_unique<ConsoleServer>(*rig_.session, rig_.frames, config, FakeMask);
    server_->Start();
  }
  void TearDown() override { server_.reset(); }

  httplib::Client Client() {
    httplib::Client c("127.0.0.1", server_->port());
    c.set_read_timeout(5, 0);
    return c;
  }

  // POSTs a command as the page does, with the token; returns {status, body}.
  std::pair<int, json> Post(const std::string& command, const json& args = json::object()) {
    auto res = Client().Post(("/api/command/" + command).c_str(), Token(), args.dump(),
                             "application/json");
    if (!res) return {0, json()};
    return {res->status, json::parse(res->body)};
  }

  httplib::Headers Token() const { return {{"X-Naoxcs-Token", server_->token()}}; }

  json Get(const std::string& path) {
    auto res = Client().Get(path.c_str());
    EXPECT_TRUE(res) << path;
    if (!res) return json();
    EXPECT_EQ(res->status, 200) << path << ": " << res->body;
    return json::parse(res->body);
  }

  testing::Rig rig_;
  std::unique_ptr<ConsoleServer> server_;
};

TEST_F(ConsoleServerTest, EveryCommandAnswers200) {
  const std::vector<std::pair<std::string, json>> commands = {
      {"mode", {{"mode", "alternate"}}},
      {"strategy", {{"strategy", "semi-uniform"}}},
      {"rates", {{"beta_p", 0.8}, {"beta_eps", 0.3}, {"beta_f", 0.4}}},
      {"step", json::object()},
      {"start", json::object()},
      {"pause", json::object()},
      {"stop", json::object()},
      {"head", {{"yaw_rad", -0.2}, {"pitch_rad", 0.1}}},
      {"head-step", {{"direction", "up"}}},
      {"head-reset", json::object()},
      {"change", {{"kind", "scenario"}, {"scenario", "two-left"}}},
      {"change", {{"kind", "move-target"}, {"yaw_rad", 0.4}, {"pitch_rad", 0.0}}},
      {"change", {{"kind", "target-at-pixel"}, {"x", 0.2}, {"y", 0.7}}},
      {"change", {{"kind", "rotate-body"}, {"yaw_rad", 0.5}}},
      {"change", {{"kind", "randomize"}, {"seed", 7}}},
      {"save", {{"name", "api.pop"}}},
      {"load", {{"name", "api.pop"}}},
      {"emergency-stop", json::object()},
      {"release", json::object()},
  };
  for (const auto& [command, args] : commands) {
    const auto [status, body] = Post(command, args);
    EXPECT_EQ(status, 200) << command << " " << args.dump() << ": " << body.dump();
    EXPECT_TRUE(body.contains("run_state")) << command;
  }
  rig_.robot.set_change_outcome(msg::ChangeOutcome::kOperatorMustAct);
  EXPECT_EQ(Post("change", {{"kind", "rotate-body"}, {"yaw_rad", 0.3}}).first, 200);
  EXPECT_EQ(Post("confirm-change").first, 200);
  EXPECT_EQ(rig_.learner.mode(), RunMode::kAlternate);
  EXPECT_DOUBLE_EQ(rig_.learner.learning_rates().fitness, 0.4);
  EXPECT_EQ(rig_.robot.changes().size(), 6u);
  EXPECT_EQ(rig_.robot.halts(), 1);
  // Every command is listed for other tools.
  std::set<std::string> listed;
  for (const json& c : Get("/api/commands")) listed.insert(c["command"].get<std::string>());
  for (const auto& [command, args] : commands) EXPECT_TRUE(listed.count(command)) << command;
}

TEST_F(ConsoleServerTest, BadParametersGet4xxWithAMessage) {
  EXPECT_EQ(Post("save", {{"name", "keep.pop"}}).first, 200);
  std::filesystem::create_directories(rig_.dir);
  std::ofstream(rig_.dir / "corrupt.pop") << "not a population\n";
  struct Case {
    std::string command;
    json args;
    int status;
    std::string says;
    std::string field;  // the argument the error names as its field, or none
  };
  const std::vector<Case> cases = {
      {"rates", {{"beta_p", 1.5}}, 400, "beta_p=1.5 (must be in (0, 1])", "beta_p"},
      {"rates", {{"beta_p", 0.5}, {"beta_f", 0.0}}, 400, "beta_f=0 (must be in (0, 1])", "beta_f"},
      {"rates", {{"beta_q", 0.5}}, 400, "unknown argument 'beta_q'", "beta_q"},
      {"mode", {{"mode", "sometimes"}}, 400, "unknown mode 'sometimes'", ""},
      {"mode", json::object(), 400, "missing argument 'mode'", "mode"},
      {"strategy", {{"strategy", "greedy"}}, 400, "unknown explore strategy 'greedy'", ""},
      {"head", {{"yaw_rad", 0.0}, {"pitch_rad", -0.9}}, 400, "outside the manual limits", ""},
      {"head",
       {{"yaw_rad", "left"}, {"pitch_rad", 0.0}},
       400,
       "must be a finite number",
       "yaw_rad"},
      {"head-step", {{"direction", "sideways"}}, 400, "unknown direction", ""},
      {"change", {{"kind", "teleport"}}, 400, "unknown change kind", ""},
      {"change",
       {{"kind", "target-at-pixel"}, {"x", 1.5}, {"y", 0.5}},
       400,
       "must be in [0, 1]",
       ""},
      {"change", {{"kind", "scenario"}, {"scenario", ""}}, 400, "must not be empty", "scenario"},
      {"save", {{"name", "../../etc/passwd"}}, 400, "population name", "name"},
      {"save", {{"name", "keep.pop"}}, 409, "exists", "name"},
      {"load", {{"name", "nothing.pop"}}, 404, "no population file", ""},
      {"load", {{"name", "corrupt.pop"}}, 422, "current population is kept", ""},
      {"release", json::object(), 409, "not engaged", ""},
      {"confirm-change", json::object(), 409, "no environment change", ""},
      {"fly", json::object(), 404, "unknown command 'fly'", ""},
  };
  for (const Case& c : cases) {
    const auto [status, body] = Post(c.command, c.args);
    EXPECT_EQ(status, c.status) << c.command << " " << c.args.dump() << ": " << body.dump();
    ASSERT_TRUE(body.contains("error")) << body.dump();
    EXPECT_NE(body["error"].get<std::string>().find(c.says), std::string::npos)
        << c.command << ": " << body["error"];
    EXPECT_EQ(body.value("field", ""), c.field) << c.command << " " << c.args.dump();
  }
  auto res = Client().Post("/api/command/start", Token(), "{not json", "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  EXPECT_NE(res->body.find("not valid JSON"), std::string::npos);
  res = Client().Post("/api/command/start", Token(), "mode=explore",
                      "application/x-www-form-urlencoded");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 415);
  res = Client().Get("/api/population?sort=colour");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  EXPECT_NE(res->body.find("cannot sort by 'colour'"), std::string::npos);
  res = Client().Get("/api/trials?since=soon");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  rig_.robot.set_change_outcome(msg::ChangeOutcome::kRejected);
  const auto [status, body] = Post("change", {{"kind", "scenario"}, {"scenario", "mars"}});
  EXPECT_EQ(status, 422);
  EXPECT_NE(body["error"].get<std::string>().find("unknown scenario 'mars'"), std::string::npos);
  EXPECT_EQ(rig_.session->State()["run_state"], "idle") << "no refused command changed the run";
}

TEST_F(ConsoleServerTest, StateTrialsPopulationAndFrames) {
  for (int i = 0; i < 6; ++i) ASSERT_EQ(Post("step").first, 200);
  const json state = Get("/api/state");
  EXPECT_EQ(state["trials_finished"], 2);
  EXPECT_EQ(state["population"]["macro"], 2);
  EXPECT_EQ(state["framework"]["goal_memory"]["goal_bits"], "000010000");
  const json trials = Get("/api/trials?since=1");
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_EQ(trials[0]["trial"], 2);
  // The plots' history: with so few trials, all of them in full and no bucket yet.
  const json plot = Get("/api/plot");
  EXPECT_EQ(plot["trials"], 2);
  EXPECT_EQ(plot["buckets"].size(), 0u);
  ASSERT_EQ(plot["recent"].size(), 2u);
  EXPECT_EQ(plot["recent"][1]["trial"], 2);
  const json pop = Get("/api/population?sort=id&order=asc");
  ASSERT_EQ(pop["classifiers"].size(), 2u);
  EXPECT_EQ(pop["classifiers"][0]["id"], 1);
  EXPECT_EQ(pop["classifiers"][1]["action_bits"], "10");
  ASSERT_TRUE(testing::WaitFor([&] { return rig_.frames.latest() != nullptr; }));
  for (const char* path : {"/api/frame.jpg", "/api/frame.jpg?mask=1"}) {
    auto res = Client().Get(path);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 200) << path;
    EXPECT_EQ(res->get_header_value("Content-Type"), "image/jpeg");
    ASSERT_GT(res->body.size(), 2u);
    EXPECT_EQ(static_cast<unsigned char>(res->body[0]), 0xFF) << "a JPEG starts with FF D8";
    EXPECT_EQ(static_cast<unsigned char>(res->body[1]), 0xD8);
  }
}

TEST_F(ConsoleServerTest, TrialsCsvIsADownloadWithAHeaderAndARowPerTrial) {
  for (int i = 0; i < 6; ++i) ASSERT_EQ(Post("step").first, 200);  // two trials of three steps
  auto res = Client().Get("/api/trials.csv");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->get_header_value("Content-Type"), "text/csv; charset=utf-8");
  EXPECT_NE(res->get_header_value("Content-Disposition").find("attachment"), std::string::npos);
  EXPECT_EQ(res->body, std::string(TrialLog::kHeader) + "\n" + "1,0,1,3,1200,1,2,0,learning\n" +
                           "2,0,1,3,1200,2,4,0,learning\n");
}

TEST_F(ConsoleServerTest, ConcurrentViewersEachGetEventsAndFrames) {
  rig_.robot.set_delay(std::chrono::milliseconds(5));
  ASSERT_EQ(Post("start").first, 200);
  constexpr int kViewers = 4;
  std::atomic<int> event_viewers_done{0};
  std::atomic<int> frame_viewers_done{0};
  std::vector<std::thread> viewers;
  for (int v = 0; v < kViewers; ++v) {
    viewers.emplace_back([&] {
      std::string seen;
      int states = 0;
      Client().Get("/api/events", [&](const char* data, std::size_t n) {
        seen.append(data, n);
        std::size_t pos = 0;
        states = 0;
        while ((pos = seen.find("event: state\n", pos)) != std::string::npos) {
          ++states;
          ++pos;
        }
        return states < 3;  // three states, then hang up
      });
      if (states >= 3 && seen.find("event: trial\n") != std::string::npos) ++event_viewers_done;
    });
    viewers.emplace_back([&] {
      std::string seen;
      int frames = 0;
      Client().Get("/api/stream.mjpg", [&](const char* data, std::size_t n) {
        seen.append(data, n);
        frames = 0;
        std::size_t pos = 0;
        while ((pos = seen.find("Content-Type: image/jpeg", pos)) != std::string::npos) {
          ++frames;
          ++pos;
        }
        return frames < 3;
      });
      if (frames >= 3) ++frame_viewers_done;
    });
  }
  ASSERT_TRUE(
      testing::WaitFor([&] { return Get("/api/state")["connection"]["backend"] == "fake"; }));
  for (int i = 0; i < 20; ++i) EXPECT_EQ(Get("/api/state")["connection"]["backend"], "fake");
  for (auto& t : viewers) t.join();
  EXPECT_EQ(event_viewers_done.load(), kViewers) << "each viewer sees states and finished trials";
  EXPECT_EQ(frame_viewers_done.load(), kViewers) << "each viewer sees three frames";
  EXPECT_TRUE(testing::WaitFor([&] { return server_->open_streams() == 0; }))
      << "streams end when their viewer hangs up";
}

TEST_F(ConsoleServerTest, EachStreamedFrameIsClosedByItsBoundary) {
  // A browser shows a multipart part once the boundary after it arrives: the newest frame must
  // be followed by one at once, not only when the next frame comes (none comes while paused).
  ASSERT_EQ(Post("step").first, 200);
  ASSERT_TRUE(testing::WaitFor([&] { return rig_.frames.latest() != nullptr; }));
  const std::string part = "--naoxcsframe\r\nContent-Type: image/jpeg\r\n\r\n";
  std::string seen;
  std::string jpeg;
  httplib::Client c = Client();
  c.set_read_timeout(3, 0);
  c.Get("/api/stream.mjpg", [&](const char* data, std::size_t n) {
    seen.append(data, n);
    const std::size_t end = seen.find("\r\n" + part, part.size());
    if (seen.rfind(part, 0) != 0 || end == std::string::npos) return true;
    jpeg = seen.substr(part.size(), end - part.size());
    return false;
  });
  ASSERT_EQ(seen.rfind(part, 0), 0u) << "the stream opens with the boundary and a part's headers";
  ASSERT_GT(jpeg.size(), 4u) << "the first frame's part is not followed by the next boundary "
                                "and headers ("
                             << seen.size() << " bytes came)";
  EXPECT_EQ(static_cast<unsigned char>(jpeg[0]), 0xFF);
  EXPECT_EQ(static_cast<unsigned char>(jpeg[1]), 0xD8);
  EXPECT_EQ(static_cast<unsigned char>(jpeg[jpeg.size() - 2]), 0xFF) << "a whole JPEG";
  EXPECT_EQ(static_cast<unsigned char>(jpeg.back()), 0xD9);
}

TEST_F(ConsoleServerTest, StopEndsOpenStreams) {
  std::thread viewer(
      [&] { Client().Get("/api/events", [](const char*, std::size_t) { return true; }); });
  ASSERT_TRUE(testing::WaitFor([&] { return server_->open_streams() == 1; }));
  server_->Stop();
  viewer.join();
  EXPECT_EQ(server_->open_streams(), 0);
}

TEST(ConsoleServerConfigTest, BadFieldsAreNamed) {
  ServerConfig config;
  config.port = 70000;
  config.threads = 1;
  try {
    config.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("port"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("threads"), std::string::npos);
  }
}

TEST(ConsoleServerConfigTest, ServesThePageFromTheWebRoot) {
  testing::Rig rig;
  ServerConfig config;
  config.port = 0;
  config.web_root = NAOXCS_CONSOLE_WEB_ROOT;
  ConsoleServer server(*rig.session, rig.frames, config, {});
  server.Start();
  httplib::Client c("127.0.0.1", server.port());
  auto res = c.Get("/");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_NE(res->body.find("naoxcs console"), std::string::npos);
  res = c.Get("/vendor/uPlot.iife.min.js");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200) << "the chart library is vendored into the build tree";
  res = c.Get("/api/frame.jpg?mask=1");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 404) << "no mask renderer was given";
  config.web_root = "/nonexistent";
  ConsoleServer bad(*rig.session, rig.frames, config, {});
  EXPECT_THROW(bad.Start(), std::runtime_error);
}

}  // namespace
}  // namespace naoxcs::console
