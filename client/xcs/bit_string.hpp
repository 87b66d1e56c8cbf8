#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace naoxcs::xcs {

/// A binary input (a "situation") of any length, packed into 64-bit words.
///
/// Bit index 0 is the first bit of the input: in the text form "100000000" it is the leftmost
/// character, and in word form it is the least significant bit of word 0. For the robot's 9-bit
/// camera code, index 0 is the paper's bit 1 (the top-left cell). Bits past the length are always
/// 0.
class BitString {
 public:
  /// Creates an empty input of length 0.
  BitString() = default;

  /// Creates an input of `length` zero bits.
  explicit BitString(std::size_t length);

  /// Creates an input from 0/1 values, one per bit (any non-zero value is a 1).
  explicit BitString(std::span<const std::uint8_t> bits);

  /// Creates an input from 0/1 values, one per bit.
  BitString(std::initializer_list<int> bits);

  /// Parses "0110..."; throws std::invalid_argument naming the first character that is not 0 or 1.
  static BitString FromString(std::string_view text);

  /// Returns the number of bits.
  std::size_t size() const { return length_; }

  /// Returns bit `index` (no range check in release builds).
  bool operator[](std::size_t index) const {
    return ((words_[index >> 6] >> (index & 63)) & 1U) != 0;
  }

  /// Sets bit `index` to `value`.
  void Set(std::size_t index, bool value);

  /// Returns the packed words (64 bits each, bit i of the input in word i/64, bit i%64).
  std::span<const std::uint64_t> words() const { return words_; }

  /// Returns the input as text, first bit first.
  std::string ToString() const;

  friend bool operator==(const BitString&, const BitString&) = default;

 private:
  std::size_t length_ = 0;
  std::vector<std::uint64_t> words_;
};

/// Returns how many 64-bit words hold `bits` bits.
constexpr std::size_t WordsFor(std::size_t bits) {
  return (bits + 63) / 64;
}

}  // namespace naoxcs::xcs
