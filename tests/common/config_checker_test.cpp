#include "common/config_checker.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace naoxcs {
namespace {

TEST(ConfigCheckerTest, ReportsEveryBadFieldWithNameValueAndRange) {
  ConfigChecker check;
  check.Range("alpha", 0.5, 0, 1, true);  // fine
  check.Range("beta", 0, 0, 1, true);
  check.AtLeast("period_ms", 0, 0, true);
  check.AtLeast("margin_ms", -1, 0);
  check.Finite("p_I", std::numeric_limits<double>::infinity());
  check.Require(false, "N = 0 must be >= 1");
  ASSERT_EQ(check.problems().size(), 5u);
  EXPECT_EQ(check.problems()[0], "beta = 0 must be in (0, 1]");
  EXPECT_EQ(check.problems()[1], "period_ms = 0 must be > 0");
  EXPECT_EQ(check.problems()[2], "margin_ms = -1 must be >= 0");
  EXPECT_EQ(check.problems()[3], "p_I = inf must be finite");
  try {
    check.ThrowIfAny("invalid things");
    FAIL() << "five bad fields did not throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "invalid things: beta = 0 must be in (0, 1]; period_ms = 0 must be > 0; margin_ms = "
              "-1 must be >= 0; p_I = inf must be finite; N = 0 must be >= 1");
  }
}

TEST(ConfigCheckerTest, NaNIsOutOfEveryRange) {
  ConfigChecker check;
  check.Range("x", std::numeric_limits<double>::quiet_NaN(), 0, 1);
  check.AtLeast("y", std::numeric_limits<double>::quiet_NaN(), 0);
  EXPECT_EQ(check.problems().size(), 2u);
  ConfigChecker fine;
  fine.Range("x", 1, 0, 1);
  EXPECT_NO_THROW(fine.ThrowIfAny("ok"));
}

}  // namespace
}  // namespace naoxcs
