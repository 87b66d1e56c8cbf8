#include "client/xcs/bit_string.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace naoxcs::xcs {
namespace {

TEST(BitStringTest, IndexZeroIsTheFirstCharacter) {
  const BitString s = BitString::FromString("100000000");
  EXPECT_EQ(s.size(), 9U);
  EXPECT_TRUE(s[0]);
  for (std::size_t i = 1; i < 9; ++i) {
    EXPECT_FALSE(s[i]) << i;
  }
  EXPECT_EQ(s.words()[0], 1U);
  EXPECT_EQ(s.ToString(), "100000000");
}

TEST(BitStringTest, BuildsFromValuesAndInitializerList) {
  const std::uint8_t raw[] = {1, 1, 0, 1, 1, 0, 0, 0, 0};
  EXPECT_EQ(BitString(raw), (BitString{1, 1, 0, 1, 1, 0, 0, 0, 0}));
  EXPECT_EQ(BitString(raw).ToString(), "110110000");
}

TEST(BitStringTest, RejectsNonBinaryText) {
  EXPECT_THROW(BitString::FromString("10#"), std::invalid_argument);
}

TEST(BitStringTest, SetClearsAndSetsAcrossWords) {
  BitString s(100);
  s.Set(99, true);
  s.Set(63, true);
  s.Set(63, false);
  EXPECT_TRUE(s[99]);
  EXPECT_FALSE(s[63]);
  EXPECT_EQ(s.words().size(), 2U);
}

}  // namespace
}  // namespace naoxcs::xcs
