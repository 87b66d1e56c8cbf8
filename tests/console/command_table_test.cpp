#include "client/console/command_table.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "client/console/terminal_console.hpp"
#include "tests/console/rig.hpp"

namespace naoxcs::console {
namespace {

using nlohmann::json;

TEST(CommandTableTest, TheListShowsEveryCommandOnceInTableOrder) {
  const json list = Session::CommandList();
  const auto& table = ConsoleCommands();
  ASSERT_EQ(list.size(), table.size());
  std::set<std::string> names;
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(list[i]["command"], std::string(table[i].name));
    EXPECT_EQ(list[i]["does"], std::string(table[i].does));
    names.insert(std::string(table[i].name));
  }
  EXPECT_EQ(names.size(), table.size()) << "a command name is listed twice";
  EXPECT_TRUE(names.count("emergency-stop"));
  EXPECT_EQ(FindConsoleCommand("fly"), nullptr);
}

TEST(CommandTableTest, TheTerminalHelpNamesEveryCommandWithItsUsage) {
  testing::Rig rig;
  TerminalConsole terminal(*rig.session);
  std::ostringstream out;
  terminal.HandleLine("help", out);
  for (const ConsoleCommand& c : ConsoleCommands()) {
    EXPECT_NE(out.str().find(std::string(c.usage)), std::string::npos) << c.name;
    EXPECT_NE(out.str().find(std::string(c.does)), std::string::npos) << c.name;
  }
}

TEST(CommandTableTest, PositionalArgumentsComeFromTheTable) {
  for (const ConsoleCommand& c : ConsoleCommands()) {
    if (c.positional.empty() || c.name == "change") continue;
    std::string line(c.name);
    for (std::size_t i = 0; i < c.positional.size(); ++i) line += " v" + std::to_string(i);
    const auto [name, args] = TerminalConsole::Parse(line);
    for (const std::string& key : c.positional) EXPECT_TRUE(args.contains(key)) << line;
  }
}

}  // namespace
}  // namespace naoxcs::console
