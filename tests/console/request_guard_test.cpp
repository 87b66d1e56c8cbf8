#include "client/console/request_guard.hpp"

#include <gtest/gtest.h>
#include <httplib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "client/console/command_error.hpp"
#include "client/console/console_server.hpp"
#include "tests/console/rig.hpp"

namespace naoxcs::console {
namespace {

using nlohmann::json;

constexpr const char* kToken = "0123456789abcdef0123456789abcdef";

// The status Check() refuses `request` with, or 0 when it lets it in.
int Refusal(const RequestGuard& guard, const GuardedRequest& request, bool changes_state) {
  try {
    guard.Check(request, changes_state);
    return 0;
  } catch (const CommandError& e) {
    return e.status();
  }
}

TEST(RequestGuardTest, LoopbackLetsInThePageAndRefusesOtherOrigins) {
  const RequestGuard guard("127.0.0.1", 8080, kToken);
  EXPECT_FALSE(guard.token_for_reads());
  GuardedRequest page = GuardedRequest{
      "POST", "127.0.0.1:8080", "http://127.0.0.1:8080", "same-origin", kToken, "", ""};
  EXPECT_EQ(Refusal(guard, page, true), 0);
  for (const char* host : {"localhost:8080", "LOCALHOST:8080", "[::1]:8080"}) {
    GuardedRequest other = page;
    other.host = host;
    other.origin = std::string("http://") + host;
    EXPECT_EQ(Refusal(guard, other, true), 0) << host;
  }
  struct Case {
    const char* what;
    GuardedRequest request;
  };
  const std::vector<Case> refused = {
      {"DNS rebinding", GuardedRequest{"POST", "attacker.example:8080", "", "", kToken, "", ""}},
      {"another port", GuardedRequest{"POST", "127.0.0.1:8081", "", "", kToken, "", ""}},
      {"no port (80)", GuardedRequest{"POST", "127.0.0.1", "", "", kToken, "", ""}},
      {"bad port", GuardedRequest{"POST", "127.0.0.1:80a80", "", "", kToken, "", ""}},
      {"no Host", GuardedRequest{"POST", "", "", "", kToken, "", ""}},
      {"foreign Origin",
       GuardedRequest{"POST", "127.0.0.1:8080", "http://evil.example", "", kToken, "", ""}},
      {"null Origin", GuardedRequest{"POST", "127.0.0.1:8080", "null", "", kToken, "", ""}},
      {"cross-site", GuardedRequest{"POST", "127.0.0.1:8080", "", "cross-site", kToken, "", ""}},
      {"no token", GuardedRequest{"POST", "127.0.0.1:8080", "", "", "", "", ""}},
      {"wrong token", GuardedRequest{"POST", "127.0.0.1:8080", "", "",
                                     "0123456789abcdef0123456789abcdee", "", ""}},
      {"token in the cookie only", GuardedRequest{"POST", "127.0.0.1:8080", "", "", "", "",
                                                  std::string("naoxcs_token=") + kToken}},
  };
  for (const Case& c : refused) EXPECT_GE(Refusal(guard, c.request, true), 400) << c.what;
  // Reads on loopback need no token, but the same Host and Origin checks.
  EXPECT_EQ(Refusal(guard, GuardedRequest{"GET", "127.0.0.1:8080", "", "", "", "", ""}, false), 0);
  EXPECT_EQ(
      Refusal(guard, GuardedRequest{"GET", "attacker.example:8080", "", "", "", "", ""}, false),
      403);
  EXPECT_EQ(
      Refusal(guard, GuardedRequest{"GET", "127.0.0.1:8080", "http://x.y", "", "", "", ""}, false),
      403);
}

TEST(RequestGuardTest, BeyondLoopbackEveryRequestNeedsTheToken) {
  const RequestGuard guard("0.0.0.0", 8080, kToken);
  EXPECT_TRUE(guard.token_for_reads());
  const GuardedRequest bare{"GET", "robot-lab.example:8080", "", "", "", "", ""};
  EXPECT_EQ(Refusal(guard, bare, false), 403);
  GuardedRequest with = bare;
  with.token_query = kToken;
  EXPECT_EQ(Refusal(guard, with, false), 0) << "the printed URL's ?token=";
  with = bare;
  with.cookie = std::string("theme=dark; naoxcs_token=") + kToken;
  EXPECT_EQ(Refusal(guard, with, false), 0) << "the cookie the page got";
  with.method = "POST";
  EXPECT_EQ(Refusal(guard, with, true), 403) << "a command needs the header, not the cookie";
  with.token_header = kToken;
  EXPECT_EQ(Refusal(guard, with, true), 0);
  const RequestGuard bound("192.0.2.10", 8080, kToken);
  EXPECT_EQ(
      Refusal(bound, GuardedRequest{"GET", "attacker.example:8080", "", "", kToken, "", ""}, false),
      403)
      << "bound to one address, the Host must name it";
  EXPECT_EQ(Refusal(bound, GuardedRequest{"GET", "192.0.2.10:8080", "", "", kToken, "", ""}, false),
            0);
}

TEST(RequestGuardTest, CommandArgumentsAreExactlyOneJsonObject) {
  EXPECT_EQ(RequestGuard::CommandArguments("application/json", R"({"mode":"explore"})"),
            json({{"mode", "explore"}}));
  EXPECT_EQ(RequestGuard::CommandArguments("application/json; charset=utf-8", "{}"),
            json::object());
  EXPECT_EQ(RequestGuard::CommandArguments("Application/JSON;charset=UTF-8", "{}"), json::object());
  struct Case {
    const char* type;
    const char* body;
    int status;
  };
  const std::vector<Case> refused = {
      {"application/x-www-form-urlencoded", "", 415},
      {"application/x-www-form-urlencoded", "mode=explore", 415},
      {"multipart/form-data; boundary=x", "--x\r\n\r\n--x--", 415},
      {"text/plain", "{}", 415},
      {"application/jsonfoo", "{}", 415},
      {"application/json; charset=latin1", "{}", 415},
      {"application/json; charset=utf-8; x=y", "{}", 415},
      {"", "{}", 415},
      {"application/json", "", 400},
      {"application/json", "[]", 400},
      {"application/json", "null", 400},
      {"application/json", "{not json", 400},
      {"application/json", "{\"a\":[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]}", 400},
  };
  for (const Case& c : refused) {
    try {
      RequestGuard::CommandArguments(c.type, c.body);
      ADD_FAILURE() << "accepted " << c.type << " " << c.body;
    } catch (const CommandError& e) {
      EXPECT_EQ(e.status(), c.status) << c.type << " " << c.body << ": " << e.what();
    }
  }
}

// The reproductions, over HTTP against a running console.
class ConsoleServerGuardTest : public ::testing::Test {
 protected:
  void SetUp() override {
    web_ = rig_.dir.parent_path() / (rig_.dir.filename().string() + "-web");
    std::filesystem::create_directories(web_);
    std::ofstream(web_ / "index.html")
        << "<html><head><meta name=\"naoxcs-token\" content=\"\"></head>"
        << "<body><img id=\"camera\" alt=\"camera view\"></body></html>\n";
    ServerConfig config;
    config.port = 0;
    config.web_root = web_;
    server_ = std::make_unique<ConsoleServer>(*rig_.session, rig_.frames, config, nullptr);
    server_->Start();
  }
  void TearDown() override {
    server_.reset();
    std::filesystem::remove_all(web_);
  }

