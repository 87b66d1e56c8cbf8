#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "client/console/api_json.hpp"
#include "client/console/learner.hpp"

namespace naoxcs::console {

/// Which classifiers /api/population shows, and in what order.
struct PopulationQuery {
  std::string sort = "fitness";  ///< a column: id, condition, action, prediction, error, ...
  bool descending = true;
  std::string condition;  ///< a prefix pattern over the condition; '?' matches any symbol
  std::optional<msg::Direction> action;
  std::string set;        ///< "M", "A", or empty for all
  std::size_t limit = 0;  ///< 0: no limit

  /// Reads the query parameters (keys sort, order, condition, action, set, limit; every value
  /// text). Throws CommandError(400) naming a bad key or value.
  static PopulationQuery Parse(const nlohmann::json& params);
};

/// One page of the population, as /api/population answers.
struct PopulationPage {
  std::size_t total = 0;    ///< classifiers in the population
  std::size_t matched = 0;  ///< of them passing the filter, before the limit
  std::string sort;
  std::string order;  ///< "asc" or "desc"
  std::vector<ClassifierRow> classifiers;
};
/// {total, matched, sort, order, classifiers}.
void to_json(nlohmann::json& j, const PopulationPage& page);

/// Filters and sorts `rows` by `query` (a stable sort: equal keys keep the population's order).
PopulationPage QueryPopulation(std::vector<ClassifierRow> rows, const PopulationQuery& query);

}  // namespace naoxcs::console
