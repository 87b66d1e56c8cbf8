#include "client/console/population_query.hpp"

#include <gtest/gtest.h>

#include "client/console/command_error.hpp"

namespace naoxcs::console {
namespace {

using nlohmann::json;

ClassifierRow Row(std::uint64_t id, std::string condition, msg::Direction action, double fitness,
                  bool in_m = false, bool in_a = false) {
  ClassifierRow r;
  r.id = id;
  r.condition = std::move(condition);
  r.action = action;
  r.fitness = fitness;
  r.in_match_set = in_m;
  r.in_action_set = in_a;
  return r;
}

std::vector<ClassifierRow> Rows() {
  return {Row(0, "1########", msg::Direction::kUp, 0.2, true, false),
          Row(1, "10#######", msg::Direction::kLeft, 0.9, true, true),
          Row(2, "0########", msg::Direction::kUp, 0.5),
          Row(3, "11#######", msg::Direction::kUp, 0.5, true, false)};
}

std::vector<std::uint64_t> Ids(const PopulationPage& page) {
  std::vector<std::uint64_t> ids;
  for (const auto& c : page.classifiers) ids.push_back(c.id);
  return ids;
}

TEST(PopulationQueryTest, SortsByFitnessDescendingByDefaultAndKeepsTiesInOrder) {
  const PopulationPage page = QueryPopulation(Rows(), PopulationQuery::Parse(json::object()));
  EXPECT_EQ(Ids(page), (std::vector<std::uint64_t>{1, 2, 3, 0}));
  EXPECT_EQ(page.total, 4u);
  EXPECT_EQ(page.matched, 4u);
  EXPECT_EQ(json(page)["order"], "desc");
}

TEST(PopulationQueryTest, FiltersByConditionPatternActionAndSet) {
  auto q = PopulationQuery::Parse({{"condition", "1?"}, {"sort", "id"}, {"order", "asc"}});
  EXPECT_EQ(Ids(QueryPopulation(Rows(), q)), (std::vector<std::uint64_t>{0, 1, 3}));
  q = PopulationQuery::Parse({{"action", "up"}, {"set", "M"}, {"sort", "id"}, {"order", "asc"}});
  EXPECT_EQ(Ids(QueryPopulation(Rows(), q)), (std::vector<std::uint64_t>{0, 3}));
  q = PopulationQuery::Parse({{"set", "A"}});
  EXPECT_EQ(Ids(QueryPopulation(Rows(), q)), (std::vector<std::uint64_t>{1}));
}

TEST(PopulationQueryTest, LimitCutsAfterCountingTheMatches) {
  const PopulationPage page =
      QueryPopulation(Rows(), PopulationQuery::Parse({{"limit", "2"}, {"action", "up"}}));
  EXPECT_EQ(page.matched, 3u);
  EXPECT_EQ(Ids(page), (std::vector<std::uint64_t>{2, 3}));
  EXPECT_EQ(json(page)["classifiers"][0]["action_bits"], "00");
}

TEST(PopulationQueryTest, RefusesBadParameters) {
  for (const json& bad : {json{{"sort", "colour"}}, json{{"order", "up"}},
                          json{{"condition", "12"}}, json{{"set", "B"}}, json{{"limit", "-1"}},
                          json{{"limit", 3}}, json{{"colour", "red"}}, json{{"action", "in"}}}) {
    try {
      PopulationQuery::Parse(bad);
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const CommandError& e) {
      EXPECT_EQ(e.status(), 400) << bad.dump();
    }
  }
}

}  // namespace
}  // namespace naoxcs::console
