#include "client/console/terminal_console.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "client/console/command_error.hpp"
#include "tests/console/rig.hpp"

namespace naoxcs::console {
namespace {

using nlohmann::json;

TEST(TerminalConsoleTest, ParsesPositionalAndKeyValueArguments) {
  auto [name, args] = TerminalConsole::Parse("rates beta_p=0.8 beta_f=0.1");
  EXPECT_EQ(name, "rates");
  EXPECT_EQ(args, (json{{"beta_p", 0.8}, {"beta_f", 0.1}}));
  std::tie(name, args) = TerminalConsole::Parse("change scenario two-left");
  EXPECT_EQ(args, (json{{"kind", "scenario"}, {"scenario", "two-left"}}));
  std::tie(name, args) = TerminalConsole::Parse("change move-target 0.3 -0.1");
  EXPECT_EQ(args, (json{{"kind", "move-target"}, {"yaw_rad", 0.3}, {"pitch_rad", -0.1}}));
  std::tie(name, args) = TerminalConsole::Parse("  save 2024 overwrite=true");
  EXPECT_EQ(args, (json{{"name", "2024"}, {"overwrite", true}})) << "a name stays text";
  EXPECT_THROW(TerminalConsole::Parse("start now"), CommandError);
  EXPECT_THROW(TerminalConsole::Parse("rates =0.8"), CommandError);
}

TEST(TerminalConsoleTest, SpeaksTheSameCommandsAsTheApi) {
  testing::Rig rig;
  TerminalConsole terminal(*rig.session);
  std::istringstream in(
      "# a comment\n"
      "mode exploit\n"
      "step\n"
      "rates beta_p=2\n"
      "head 0.9 0\n"
      "state\n"
      "quit\n"
      "step\n");
  std::ostringstream out;
  EXPECT_EQ(terminal.Run(in, out), 2) << out.str();
  std::istringstream lines(out.str());
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "ok mode=exploit run_state=idle");
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("ok ", 0), 0u) << line;
  EXPECT_NE(line.find(" steps_total=1"), std::string::npos) << line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("error: bad learning rates: beta_p=2 (must be in (0, 1])", 0), 0u) << line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("error: head target", 0), 0u) << line;
  std::getline(lines, line);
  EXPECT_EQ(line, "run           paused") << "state is key/value rows";
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("trial         1, exploit", 0), 0u) << line;
  std::string rest;
  while (std::getline(lines, line)) rest += line + "\n";
  EXPECT_NE(rest.find("mode          exploit, strategy"), std::string::npos) << rest;
  EXPECT_NE(rest.find("steps         1 in all"), std::string::npos) << rest;
  EXPECT_EQ(rest.find("\nok "), std::string::npos) << "nothing runs after quit: " << rest;
  EXPECT_EQ(rig.learner.mode(), RunMode::kExploit);
  EXPECT_EQ(rig.session->State()["steps_total"], 1);
}

// Runs `script` on a fresh rig's terminal and returns what it printed.
std::string RunScript(testing::Rig& rig, const std::string& script, bool json = false) {
  TerminalConsole terminal(*rig.session, json);
  std::istringstream in(script);
  std::ostringstream out;
  terminal.Run(in, out);
  return out.str();
}

// The data rows of a table (after its rule of dashes), up to a line that is not one.
std::vector<std::string> TableRows(const std::string& text) {
  std::istringstream lines(text);
  std::vector<std::string> rows;
  bool in_table = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("---", 0) == 0) {
      in_table = true;
      rows.clear();
      continue;
    }
    if (in_table && !line.empty() && line.front() == ' ') rows.push_back(line);
  }
  return rows;
}

TEST(TerminalConsoleTest, TrialsShowsTheLastOnesUnlessAskedForAll) {
  testing::Rig rig;
  // The fake learner ends a trial every three steps: 75 steps, 25 trials.
  std::string steps;
  for (int i = 0; i < 75; ++i) steps += "step\n";
  RunScript(rig, steps);
  ASSERT_GE(rig.session->Trials(0).size(), 22u) << "the rig must finish more than 20 trials";
  const std::size_t finished = rig.session->Trials(0).size();

  const std::string last = RunScript(rig, "trials\n");
  EXPECT_EQ(TableRows(last).size(), TerminalConsole::kDefaultTrials) << last;
  EXPECT_NE(last.find(std::to_string(finished - 20) + " older not shown"), std::string::npos)
      << last;
  const std::string three = RunScript(rig, "trials 3\n");
  ASSERT_EQ(TableRows(three).size(), 3u) << three;
  const std::string newest = std::to_string(finished);
  EXPECT_EQ(TableRows(three).back().rfind(std::string(5 - newest.size(), ' ') + newest + "  ", 0),
            0u)
      << "the newest last, its number right-aligned under 'trial': " << three;
  EXPECT_EQ(TableRows(RunScript(rig, "trials --all\n")).size(), finished);
  EXPECT_EQ(TableRows(RunScript(rig, "trials since=" + std::to_string(finished - 2) + "\n")).size(),
            2u);
  EXPECT_EQ(RunScript(rig, "trials foo=1\n").rfind("error: trials takes", 0), 0u);
  // JSON: the API's answer, every trial unless narrowed.
  EXPECT_EQ(json::parse(RunScript(rig, "trials --json\n")).size(), finished);
  EXPECT_EQ(json::parse(RunScript(rig, "trials 2\n", /*json=*/true)).size(), 2u);
}

// --all is every trial of the session, from its trial log, also those older than the session
// keeps in memory (max_trials_kept; 10000 by default).
TEST(TerminalConsoleTest, TrialsAllReadsTheWholeSessionNotOnlyTheTrialsKept) {
  SessionConfig config;
  config.max_trials_kept = 5;
  testing::Rig rig(config);
  std::string steps;
  for (int i = 0; i < 30; ++i) steps += "step\n";  // the fake learner: a trial every 3 steps
  RunScript(rig, steps);
  ASSERT_EQ(rig.session->Trials(0).size(), 5u) << "the session keeps the newest 5";
  const std::vector<std::string> all = TableRows(RunScript(rig, "trials --all\n"));
  ASSERT_EQ(all.size(), 10u);
  EXPECT_EQ(all.front().rfind("    1  ", 0), 0u) << "the first trial comes first: " << all.front();
  const json since = json::parse(RunScript(rig, "trials since=3 --all --json\n"));
  ASSERT_EQ(since.size(), 7u);
  EXPECT_EQ(since.front()["trial"], 4);
  EXPECT_EQ(since.back(), rig.session->Trials(0).back()) << "the log's row reads as the API's";
}

TEST(TerminalConsoleTest, JsonOutputIsTheApisAnswer) {
  testing::Rig rig;
  const std::string out = RunScript(rig, "mode exploit\nstate\nrates beta_p=2\npopulation\n", true);
  std::istringstream lines(out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(json::parse(line)["mode"], "exploit");
  std::getline(lines, line);
  EXPECT_EQ(json::parse(line)["mode"], "exploit");
  std::getline(lines, line);
  const json error = json::parse(line);
  EXPECT_EQ(error["status"], 400) << line;
  EXPECT_EQ(error["error"].get<std::string>().rfind("bad learning rates: beta_p=2", 0), 0u) << line;
  std::getline(lines, line);
  EXPECT_TRUE(json::parse(line).contains("classifiers")) << line;
  EXPECT_EQ(RunScript(rig, "state --bogus\n"), "error: unknown option '--bogus' (--json, --all)\n");
}

}  // namespace
}  // namespace naoxcs::console
