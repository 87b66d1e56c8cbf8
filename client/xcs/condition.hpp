#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "client/xcs/bit_string.hpp"

namespace naoxcs::xcs {

/// A ternary condition over {0, 1, #} of any length, packed into 64-bit words.
///
/// Each position has a care bit (1 for 0/1, 0 for #) and a value bit (the required input bit;
/// always 0 where the care bit is 0). A condition matches an input when `(input ^ value) & care` is
/// zero in every word, so matching costs one XOR, AND and compare per 64 positions. Position 0 is
/// the first character of the text form and is compared with input bit 0.
class Condition {
 public:
  /// Creates an empty condition of length 0.
  Condition() = default;

  /// Creates a condition of `length` positions, all '#'.
  explicit Condition(std::size_t length);

  /// Parses "01#..."; throws std::invalid_argument naming the first bad character.
  static Condition FromString(std::string_view text);

  /// Returns a condition that matches exactly `input` (no '#').
  static Condition Specific(const BitString& input);

  /// Returns the number of positions.
  std::size_t size() const { return length_; }

  /// Returns the number of 64-bit words per mask.
  std::size_t word_count() const { return care_.size(); }

  /// Returns the character at `index`: '0', '1' or '#'.
  char operator[](std::size_t index) const;

  /// Sets position `index` to '0', '1' or '#'; throws std::invalid_argument for any other symbol.
  void Set(std::size_t index, char symbol);

  /// Returns true if the condition matches `input`; `input` must have the same length.
  bool Matches(const BitString& input) const;

  /// Returns the number of '#' positions.
  std::size_t DontCareCount() const;

  /// Returns true if this condition is strictly more general than `other`: it has more '#', and
  /// wherever it is not '#' it equals `other` (so it matches every input `other` matches).
  bool IsMoreGeneral(const Condition& other) const;

  /// Returns the care masks (1 = position is 0 or 1).
  std::span<const std::uint64_t> care() const { return care_; }

  /// Returns the value masks (the required bit where the care bit is 1, else 0).
  std::span<const std::uint64_t> value() const { return value_; }

  /// Exchanges with `other` (same length) every position whose bit is set in `mask` (one bit per
  /// position, packed like the masks); the primitive of every crossover operator.
  void SwapPositions(Condition& other, std::span<const std::uint64_t> mask);

  /// Returns the text form, position 0 first.
  std::string ToString() const;

  friend bool operator==(const Condition&, const Condition&) = default;

 private:
  std::size_t length_ = 0;
  std::vector<std::uint64_t> care_;
  std::vector<std::uint64_t> value_;
};

}  // namespace naoxcs::xcs
