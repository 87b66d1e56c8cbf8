#include "client/xcs/condition.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace naoxcs::xcs {
namespace {

TEST(ConditionTest, ParsesAndPrintsTernaryText) {
  const Condition c = Condition::FromString("01#1#");
  EXPECT_EQ(c.size(), 5U);
  EXPECT_EQ(c[0], '0');
  EXPECT_EQ(c[1], '1');
  EXPECT_EQ(c[2], '#');
  EXPECT_EQ(c.ToString(), "01#1#");
  EXPECT_EQ(c.DontCareCount(), 2U);
}

TEST(ConditionTest, RejectsBadSymbolNamingIt) {
  try {
    Condition::FromString("01x");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("character 3 is 'x'"), std::string::npos) << e.what();
  }
}

TEST(ConditionTest, MatchesOnlyInputsAgreeingOnCaredPositions) {
  const Condition c = Condition::FromString("1#0");
  EXPECT_TRUE(c.Matches(BitString::FromString("100")));
  EXPECT_TRUE(c.Matches(BitString::FromString("110")));
  EXPECT_FALSE(c.Matches(BitString::FromString("101")));
  EXPECT_FALSE(c.Matches(BitString::FromString("000")));
}

TEST(ConditionTest, MatchesAcrossWordBoundaries) {
  std::string text(130, '#');
  text[0] = '1';
  text[64] = '0';
  text[129] = '1';
  const Condition c = Condition::FromString(text);
  std::string input(130, '0');
  input[0] = '1';
  input[129] = '1';
  EXPECT_TRUE(c.Matches(BitString::FromString(input)));
  input[64] = '1';
  EXPECT_FALSE(c.Matches(BitString::FromString(input)));
  input[64] = '0';
  input[129] = '0';
  EXPECT_FALSE(c.Matches(BitString::FromString(input)));
}

TEST(ConditionTest, MoreGeneralNeedsMoreHashesAndAgreement) {
  const Condition general = Condition::FromString("1##");
  EXPECT_TRUE(general.IsMoreGeneral(Condition::FromString("10#")));
  EXPECT_TRUE(general.IsMoreGeneral(Condition::FromString("101")));
  EXPECT_FALSE(general.IsMoreGeneral(Condition::FromString("00#")));
  EXPECT_FALSE(general.IsMoreGeneral(Condition::FromString("1##")));
  EXPECT_FALSE(general.IsMoreGeneral(Condition::FromString("#1#")));
}

TEST(ConditionTest, SpecificMatchesExactlyItsInput) {
  const BitString input = BitString::FromString("1011");
  const Condition c = Condition::Specific(input);
  EXPECT_EQ(c.ToString(), "1011");
  EXPECT_TRUE(c.Matches(input));
}

TEST(ConditionTest, SwapPositionsExchangesMaskedPositions) {
  Condition a = Condition::FromString("0000");
  Condition b = Condition::FromString("1###");
  a.SwapPositions(b, std::vector<std::uint64_t>{0b0011});
  EXPECT_EQ(a.ToString(), "1#00");
  EXPECT_EQ(b.ToString(), "00##");
}

}  // namespace
}  // namespace naoxcs::xcs
