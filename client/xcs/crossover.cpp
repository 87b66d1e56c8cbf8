#include "client/xcs/crossover.hpp"

#include <utility>
#include <vector>

namespace naoxcs::xcs {

namespace {

// Bits [from, to) set, packed like a condition of `length` positions.
std::vector<std::uint64_t> RangeMask(std::size_t length, std::size_t from, std::size_t to) {
  std::vector<std::uint64_t> mask(WordsFor(length), 0);
  for (std::size_t i = from; i < to; ++i) {
    mask[i >> 6] |= std::uint64_t{1} << (i & 63);
  }
  return mask;
}

}  // namespace

void CrossoverUniform(Condition& a, Condition& b, Random& random) {
  std::vector<std::uint64_t> mask(a.word_count(), 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (random.Chance(0.5)) {
      mask[i >> 6] |= std::uint64_t{1} << (i & 63);
    }
  }
  a.SwapPositions(b, mask);
}

void CrossoverOnePoint(Condition& a, Condition& b, Random& random) {
  const std::size_t x = random.Below(a.size() + 1);
  a.SwapPositions(b, RangeMask(a.size(), x, a.size()));
}

void CrossoverTwoPoint(Condition& a, Condition& b, Random& random) {
  std::size_t x = random.Below(a.size() + 1);
  std::size_t y = random.Below(a.size() + 1);
  if (x > y) {
    std::swap(x, y);
  }
  a.SwapPositions(b, RangeMask(a.size(), x, y));
}

void Crossover(Condition& a, Condition& b, CrossoverKind kind, Random& random) {
  switch (kind) {
    case CrossoverKind::kUniform:
      CrossoverUniform(a, b, random);
      return;
    case CrossoverKind::kOnePoint:
      CrossoverOnePoint(a, b, random);
      return;
    case CrossoverKind::kTwoPoint:
      CrossoverTwoPoint(a, b, random);
      return;
  }
}

}  // namespace naoxcs::xcs
