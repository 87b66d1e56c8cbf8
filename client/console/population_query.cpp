#include "client/console/population_query.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "client/console/command_args.hpp"
#include "client/console/command_error.hpp"

namespace naoxcs::console {

using nlohmann::json;

namespace {

constexpr std::array<std::string_view, 8> kColumns = {
    "id", "condition", "action", "prediction", "error", "fitness", "experience", "numerosity"};

bool Matches(const ClassifierRow& r, const PopulationQuery& q) {
  if (q.action && r.action != *q.action) return false;
  if (q.set == "M" && !r.in_match_set) return false;
  if (q.set == "A" && !r.in_action_set) return false;
  if (q.condition.size() > r.condition.size()) return false;
  for (std::size_t i = 0; i < q.condition.size(); ++i) {
    if (q.condition[i] != '?' && q.condition[i] != r.condition[i]) return false;
  }
  return true;
}

bool KeyLess(const std::string& sort, const ClassifierRow& a, const ClassifierRow& b) {
  if (sort == "id") return a.id < b.id;
  if (sort == "condition") return a.condition < b.condition;
  if (sort == "action") return a.action < b.action;
  if (sort == "prediction") return a.prediction < b.prediction;
  if (sort == "error") return a.error < b.error;
  if (sort == "experience") return a.experience < b.experience;
  if (sort == "numerosity") return a.numerosity < b.numerosity;
  return a.fitness < b.fitness;
}

std::size_t ParseLimit(const std::string& v) {
  try {
    std::size_t used = 0;
    const long n = std::stol(v, &used);
    if (used != v.size() || n < 0) throw std::invalid_argument(v);
    return static_cast<std::size_t>(n);
  } catch (const std::exception&) {
    throw CommandError(400, "limit must be a non-negative integer (got '" + v + "')");
  }
}

}  // namespace

PopulationQuery PopulationQuery::Parse(const json& params) {
  PopulationQuery q;
  for (const auto& [key, value] : params.items()) {
    if (!value.is_string()) throw CommandError(400, "query parameter '" + key + "' must be text");
    const std::string v = value.get<std::string>();
    if (key == "sort") {
      if (std::find(kColumns.begin(), kColumns.end(), v) == kColumns.end()) {
        throw CommandError(400,
                           "cannot sort by '" + v +
                               "' (expected id, condition, action, prediction, error, fitness, "
                               "experience or numerosity)");
      }
      q.sort = v;
    } else if (key == "order") {
      if (v != "asc" && v != "desc") throw CommandError(400, "order must be asc or desc");
      q.descending = v == "desc";
    } else if (key == "condition") {
      if (v.size() > 9 || v.find_first_not_of("01#?") != std::string::npos) {
        throw CommandError(400, "condition filter '" + v +
                                    "' must be up to 9 characters of 0, 1, # (a '?' matches any)");
      }
      q.condition = v;
    } else if (key == "action") {
      q.action = ParseArgument([&] { return ParseDirection(v); });
    } else if (key == "set") {
      if (v != "M" && v != "A" && v != "all") throw CommandError(400, "set must be M, A or all");
      q.set = v == "all" ? "" : v;
    } else if (key == "limit") {
      q.limit = ParseLimit(v);
    } else {
      throw CommandError(400, "unknown query parameter '" + key +
                                  "' (expected sort, order, condition, action, set, limit)");
    }
  }
  return q;
}

PopulationPage QueryPopulation(std::vector<ClassifierRow> rows, const PopulationQuery& query) {
  PopulationPage page;
  page.total = rows.size();
  page.sort = query.sort;
  page.order = query.descending ? "desc" : "asc";
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [&](const ClassifierRow& r) { return !Matches(r, query); }),
             rows.end());
  std::stable_sort(rows.begin(), rows.end(), [&](const ClassifierRow& a, const ClassifierRow& b) {
    return query.descending ? KeyLess(query.sort, b, a) : KeyLess(query.sort, a, b);
  });
  page.matched = rows.size();
  if (query.limit > 0 && rows.size() > query.limit) rows.resize(query.limit);
  page.classifiers = std::move(rows);
  return page;
}

void to_json(nlohmann::json& j, const PopulationPage& page) {
  j = {{"total", page.total},
       {"matched", page.matched},
       {"sort", page.sort},
       {"order", page.order},
       {"classifiers", page.classifiers}};
}

}  // namespace naoxcs::console
