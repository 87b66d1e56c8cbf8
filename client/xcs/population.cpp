#include "client/xcs/population.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace naoxcs::xcs {

Population::Population(std::size_t condition_length)
    : condition_length_(condition_length), words_(WordsFor(condition_length)) {}

std::uint32_t Population::Add(Classifier classifier) {
  if (classifier.condition.size() != condition_length_) {
    throw std::invalid_argument(
        "classifier condition has " + std::to_string(classifier.condition.size()) +
        " positions, the population holds " + std::to_string(condition_length_));
  }
  if (classifier.numerosity < 1) {
    throw std::invalid_argument("classifier numerosity " + std::to_string(classifier.numerosity) +
                                " must be >= 1");
  }
  const auto index = static_cast<std::uint32_t>(classifiers_.size());
  micro_size_ += classifier.numerosity;
  masks_.resize(masks_.size() + 2 * words_);
  StoreMasks(index, classifier.condition);
  actions_.push_back(classifier.action);
  classifiers_.push_back(std::move(classifier));
  return index;
}

std::uint32_t Population::Insert(Classifier classifier) {
  if (auto same = FindIdentical(classifier.condition, classifier.action)) {
    ChangeNumerosity(*same, classifier.numerosity);
    return *same;
  }
  return Add(std::move(classifier));
}

std::optional<std::uint32_t> Population::FindIdentical(const Condition& condition,
                                                       int action) const {
  const auto care = condition.care();
  const auto value = condition.value();
  const std::size_t stride = 2 * words_;
  for (std::size_t i = 0; i < actions_.size(); ++i) {
    if (actions_[i] != action) {
      continue;
    }
    const std::uint64_t* m = masks_.data() + i * stride;
    bool same = true;
    for (std::size_t w = 0; w < words_ && same; ++w) {
      same = m[w] == care[w] && m[words_ + w] == value[w];
    }
    if (same) {
      return static_cast<std::uint32_t>(i);
    }
  }
  return std::nullopt;
}

void Population::ChangeNumerosity(std::size_t index, int delta) {
  Classifier& cl = classifiers_[index];
  if (cl.numerosity + delta < 1) {
    throw std::logic_error("numerosity of classifier " + std::to_string(index) +
                           " would drop below 1; remove it instead");
  }
  cl.numerosity += delta;
  micro_size_ += delta;
}

void Population::Remove(std::uint32_t index, TrackedSets sets) {
  const auto last = static_cast<std::uint32_t>(classifiers_.size() - 1);
  micro_size_ -= classifiers_[index].numerosity;
  if (index != last) {
    classifiers_[index] = std::move(classifiers_[last]);
    actions_[index] = actions_[last];
    std::copy_n(masks_.begin() + static_cast<std::ptrdiff_t>(last * 2 * words_), 2 * words_,
                masks_.begin() + static_cast<std::ptrdiff_t>(index * 2 * words_));
  }
  classifiers_.pop_back();
  actions_.pop_back();
  masks_.resize(masks_.size() - 2 * words_);
  for (IndexSet* set : sets) {
    std::erase(*set, index);
    if (index != last) {
      std::replace(set->begin(), set->end(), last, index);
    }
  }
}

void Population::Clear() {
  classifiers_.clear();
  actions_.clear();
  masks_.clear();
  micro_size_ = 0;
}

void Population::Match(const BitString& input, IndexSet& out) const {
  const std::size_t n = classifiers_.size();
  out.clear();
  if (n == 0) {
    return;
  }
  if (scratch_.size() < n) {
    scratch_.resize(n + n / 2 + 16);
  }
  std::uint32_t* dst = scratch_.data();
  std::size_t count = 0;
  const std::uint64_t* m = masks_.data();
  const auto in = input.words();
  // Branch-free: write every index, advance only on a match. Conditions of one and two words (up
  // to 128 inputs) get their own loops so the compiler keeps the input in registers.
  if (words_ == 1) {
    const std::uint64_t x = in[0];
    for (std::size_t i = 0; i < n; ++i) {
      dst[count] = static_cast<std::uint32_t>(i);
      count += ((x ^ m[2 * i + 1]) & m[2 * i]) == 0 ? 1 : 0;
    }
  } else if (words_ == 2) {
    const std::uint64_t x0 = in[0];
    const std::uint64_t x1 = in[1];
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t* c = m + 4 * i;
      dst[count] = static_cast<std::uint32_t>(i);
      count += (((x0 ^ c[2]) & c[0]) | ((x1 ^ c[3]) & c[1])) == 0 ? 1 : 0;
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t* c = m + 2 * words_ * i;
      std::uint64_t diff = 0;
      for (std::size_t w = 0; w < words_; ++w) {
        diff |= (in[w] ^ c[words_ + w]) & c[w];
      }
      dst[count] = static_cast<std::uint32_t>(i);
      count += diff == 0 ? 1 : 0;
    }
  }
  out.assign(dst, dst + count);
}

bool Population::Matches(std::size_t index, const BitString& input) const {
  const std::uint64_t* c = masks_.data() + 2 * words_ * index;
  const auto in = input.words();
  for (std::size_t w = 0; w < words_; ++w) {
    if (((in[w] ^ c[words_ + w]) & c[w]) != 0) {
      return false;
    }
  }
  return true;
}

double Population::MeanError() const {
  double sum = 0;
  for (const Classifier& cl : classifiers_) {
    sum += cl.error * cl.numerosity;
  }
  return micro_size_ > 0 ? sum / static_cast<double>(micro_size_) : 0.0;
}

void Population::StoreMasks(std::size_t index, const Condition& condition) {
  std::uint64_t* m = masks_.data() + 2 * words_ * index;
  const auto care = condition.care();
  const auto value = condition.value();
  for (std::size_t w = 0; w < words_; ++w) {
    m[w] = care[w];
    m[words_ + w] = value[w];
  }
}

}  // namespace naoxcs::xcs
