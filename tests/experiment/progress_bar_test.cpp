#include "client/experiment/progress_bar.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/log.hpp"

namespace naoxcs::experiment {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// What a terminal shows of a line: the part after its last carriage return or erase.
std::string Shown(const std::string& line) {
  const std::size_t erase = line.rfind("\033[K");
  const std::size_t from = erase == std::string::npos ? line.rfind('\r') : erase + 3;
  return from == std::string::npos ? line : line.substr(from + (erase == std::string::npos));
}

// A log line written while the bar runs gets a line of its own above the bar, which is drawn
// again under it; before, the log text ran on from the end of the bar.
TEST(ProgressBarTest, LogLinesScrollAboveTheBarOnATerminal) {
  SetLogLevel(LogLevel::kInfo);
  ::testing::internal::CaptureStderr();
  {
    ProgressBar bar(std::cerr, 4, "runs", /*terminal=*/true);
    bar.Update(1, "consistent-paper run 1");
    NAOXCS_LOG(kWarn, "the server is slow");
    bar.Update(2, "consistent-paper run 2");
  }
  const std::string out = ::testing::internal::GetCapturedStderr();
  const std::vector<std::string> lines = Lines(out);
  ASSERT_EQ(lines.size(), 2u) << out;
  const std::string log = Shown(lines[0]);
  EXPECT_NE(log.find("warn: the server is slow"), std::string::npos) << out;
  EXPECT_EQ(log.find('['), log.find("[naoxcs]"))
      << "the bar was not erased before the log: " << out;
  EXPECT_EQ(Shown(lines[1]).rfind("[####", 0), 0u) << "the bar was not drawn again: " << out;
  EXPECT_NE(Shown(lines[1]).find("2/4 runs"), std::string::npos)
      << "the bar ends where it stood: " << out;
}

TEST(ProgressBarTest, OffATerminalItPrintsOneLinePerUnit) {
  std::ostringstream out;
  {
    ProgressBar bar(out, 3, "runs", /*terminal=*/false);
    bar.Update(1, "a");
    bar.Update(1, "a, later");  // no new unit: no line
    bar.Update(3, "c");
  }
  EXPECT_EQ(out.str(), "progress: 1/3 runs  a\nprogress: 3/3 runs  c\n");
}

}  // namespace
}  // namespace naoxcs::experiment
