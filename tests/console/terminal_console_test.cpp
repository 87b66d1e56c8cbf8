#include "client/console/terminal_console.hpp"

#include <gtest/gtest.h>

#include <sstream>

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
  EXPECT_EQ(json::parse(line)["mode"], "exploit");
  std::getline(lines, line);
  EXPECT_EQ(json::parse(line)["steps_total"], 1);
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("error 400: bad learning rates: beta_p=2 (must be in (0, 1])", 0), 0u)
      << line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("error 400: head target", 0), 0u) << line;
  std::getline(lines, line);
  EXPECT_EQ(json::parse(line)["run_state"], "paused");
  EXPECT_FALSE(std::getline(lines, line)) << "nothing runs after quit: " << line;
  EXPECT_EQ(rig.learner.mode(), RunMode::kExploit);
  EXPECT_EQ(rig.session->State()["steps_total"], 1);
}

}  // namespace
}  // namespace naoxcs::console
