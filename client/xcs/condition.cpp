#include "client/xcs/condition.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace naoxcs::xcs {

Condition::Condition(std::size_t length)
    : length_(length), care_(WordsFor(length), 0), value_(WordsFor(length), 0) {}

Condition Condition::FromString(std::string_view text) {
  Condition result(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c != '0' && c != '1' && c != '#') {
      throw std::invalid_argument("condition \"" + std::string(text) + "\": character " +
                                  std::to_string(i + 1) + " is '" + std::string(1, c) +
                                  "', expected 0, 1 or #");
    }
    result.Set(i, c);
  }
  return result;
}

Condition Condition::Specific(const BitString& input) {
  Condition result(input.size());
  const auto words = input.words();
  for (std::size_t w = 0; w < words.size(); ++w) {
    const std::size_t bits_here = std::min<std::size_t>(64, input.size() - w * 64);
    result.care_[w] = bits_here == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits_here) - 1;
    result.value_[w] = words[w];
  }
  return result;
}

char Condition::operator[](std::size_t index) const {
  const std::uint64_t mask = std::uint64_t{1} << (index & 63);
  const std::size_t w = index >> 6;
  if ((care_[w] & mask) == 0) {
    return '#';
  }
  return (value_[w] & mask) != 0 ? '1' : '0';
}

void Condition::Set(std::size_t index, char symbol) {
  const std::uint64_t mask = std::uint64_t{1} << (index & 63);
  const std::size_t w = index >> 6;
  switch (symbol) {
    case '#':
      care_[w] &= ~mask;
      value_[w] &= ~mask;
      break;
    case '0':
      care_[w] |= mask;
      value_[w] &= ~mask;
      break;
    case '1':
      care_[w] |= mask;
      value_[w] |= mask;
      break;
    default:
      throw std::invalid_argument(std::string("condition symbol '") + symbol +
                                  "' is not 0, 1 or #");
  }
}

bool Condition::Matches(const BitString& input) const {
  const auto words = input.words();
  for (std::size_t w = 0; w < care_.size(); ++w) {
    if (((words[w] ^ value_[w]) & care_[w]) != 0) {
      return false;
    }
  }
  return true;
}

std::size_t Condition::DontCareCount() const {
  std::size_t cares = 0;
  for (std::uint64_t word : care_) {
    cares += static_cast<std::size_t>(std::popcount(word));
  }
  return length_ - cares;
}

bool Condition::IsMoreGeneral(const Condition& other) const {
  std::size_t my_cares = 0;
  std::size_t other_cares = 0;
  for (std::size_t w = 0; w < care_.size(); ++w) {
    // Every position this condition specifies must be specified identically in `other`.
    if ((care_[w] & ~other.care_[w]) != 0 || ((value_[w] ^ other.value_[w]) & care_[w]) != 0) {
      return false;
    }
    my_cares += static_cast<std::size_t>(std::popcount(care_[w]));
    other_cares += static_cast<std::size_t>(std::popcount(other.care_[w]));
  }
  return my_cares < other_cares;
}

void Condition::SwapPositions(Condition& other, std::span<const std::uint64_t> mask) {
  for (std::size_t w = 0; w < care_.size(); ++w) {
    const std::uint64_t care_diff = (care_[w] ^ other.care_[w]) & mask[w];
    care_[w] ^= care_diff;
    other.care_[w] ^= care_diff;
    const std::uint64_t value_diff = (value_[w] ^ other.value_[w]) & mask[w];
    value_[w] ^= value_diff;
    other.value_[w] ^= value_diff;
  }
}

std::string Condition::ToString() const {
  std::string text(length_, '#');
  for (std::size_t i = 0; i < length_; ++i) {
    text[i] = (*this)[i];
  }
  return text;
}

}  // namespace naoxcs::xcs
