#include "client/xcs/multiplexer.hpp"

#include <stdexcept>
#include <string>

namespace naoxcs::xcs {

Multiplexer::Multiplexer(std::size_t bits) : bits_(bits), address_bits_(0) {
  for (std::size_t k = 1; k <= 10; ++k) {
    if (k + (std::size_t{1} << k) == bits) {
      address_bits_ = k;
      return;
    }
  }
  throw std::invalid_argument("multiplexer size " + std::to_string(bits) +
                              " is not k + 2^k (valid: 3, 6, 11, 20, 37, 70, 135, ...)");
}

BitString Multiplexer::RandomInput(Random& random) const {
  BitString input(bits_);
  std::size_t i = 0;
  while (i < bits_) {
    std::uint64_t word = random.Next();
    for (int b = 0; b < 64 && i < bits_; ++b, ++i) {
      input.Set(i, (word >> b) & 1U);
    }
  }
  return input;
}

int Multiplexer::CorrectAction(const BitString& input) const {
  std::size_t address = 0;
  for (std::size_t i = 0; i < address_bits_; ++i) {
    address = (address << 1) | (input[i] ? 1U : 0U);
  }
  return input[address_bits_ + address] ? 1 : 0;
}

}  // namespace naoxcs::xcs
