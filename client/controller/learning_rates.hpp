#pragma once

#include <string>

namespace naoxcs::controller {

/// The three separate XCS learning rates of the paper (β_p, β_ε, β_F), which the controller may
/// change during a run.
struct LearningRates {
  double prediction = 0.2;  ///< β_p, equation (1)
  double error = 0.2;       ///< β_ε, equation (4)
  double fitness = 0.2;     ///< β_F, equation (5)

  /// Throws std::invalid_argument naming every rate outside (0, 1].
  void Validate() const;
  /// "(0.2, 0.2, 0.2)", the paper's notation β(β_p, β_ε, β_F).
  std::string ToString() const;

  friend bool operator==(const LearningRates&, const LearningRates&) = default;
};

}  // namespace naoxcs::controller