  httplib::Result Send(const char* method, const std::string& path, httplib::Headers headers,
                       const std::string& body, const std::string& type) {
    httplib::Client c("127.0.0.1", server_->port());
    c.set_read_timeout(5, 0);
    if (std::string(method) == "OPTIONS") return c.Options(path.c_str(), headers);
    if (std::string(method) == "GET") return c.Get(path.c_str(), headers);
    return c.Post(path.c_str(), headers, body, type.c_str());
  }

  std::string own_host() const { return "127.0.0.1:" + std::to_string(server_->port()); }

  testing::Rig rig_;
  std::filesystem::path web_;
  std::unique_ptr<ConsoleServer> server_;
};

TEST_F(ConsoleServerGuardTest, ReproductionsOfCrossSiteRequestsAreRefused) {
  const std::string token = server_->token();
  ASSERT_EQ(token.size(), 32u);
  struct Case {
    const char* what;
    httplib::Headers headers;
    std::string body;
    std::string type;
    int status;
  };
  const std::vector<Case> cases = {
      {"curl -XPOST -H 'Origin: http://evil.example' -H 'Content-Type: "
       "application/x-www-form-urlencoded' --data-binary ''",
       {{"Origin", "http://evil.example"}},
       "",
       "application/x-www-form-urlencoded",
       403},
      {"an empty form post (no Origin, no token)",
       {},
       "",
       "application/x-www-form-urlencoded",
       403},
      {"an empty form post with the token",
       {{"X-Naoxcs-Token", token}},
       "",
       "application/x-www-form-urlencoded",
       415},
      {"an empty JSON post with the token",
       {{"X-Naoxcs-Token", token}},
       "",
       "application/json",
       400},
      {"a multipart post with the token",
       {{"X-Naoxcs-Token", token}},
       "--b\r\nContent-Disposition: form-data; name=\"a\"\r\n\r\n1\r\n--b--\r\n",
       "multipart/form-data; boundary=b",
       415},
      {"application/jsonfoo", {{"X-Naoxcs-Token", token}}, "{}", "application/jsonfoo", 415},
      {"DNS rebinding: Host: attacker.example",
       {{"X-Naoxcs-Token", token}, {"Host", "attacker.example"}},
       "{}",
       "application/json",
       403},
      {"JSON without the token", {}, "{}", "application/json", 403},
      {"a cross-site fetch",
       {{"X-Naoxcs-Token", token}, {"Sec-Fetch-Site", "cross-site"}},
       "{}",
       "application/json",
       403},
  };
  for (const char* command : {"start", "release", "stop", "head-reset"}) {
    for (const Case& c : cases) {
      auto res = Send("POST", std::string("/api/command/") + command, c.headers, c.body, c.type);
      ASSERT_TRUE(res) << c.what;
      EXPECT_EQ(res->status, c.status) << command << ": " << c.what << ": " << res->body;
      EXPECT_FALSE(res->has_header("Access-Control-Allow-Origin")) << c.what;
    }
  }
  EXPECT_EQ(rig_.robot.commands().size(), 0u) << "no refused request moved the head";
  EXPECT_EQ(rig_.session->State()["run_state"], "idle") << "no refused request started the run";
  // The page's own request goes through, with `charset=utf-8` too.
  auto res = Send("POST", "/api/command/start",
                  {{"X-Naoxcs-Token", token}, {"Origin", "http://" + own_host()}}, "{}",
                  "application/json; charset=utf-8");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200) << res->body;
  EXPECT_EQ(rig_.session->State()["run_state"], "running");
}

TEST_F(ConsoleServerGuardTest, ReadsAreRefusedToOtherHostsAndNoCorsIsGranted) {
  for (const char* path : {"/", "/api/state", "/api/trials", "/index.html"}) {
    auto res = Send("GET", path, {{"Host", "attacker.example"}}, "", "");
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 403) << path << " read through DNS rebinding";
    res = Send("GET", path, {{"Origin", "http://evil.example"}}, "", "");
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 403) << path << " read by another origin's page";
    res = Send("GET", path, {}, "", "");
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 200) << path;
    EXPECT_FALSE(res->has_header("Access-Control-Allow-Origin")) << path;
  }
  auto res = Send("OPTIONS", "/api/command/start",
                  {{"Origin", "http://evil.example"},
                   {"Access-Control-Request-Method", "POST"},
                   {"Access-Control-Request-Headers", "content-type,x-naoxcs-token"}},
                  "", "");
  ASSERT_TRUE(res);
  EXPECT_GE(res->status, 400) << "a preflight is refused";
  EXPECT_FALSE(res->has_header("Access-Control-Allow-Origin"));
  EXPECT_FALSE(res->has_header("Access-Control-Allow-Headers"));
}

