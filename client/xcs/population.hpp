#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "client/xcs/bit_string.hpp"
#include "client/xcs/classifier.hpp"

namespace naoxcs::xcs {

/// A set of classifiers given as indices into a Population ([M], [A], [A]-1).
using IndexSet = std::vector<std::uint32_t>;

/// The index sets that must follow a removal from the population (see Population::Remove).
using TrackedSets = std::span<IndexSet* const>;

/// The population [P] of macro-classifiers.
///
/// Classifiers live in one vector; their condition masks are also kept in one flat array so that
/// forming a match set streams through memory with a few word operations per classifier. Indices
/// are stable until a classifier is removed: Remove() moves the last classifier into the freed
/// slot and renames it in every tracked index set, so [M], [A] and [A]-1 never hold a stale index.
class Population {
 public:
  /// Creates an empty population for conditions of `condition_length` positions.
  explicit Population(std::size_t condition_length = 0);

  /// Returns the number of macro-classifiers.
  std::size_t size() const { return classifiers_.size(); }

  /// Returns the number of micro-classifiers (the sum of numerosities), the quantity N limits.
  std::int64_t micro_size() const { return micro_size_; }

  /// Returns the condition length every classifier has.
  std::size_t condition_length() const { return condition_length_; }

  /// Returns classifier `index`.
  const Classifier& operator[](std::size_t index) const { return classifiers_[index]; }

  /// Returns classifier `index` for changing its statistics. Do not change its condition, action or
  /// numerosity through this reference: use ChangeNumerosity(), and Remove() plus Insert() for a
  /// new rule.
  Classifier& mutable_classifier(std::size_t index) { return classifiers_[index]; }

  /// Returns the action of classifier `index` from a compact copy (faster to scan than the
  /// classifiers themselves).
  int action(std::size_t index) const { return actions_[index]; }

  /// Returns all classifiers, in index order.
  std::span<const Classifier> classifiers() const { return classifiers_; }

  /// Appends `classifier` as a new macro-classifier and returns its index. Throws
  /// std::invalid_argument if its condition length differs or its numerosity is not positive.
  std::uint32_t Add(Classifier classifier);

  /// Inserts as Butz & Wilson do: if a classifier with the same condition and action exists, its
  /// numerosity grows by `classifier.numerosity`; otherwise `classifier` is appended. Returns the
  /// index that holds it.
  std::uint32_t Insert(Classifier classifier);

  /// Returns the index of the classifier with exactly this condition and action, if any.
  std::optional<std::uint32_t> FindIdentical(const Condition& condition, int action) const;

  /// Adds `delta` (may be negative) to the numerosity of classifier `index`; the result must stay
  /// positive (use Remove() to drop a classifier).
  void ChangeNumerosity(std::size_t index, int delta);

  /// Removes classifier `index`. The last classifier moves into its slot; every set in `sets` loses
  /// `index` and has the moved classifier renamed.
  void Remove(std::uint32_t index, TrackedSets sets);

  /// Removes every classifier.
  void Clear();

  /// Replaces `out` with the indices of every classifier whose condition matches `input`, in index
  /// order. `input` must have condition_length() bits. Not safe to call from two threads at once.
  void Match(const BitString& input, IndexSet& out) const;

  /// Returns true if classifier `index` matches `input`.
  bool Matches(std::size_t index, const BitString& input) const;

  /// Returns the numerosity-weighted mean prediction error of the population (0 when empty).
  double MeanError() const;

 private:
  void StoreMasks(std::size_t index, const Condition& condition);

  std::size_t condition_length_;
  std::size_t words_;
  std::vector<Classifier> classifiers_;
  // Actions never change once a classifier is in the population, so a compact copy is safe.
  std::vector<int> actions_;
  // Per classifier: words_ care words, then words_ value words.
  std::vector<std::uint64_t> masks_;
  // Match() writes every index here before compacting; kept to avoid a per-step allocation.
  mutable std::vector<std::uint32_t> scratch_;
  std::int64_t micro_size_ = 0;
};

}  // namespace naoxcs::xcs
