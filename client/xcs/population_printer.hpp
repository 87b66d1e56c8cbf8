#pragma once

#include <cstddef>
#include <iosfwd>
#include <string_view>

#include "client/xcs/population.hpp"

namespace naoxcs::xcs {

/// The column a population listing is sorted by.
enum class SortKey {
  kNone,        ///< Population order.
  kCondition,   ///< Condition text.
  kAction,      ///< Action.
  kPrediction,  ///< Prediction.
  kError,       ///< Prediction error.
  kFitness,     ///< Fitness.
  kExperience,  ///< Experience.
  kNumerosity,  ///< Numerosity.
};

/// How PrintPopulation() lays out a listing.
struct PrintOptions {
  SortKey sort = SortKey::kNone;  ///< Column to sort by (ties keep population order).
  bool descending = true;         ///< Largest first (for kCondition/kAction: reverse text order).
  std::size_t limit = 0;          ///< Print at most this many rows; 0 prints all.
  int action_bits = 0;  ///< Print actions in binary with this many digits (the paper writes
                        ///< '01'); 0 prints them in decimal.
};

/// Prints `population` as Table III of the NAO paper does: one row per macro-classifier with
/// Condition, Action, Prediction, Error, Fitness, Exp. and Num. columns, aligned, under a header.
void PrintPopulation(std::ostream& out, const Population& population,
                     const PrintOptions& options = {});

/// Parses a sort key name: none, condition, action, prediction, error, fitness, experience,
/// numerosity. Throws std::invalid_argument listing the names for anything else.
SortKey ParseSortKey(std::string_view name);

}  // namespace naoxcs::xcs