TEST_F(ConsoleServerGuardTest, ThePageCarriesThisStartsToken) {
  auto res = Send("GET", "/", {}, "", "");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  EXPECT_NE(res->body.find("content=\"" + server_->token() + "\""), std::string::npos) << res->body;
  EXPECT_EQ(server_->url(), "http://127.0.0.1:" + std::to_string(server_->port()) + "/")
      << "on loopback the URL needs no token";
  // Another start, another token.
  ServerConfig config;
  config.port = 0;
  ConsoleServer other(*rig_.session, rig_.frames, config, nullptr);
  other.Start();
  EXPECT_NE(other.token(), server_->token());
}

// The camera stream starts with the page (a fresh page's frame within 0.5 s at the fastest pace,
// scripts/console-soak.sh): each page is served with a stream URL of its own in the image's src.
TEST_F(ConsoleServerGuardTest, EachPageIsServedWithACameraStreamOfItsOwn) {
  auto src = [this]() -> std::string {
    auto res = Send("GET", "/", {}, "", "");
    if (!res || res->status != 200) return "no page";
    const std::string key = "<img id=\"camera\" alt=\"camera view\" src=\"";
    const std::size_t at = res->body.find(key);
    if (at == std::string::npos) return "no camera src in: " + res->body;
    const std::size_t end = res->body.find('"', at + key.size());
    return res->body.substr(at + key.size(), end - at - key.size());
  };
  const std::string first = src();
  const std::string second = src();
  EXPECT_EQ(first.rfind("api/stream.mjpg?t=", 0), 0u) << first;
  EXPECT_EQ(second.rfind("api/stream.mjpg?t=", 0), 0u) << second;
  EXPECT_NE(first, second) << "two pages' streams share a URL, and a browser would queue one";
}

TEST_F(ConsoleServerGuardTest, ASecondConsoleOnThePortFailsToBind) {
  ServerConfig config;
  config.port = server_->port();
  ConsoleServer second(*rig_.session, rig_.frames, config, nullptr);
  try {
    second.Start();
    FAIL() << "a second console listens on port " << config.port;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("in use"), std::string::npos) << e.what();
  }
  // The first one still answers every request (none goes astray).
  for (int i = 0; i < 10; ++i) {
    auto res = Send("POST", "/api/command/stop", {{"X-Naoxcs-Token", server_->token()}}, "{}",
                    "application/json");
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 200) << res->body;
  }
}

}  // namespace
}  // namespace naoxcs::console
