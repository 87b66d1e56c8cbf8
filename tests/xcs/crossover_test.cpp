#include "client/xcs/crossover.hpp"

#include <gtest/gtest.h>

namespace naoxcs::xcs {
namespace {

// Crossover only exchanges positions, so each position's pair of symbols is preserved.
void ExpectPositionsExchanged(const Condition& a0, const Condition& b0, const Condition& a,
                              const Condition& b) {
  for (std::size_t i = 0; i < a0.size(); ++i) {
    const bool kept = a[i] == a0[i] && b[i] == b0[i];
    const bool swapped = a[i] == b0[i] && b[i] == a0[i];
    EXPECT_TRUE(kept || swapped) << "position " << i;
  }
}

TEST(CrossoverTest, AllOperatorsOnlyExchangePositions) {
  const Condition a0 = Condition::FromString(std::string(70, '0'));
  const Condition b0 = Condition::FromString(std::string(70, '#'));
  Random random(3);
  for (CrossoverKind kind :
       {CrossoverKind::kUniform, CrossoverKind::kOnePoint, CrossoverKind::kTwoPoint}) {
    for (int trial = 0; trial < 20; ++trial) {
      Condition a = a0;
      Condition b = b0;
      Crossover(a, b, kind, random);
      ExpectPositionsExchanged(a0, b0, a, b);
      EXPECT_EQ(a.DontCareCount() + b.DontCareCount(), 70U);
    }
  }
}

TEST(CrossoverTest, TwoPointSwapsOneContiguousBlock) {
  Random random(11);
  for (int trial = 0; trial < 50; ++trial) {
    Condition a = Condition::FromString(std::string(20, '0'));
    Condition b = Condition::FromString(std::string(20, '1'));
    CrossoverTwoPoint(a, b, random);
    const std::string text = a.ToString();
    const auto first = text.find('1');
    if (first == std::string::npos) {
      continue;
    }
    const auto last = text.rfind('1');
    EXPECT_EQ(text.substr(first, last - first + 1).find('0'), std::string::npos) << text;
  }
}

TEST(CrossoverTest, OnePointSwapsASuffix) {
  Random random(12);
  for (int trial = 0; trial < 50; ++trial) {
    Condition a = Condition::FromString(std::string(20, '0'));
    Condition b = Condition::FromString(std::string(20, '1'));
    CrossoverOnePoint(a, b, random);
    const std::string text = a.ToString();
    const auto first = text.find('1');
    if (first != std::string::npos) {
      EXPECT_EQ(text.substr(first).find('0'), std::string::npos) << text;
    }
  }
}

TEST(CrossoverTest, UniformSwapsAboutHalf) {
  Random random(13);
  Condition a = Condition::FromString(std::string(1000, '0'));
  Condition b = Condition::FromString(std::string(1000, '#'));
  CrossoverUniform(a, b, random);
  EXPECT_GT(a.DontCareCount(), 430U);
  EXPECT_LT(a.DontCareCount(), 570U);
}

}  // namespace
}  // namespace naoxcs::xcs
