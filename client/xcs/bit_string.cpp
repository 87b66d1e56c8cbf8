#include "client/xcs/bit_string.hpp"

#include <stdexcept>

namespace naoxcs::xcs {

BitString::BitString(std::size_t length) : length_(length), words_(WordsFor(length), 0) {}

BitString::BitString(std::span<const std::uint8_t> bits) : BitString(bits.size()) {
  for (std::size_t i = 0; i < bits.size(); ++i) {
    Set(i, bits[i] != 0);
  }
}

BitString::BitString(std::initializer_list<int> bits) : BitString(bits.size()) {
  std::size_t i = 0;
  for (int bit : bits) {
    Set(i++, bit != 0);
  }
}

BitString BitString::FromString(std::string_view text) {
  BitString result(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '0' && text[i] != '1') {
      throw std::invalid_argument("input \"" + std::string(text) + "\": character " +
                                  std::to_string(i + 1) + " is '" + std::string(1, text[i]) +
                                  "', expected 0 or 1");
    }
    result.Set(i, text[i] == '1');
  }
  return result;
}

void BitString::Set(std::size_t index, bool value) {
  const std::uint64_t mask = std::uint64_t{1} << (index & 63);
  if (value) {
    words_[index >> 6] |= mask;
  } else {
    words_[index >> 6] &= ~mask;
  }
}

std::string BitString::ToString() const {
  std::string text(length_, '0');
  for (std::size_t i = 0; i < length_; ++i) {
    if ((*this)[i]) {
      text[i] = '1';
    }
  }
  return text;
}

}  // namespace naoxcs::xcs
