#include "client/xcs/population_printer.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace naoxcs::xcs {

namespace {

std::string ActionText(int action, int bits) {
  if (bits <= 0) {
    return std::to_string(action);
  }
  std::string text(static_cast<std::size_t>(bits), '0');
  for (int i = 0; i < bits; ++i) {
    if ((action >> (bits - 1 - i)) & 1) {
      text[static_cast<std::size_t>(i)] = '1';
    }
  }
  return text;
}

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace

SortKey ParseSortKey(std::string_view name) {
  static const std::pair<const char*, SortKey> kKeys[] = {
      {"none", SortKey::kNone},
      {"condition", SortKey::kCondition},
      {"action", SortKey::kAction},
      {"prediction", SortKey::kPrediction},
      {"error", SortKey::kError},
      {"fitness", SortKey::kFitness},
      {"experience", SortKey::kExperience},
      {"numerosity", SortKey::kNumerosity},
  };
  for (const auto& [key, value] : kKeys) {
    if (name == key) {
      return value;
    }
  }
  throw std::invalid_argument("unknown sort key \"" + std::string(name) +
                              "\" (none, condition, action, prediction, error, fitness, "
                              "experience, numerosity)");
}

void PrintPopulation(std::ostream& out, const Population& population, const PrintOptions& options) {
  std::vector<std::size_t> order(population.size());
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](std::size_t a, std::size_t b) {
    const Classifier& x = population[a];
    const Classifier& y = population[b];
    switch (options.sort) {
      case SortKey::kNone:
        return false;
      case SortKey::kCondition:
        return x.condition.ToString() < y.condition.ToString();
      case SortKey::kAction:
        return x.action < y.action;
      case SortKey::kPrediction:
        return x.prediction < y.prediction;
      case SortKey::kError:
        return x.error < y.error;
      case SortKey::kFitness:
        return x.fitness < y.fitness;
      case SortKey::kExperience:
        return x.experience < y.experience;
      case SortKey::kNumerosity:
        return x.numerosity < y.numerosity;
    }
    return false;
  };
  if (options.sort != SortKey::kNone) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return options.descending ? less(b, a) : less(a, b);
    });
  }
  if (options.limit > 0 && order.size() > options.limit) {
    order.resize(options.limit);
  }
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"Condition", "Action", "Prediction", "Error", "Fitness", "Exp.", "Num."});
  for (std::size_t i : order) {
    const Classifier& cl = population[i];
    rows.push_back({cl.condition.ToString(), ActionText(cl.action, options.action_bits),
                    Fixed(cl.prediction, 1), Fixed(cl.error, 1), Fixed(cl.fitness, 2),
                    std::to_string(cl.experience), std::to_string(cl.numerosity)});
  }
  std::vector<std::size_t> width(rows.front().size(), 0);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      width[c] = std::max(width[c], row[c].size());
    }
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      // Text columns align left, numbers right.
      const std::string pad(width[c] - row[c].size(), ' ');
      line += c < 2 ? row[c] + pad : pad + row[c];
      if (c + 1 < row.size()) {
        line += "  ";
      }
    }
    out << line << '\n';
  }
}

}  // namespace naoxcs::xcs
