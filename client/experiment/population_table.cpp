#include "client/experiment/population_table.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <vector>

namespace naoxcs::experiment {

std::string PopulationTable(const xcs::Population& population) {
  std::vector<std::size_t> order(population.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& x = population[a];
    const auto& y = population[b];
    if (x.experience != y.experience) return x.experience > y.experience;
    return x.numerosity > y.numerosity;
  });
  std::string text = "Condition  Action  Prediction   Error  Fitness   Exp.  Num.\n";
  char line[160];
  for (std::size_t i : order) {
    const auto& c = population[i];
    const char action[3] = {static_cast<char>('0' + ((c.action >> 1) & 1)),
                            static_cast<char>('0' + (c.action & 1)), '\0'};
    std::snprintf(line, sizeof line, "%-9s  %-6s  %10.1f  %6.1f  %7.2f  %5lld  %4d\n",
                  c.condition.ToString().c_str(), action, c.prediction, c.error, c.fitness,
                  static_cast<long long>(c.experience), c.numerosity);
    text += line;
  }
  return text;
}

}  // namespace naoxcs::experiment
