// naoxcs-client console --terminal as an operator uses it: under a pseudo-terminal (the line
// editor: prompt, TAB completion, history, the live status line) and from a pipe (line by line,
// the same tables), the real binary with an in-process sim.

#include <gtest/gtest.h>
#include <httplib.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/console/terminal_process.hpp"

namespace naoxcs::console {
namespace {

using namespace std::chrono_literals;
using testing::TerminalProcess;

constexpr auto kWait = 20s;  // generous: a sanitized build starts slowly
constexpr const char* kPrompt = "naoxcs> ";
constexpr const char* kUp = "\x1b[A";

class TerminalPtyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("naoxcs-terminal-pty-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  std::vector<std::string> Argv(std::vector<std::string> extra = {}) const {
    std::vector<std::string> argv = {std::string(NAOXCS_BINARY_DIR) + "/bin/naoxcs-client"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    for (const char* a : {"console", "--link", "inprocess", "--scenario", "two-left", "--terminal",
                          "--port", "0", "--step-delay-ms", "20"}) {
      argv.emplace_back(a);
    }
    argv.push_back("--population-dir");
    argv.push_back((dir_ / "populations").string());
    return argv;
  }
  std::vector<std::pair<std::string, std::string>> Env() const {
    return {{"TERM", "xterm"}, {"NAOXCS_CONSOLE_HISTORY", history().string()}};
  }
  std::filesystem::path history() const { return dir_ / "history"; }

  std::filesystem::path dir_;
};

// Waits for `needle` after `from` and returns the position after it; fails the test saying what
// was awaited and what the terminal showed.
std::size_t Shown(TerminalProcess& process, const std::string& needle, std::size_t from) {
  // After a first failure the terminal is not where the test thinks: no more waiting.
  if (::testing::Test::HasFailure()) return process.plain().size();
  const std::size_t found = process.WaitFor(needle, from, kWait);
  if (found == std::string::npos) {
    ADD_FAILURE() << "waited for '" << needle << "'; the terminal showed:\n" << process.plain();
    return process.plain().size();
  }
  return found + needle.size();
}

// Under load the robot may come up after the first prompt, and a command typed then is refused:
// waits for a status line that no longer says "server waiting" and returns where it ends.
std::size_t AwaitRobotOnTerminal(TerminalProcess& process, std::size_t from) {
  while (!::testing::Test::HasFailure()) {
    const std::size_t line = Shown(process, " steps | mode ", from);
    const std::size_t end = Shown(process, "\n", line);
    if (process.plain().substr(line, end - line).find("server waiting") == std::string::npos) {
      return end;
    }
    from = end;
  }
  return process.plain().size();
}

TEST_F(TerminalPtyTest, EditorCompletesRecallsAndPrintsTables) {
  TerminalProcess console(Argv(), Env(), /*pty=*/true);
  std::size_t at = Shown(console, "[idle] no trial yet | 0 steps | mode paper", 0);
  at = AwaitRobotOnTerminal(console, at - std::string("[idle] no trial yet").size());
  at = Shown(console, kPrompt, at);

  // A unique prefix completes to the whole name and a space; Enter runs it.
  console.Type("ste\t");
  at = Shown(console, "naoxcs> step ", at - std::string(kPrompt).size());
  console.Type("\r");
  at = Shown(console, "ok run_state=paused steps_total=1", at);
  // The status line above the next prompt has the step.
  at = Shown(console, "[paused] trial 1 explore, step 1 | 1 steps | mode paper", at);
  at = Shown(console, kPrompt, at);

  // An ambiguous prefix lists the choices; argument keys and values complete too.
  console.Type("st\t");
  at = Shown(console, "start  state  status  step  stop  strategy", at);
  console.Type("\x15popu\tli\t3\r");  // Ctrl-U empties the line first
  at = Shown(console, "population limit=3", at);
  at = Shown(console, "prediction  error  fitness", at);
  at = Shown(console, "shown of", at);
  // Each line is typed at a prompt: keys typed while a command runs meet the terminal's own
  // echo (the editor is not reading then), and a Ctrl-D there would be the kernel's end of line.
  at = Shown(console, kPrompt, at);

  console.Type("mode exploit\r");
  at = Shown(console, "ok mode=exploit run_state=paused", at);
  at = Shown(console, kPrompt, at);
  console.Type("state\r");
  at = Shown(console, "mode          exploit, strategy consistent", at);
  at = Shown(console, "last step     ", at);
  at = Shown(console, kPrompt, at);

  // Up, up: the line before the last comes back, and Enter runs it again.
  console.Type(std::string(kUp) + kUp);
  at = Shown(console, "mode exploit", at);
  console.Type("\x15mode paper\r");
  at = Shown(console, "ok mode=paper run_state=paused", at);
  at = Shown(console, kPrompt, at);

  // Ctrl-R finds the newest line with what is typed, and Enter runs it again.
  console.Type("\x12popu");
  at = Shown(console, "population limit=3", at);
  console.Type("\r");
  at = Shown(console, "prediction  error  fitness", at);
  at = Shown(console, kPrompt, at);

  // An error is the message, without an HTTP status.
  console.Type("head 0.9 0\r");
  at = Shown(console, "error: head target (yaw 0.9, pitch 0) is outside", at);
  EXPECT_EQ(console.plain().find("error 4"), std::string::npos) << console.plain();
  at = Shown(console, kPrompt, at);

  // The prompt comes once the editor has the terminal: a key typed at once is the editor's, not
  // the kernel's (a Ctrl-D there would be the kernel's end of input).
  EXPECT_FALSE(console.TerminalEditsLines());
  // Ctrl-D on an empty line ends the client, which gives the terminal back.
  console.Type("\x04");
  EXPECT_EQ(console.WaitExit(kWait), 0) << console.plain();
  std::ifstream saved(history());
  std::stringstream lines;
  lines << saved.rdbuf();
  // libedit's history file encodes a space as \040.
  EXPECT_NE(lines.str().find("\nmode\\040exploit\n"), std::string::npos)
      << "history file: " << lines.str();
}

TEST_F(TerminalPtyTest, StatusLineFollowsTheRunWhileAPartLineWaits) {
  TerminalProcess console(Argv(), Env(), /*pty=*/true);
  std::size_t at = Shown(console, kPrompt, AwaitRobotOnTerminal(console, 0));
  console.Type("start\r");
  at = Shown(console, "ok run_state=running", at);
  at = Shown(console, kPrompt, at);
  // Something typed but not entered: the status above it is rewritten in place (the cursor goes
  // up a row, ESC [ A) and the prompt comes back with the half-typed line.
  console.Type("tri");
  at = Shown(console, "naoxcs> tri", at - std::string(kPrompt).size());
  const std::size_t raw_before = console.output().size();
  at = Shown(console, "[running] trial", at);
  at = Shown(console, "naoxcs> tri", at);
  EXPECT_NE(console.output().find("\x1b[A", raw_before), std::string::npos)
      << "the status line was not rewritten in place";
  // The line typed still works: its end and Enter.
  console.Type("als 3\r");
  at = Shown(console, "naoxcs> trials 3\n", at - std::string("naoxcs> tri").size());
  const std::size_t answer_end = Shown(console, kPrompt, at);
  const std::string answer = console.plain().substr(at, answer_end - at);
  EXPECT_TRUE(answer.find("trial  kind     goal  steps  payoff") != std::string::npos ||
              answer.find("no trials finished yet") != std::string::npos)
      << answer;
  console.Type("quit\r");
  EXPECT_EQ(console.WaitExit(kWait), 0) << console.plain();
}

TEST_F(TerminalPtyTest, StatusRefreshLeavesAQuotedKeyToTheOperator) {
  TerminalProcess console(Argv(), Env(), /*pty=*/true);
  std::size_t at = Shown(console, kPrompt, AwaitRobotOnTerminal(console, 0));
  console.Type("start\r");
  at = Shown(console, "ok run_state=running", at);
  at = Shown(console, kPrompt, at);
  // Ctrl-V: the next key goes into the line as it is. Two status refreshes while the editor waits
  // for it (the run moves the status on) must not be taken for that key.
  console.Type("\x16");
  at = Shown(console, "[running] trial", at);
  at = Shown(console, "[running] trial", at);
  console.Type("x");
  at = Shown(console, "naoxcs> x", at);
  console.Type("\r");
  at = Shown(console, "error: unknown command 'x'", at);
  EXPECT_EQ(console.plain().find("^]"), std::string::npos) << console.plain();
  at = Shown(console, kPrompt, at);
  console.Type("quit\r");
  EXPECT_EQ(console.WaitExit(kWait), 0) << console.plain();
}

// A log line that comes while a line is half typed goes above the status line, and the prompt
// and the typed part come back under it, still being edited (the log used to be written into the
// typed line, after its last key). The log line is the emergency stop's warning, the stop sent
// through the console's HTTP API as the page would.
TEST_F(TerminalPtyTest, LogLineGoesAboveAHalfTypedLine) {
  TerminalProcess console(Argv(), Env(), /*pty=*/true);
  const std::size_t listening = Shown(console, "console listening on http://127.0.0.1:", 0);
  std::size_t at = Shown(console, "/", listening);
  const int port = std::stoi(console.plain().substr(listening, at - 1 - listening));
  at = Shown(console, kPrompt, AwaitRobotOnTerminal(console, at));
  console.Type("sta");
  const std::size_t typed = Shown(console, "naoxcs> sta", at - std::string(kPrompt).size());
  ASSERT_FALSE(HasFailure());

  httplib::Client http("127.0.0.1", port);
  http.set_read_timeout(10, 0);
  const auto page = http.Get("/");
  ASSERT_TRUE(page && page->status == 200) << "GET / on port " << port;
  const std::string slot = "name=\"naoxcs-token\" content=\"";
  const std::size_t token_at = page->body.find(slot);
  ASSERT_NE(token_at, std::string::npos) << page->body;
  const std::string token =
      page->body.substr(token_at + slot.size(),
                        page->body.find('"', token_at + slot.size()) - token_at - slot.size());
  const auto stop = http.Post("/api/command/emergency-stop", {{"X-Naoxcs-Token", token}}, "{}",
                              "application/json");
  ASSERT_TRUE(stop && stop->status == 200) << (stop ? stop->body : "no answer");

  const std::size_t warning = Shown(console, "console: emergency stop engaged", typed);
  ASSERT_FALSE(HasFailure());
  // The log line starts a row of its own: its time stamp does not follow the typed "sta" (the
  // plain text drops the carriage returns, so the terminal's own bytes are looked at).
  const std::string& raw = console.output();
  bool stamp_after_typed = false;
  for (std::size_t at_sta = raw.find("sta"); at_sta != std::string::npos && !stamp_after_typed;
       at_sta = raw.find("sta", at_sta + 1)) {
    const std::size_t d = at_sta + 3;
    stamp_after_typed = d + 2 < raw.size() && std::isdigit(static_cast<unsigned char>(raw[d])) &&
                        std::isdigit(static_cast<unsigned char>(raw[d + 1])) && raw[d + 2] == ':';
  }
  EXPECT_FALSE(stamp_after_typed) << "the log line was written into the typed line: "
                                  << console.plain();
  // Under it the status (halted now), then the prompt with the typed part, which takes more keys.
  at = Shown(console, "[halted]", warning);
  at = Shown(console, "naoxcs> sta", at);
  console.Type("te\r");
  at = Shown(console, "mode          ", at);
  at = Shown(console, kPrompt, at);
  console.Type("quit\r");
  EXPECT_EQ(console.WaitExit(kWait), 0) << console.plain();
}

// From a pipe the robot may still be coming up when the first line is read: asks for the state
// (`ask`, one question at a time) until it says the server is connected, and returns where the
// output after that answer starts.
std::size_t AwaitRobot(TerminalProcess& console, const std::string& ask) {
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  std::size_t from = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    console.Type(ask);
    const std::size_t at = console.WaitFor("{\"connection\"", from, kWait);
    if (at == std::string::npos) break;
    const std::size_t end = console.WaitFor("\n", at, kWait);
    if (end == std::string::npos) break;
    const std::string answer = console.plain().substr(at, end - at);
    if (answer.find("\"server\":\"connected\"") != std::string::npos) return end + 1;
    from = end + 1;
    std::this_thread::sleep_for(50ms);
  }
  ADD_FAILURE() << "the console's robot did not connect within 20 s:\n" << console.output();
  return console.plain().size();
}

TEST_F(TerminalPtyTest, PipeIsReadLineByLineWithTheSameTables) {
  TerminalProcess console(Argv(), Env(), /*pty=*/false);
  const std::size_t after = AwaitRobot(console, "state --json\n");
  console.Type("step\nstate\ntrials\npopulation\nhead 0.9 0\nstate --json\nbogus-command\nquit\n");
  console.CloseInput();
  ASSERT_EQ(console.WaitExit(kWait), 0) << console.output();
  const std::string out = console.output().substr(after - 1);  // from the newline before
  EXPECT_EQ(out.find(kPrompt), std::string::npos) << "no prompt from a pipe:\n" << out;
  EXPECT_EQ(out.find('\x1b'), std::string::npos) << "no terminal control from a pipe:\n" << out;
  EXPECT_NE(out.find("ok run_state=paused steps_total=1\n"), std::string::npos) << out;
  EXPECT_NE(out.find("\nrun           paused\n"), std::string::npos) << out;
  EXPECT_NE(out.find("no trials finished yet\n"), std::string::npos) << out;
  EXPECT_NE(out.find("id  condition  action  prediction  error  fitness  exp  num  set"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("\nerror: head target"), std::string::npos) << out;
  EXPECT_NE(out.find("\nerror: unknown command 'bogus-command'"), std::string::npos) << out;
  // `--json` on a line: the API's JSON, one line.
  const std::size_t brace = out.find("\n{\"connection\"");
  ASSERT_NE(brace, std::string::npos) << out;
  const auto state =
      nlohmann::json::parse(out.substr(brace + 1, out.find('\n', brace + 1) - brace - 1));
  EXPECT_EQ(state["steps_total"], 1);
}

TEST_F(TerminalPtyTest, JsonFlagKeepsTheApiAnswersForScripts) {
  TerminalProcess console(Argv({"--json"}), Env(), /*pty=*/false);
  const std::size_t after = AwaitRobot(console, "state\n");
  console.Type("step\ntrials\nhead 0.9 0\n");
  console.CloseInput();
  ASSERT_EQ(console.WaitExit(kWait), 0) << console.output();
  EXPECT_LT(console.output().find("{\"port\""), after) << "the URL first:\n" << console.output();
  std::istringstream lines(console.output().substr(after));
  std::vector<nlohmann::json> answers;
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty() && line.front() == '{') answers.push_back(nlohmann::json::parse(line));
    if (!line.empty() && line.front() == '[') answers.push_back(nlohmann::json::parse(line));
  }
  ASSERT_EQ(answers.size(), 3u) << console.output();  // the three answers after the state
  EXPECT_EQ(answers[0]["steps_total"], 1) << console.output();
  EXPECT_EQ(answers[1], nlohmann::json::array());
  EXPECT_EQ(answers[2]["status"], 400);
  EXPECT_NE(answers[2]["error"].get<std::string>().find("head target"), std::string::npos);
}

}  // namespace
}  // namespace naoxcs::console
