#include "common/log.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace naoxcs {
namespace {

TEST(LogTest, ParsesEveryLevelName) {
  EXPECT_EQ(ParseLogLevel("trace"), LogLevel::kTrace);
  EXPECT_EQ(ParseLogLevel("debug"), LogLevel::kDebug);
  EXPECT_EQ(ParseLogLevel("info"), LogLevel::kInfo);
  EXPECT_EQ(ParseLogLevel("warn"), LogLevel::kWarn);
  EXPECT_EQ(ParseLogLevel("error"), LogLevel::kError);
  EXPECT_EQ(ParseLogLevel("off"), LogLevel::kOff);
}

TEST(LogTest, RejectsUnknownLevelNamingIt) {
  try {
    ParseLogLevel("loud");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("loud"), std::string::npos);
  }
}

TEST(LogTest, ThresholdFiltersLowerLevels) {
  SetLogLevel(LogLevel::kWarn);
  EXPECT_FALSE(LogEnabled(LogLevel::kInfo));
  EXPECT_TRUE(LogEnabled(LogLevel::kWarn));
  EXPECT_TRUE(LogEnabled(LogLevel::kError));
  SetLogLevel(LogLevel::kOff);
  EXPECT_FALSE(LogEnabled(LogLevel::kError));
  SetLogLevel(LogLevel::kInfo);
}

}  // namespace
}  // namespace naoxcs

TEST(LogTest, EscapesControlCharactersAndBoundsLength) {
  // A speech or scenario name from the wire must not forge log lines or drive the terminal.
  EXPECT_EQ(naoxcs::EscapeForLog("a\nb\x1b[2Jc\x7f"), "a\\x0ab\\x1b[2Jc\\x7f");
  EXPECT_EQ(naoxcs::EscapeForLog("plain text, 100%"), "plain text, 100%");
  const std::string huge(20000, 'x');
  const std::string cut = naoxcs::EscapeForLog(huge, 100);
  EXPECT_EQ(cut, std::string(100, 'x') + "... (19900 more bytes)");
}
