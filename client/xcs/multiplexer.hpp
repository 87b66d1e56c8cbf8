#pragma once

#include <cstddef>

#include "client/xcs/bit_string.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// The Boolean k-multiplexer, the standard single-step XCS benchmark.
///
/// An input has k address bits followed by 2^k data bits (6, 11, 20, 37, 70, 135 bits for
/// k = 2..7). The address bits, bit 0 the most significant, select one data bit; the correct
/// action (0 or 1) is that bit's value. The reward is 1000 for the correct action and 0 otherwise.
class Multiplexer {
 public:
  /// Creates the multiplexer with `bits` inputs; throws std::invalid_argument unless `bits` is
  /// k + 2^k for some k in 1..10.
  explicit Multiplexer(std::size_t bits);

  /// Returns the input length.
  std::size_t bits() const { return bits_; }

  /// Returns k, the number of address bits.
  std::size_t address_bits() const { return address_bits_; }

  /// Returns a uniformly random input drawn from `random`.
  BitString RandomInput(Random& random) const;

  /// Returns the correct action for `input`.
  int CorrectAction(const BitString& input) const;

  /// Returns 1000 if `action` is correct for `input`, else 0.
  double Reward(const BitString& input, int action) const {
    return action == CorrectAction(input) ? 1000.0 : 0.0;
  }

  /// The reward of a correct answer.
  static constexpr double kMaxReward = 1000.0;

 private:
  std::size_t bits_;
  std::size_t address_bits_;
};

}  // namespace naoxcs::xcs
