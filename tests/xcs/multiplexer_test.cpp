#include "client/xcs/multiplexer.hpp"

#include <gtest/gtest.h>

namespace naoxcs::xcs {
namespace {

TEST(MultiplexerTest, AddressSelectsTheDataBit) {
  const Multiplexer mux(6);
  EXPECT_EQ(mux.address_bits(), 2U);
  // Address 10 (binary) = 2 selects data bit 2, input index 4.
  EXPECT_EQ(mux.CorrectAction(BitString::FromString("100010")), 1);
  EXPECT_EQ(mux.CorrectAction(BitString::FromString("101101")), 0);
  EXPECT_EQ(mux.CorrectAction(BitString::FromString("001000")), 1);
  EXPECT_EQ(mux.Reward(BitString::FromString("001000"), 1), 1000);
  EXPECT_EQ(mux.Reward(BitString::FromString("001000"), 0), 0);
}

TEST(MultiplexerTest, SupportsTheUsualSizesAndRejectsOthers) {
  for (std::size_t bits : {6U, 11U, 20U, 37U, 70U}) {
    EXPECT_NO_THROW(Multiplexer{bits});
  }
  EXPECT_THROW(Multiplexer{7}, std::invalid_argument);
}

TEST(MultiplexerTest, RandomInputsAreBalanced) {
  const Multiplexer mux(70);
  Random random(1);
  int ones = 0;
  for (int i = 0; i < 1000; ++i) {
    ones += mux.CorrectAction(mux.RandomInput(random));
  }
  EXPECT_GT(ones, 430);
  EXPECT_LT(ones, 570);
}

}  // namespace
}  // namespace naoxcs::xcs
