#include "client/controller/action_selector.hpp"

#include <stdexcept>

namespace naoxcs::controller {
namespace {

std::vector<int> Advocated(const PredictionValues& predictions, int except) {
  std::vector<int> actions;
  for (int a = 0; a < static_cast<int>(predictions.size()); ++a) {
    if (predictions[static_cast<std::size_t>(a)].has_value() && a != except) actions.push_back(a);
  }
  return actions;
}

}  // namespace

std::uint64_t ActionSelector::Below(std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("ActionSelector::Below(0)");
  // Rejection keeps the draw exactly uniform.
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t x = engine_();
  while (x >= limit) x = engine_();
  return x % n;
}

ActionChoice ActionSelector::Greedy(const PredictionValues& predictions) {
  std::vector<int> best;
  double best_value = 0.0;
  for (int a = 0; a < static_cast<int>(predictions.size()); ++a) {
    const auto& value = predictions[static_cast<std::size_t>(a)];
    if (!value) continue;
    if (best.empty() || *value > best_value) {
      best = {a};
      best_value = *value;
    } else if (*value == best_value) {
      best.push_back(a);
    }
  }
  if (best.empty()) throw std::invalid_argument("greedy choice from an empty prediction array");
  if (best.size() == 1) return {best.front(), kGreedy};
  return {best[Below(best.size())], kGreedyTie};
}

ActionChoice ActionSelector::Random(const PredictionValues& predictions) {
  const std::vector<int> actions = Advocated(predictions, -1);
  if (actions.empty()) throw std::invalid_argument("random choice from an empty prediction array");
  return {actions[Below(actions.size())], "random"};
}

ActionChoice ActionSelector::SemiUniform(const PredictionValues& predictions, double p_greedy) {
  if (Uniform() < p_greedy) return Greedy(predictions);
  return Random(predictions);
}

ActionChoice ActionSelector::ConsistentOnChange(int current, double matching_share,
                                                const PredictionValues& predictions) {
  if (matching_share >= 1.0) return {current, "continue"};
  if (matching_share <= 0.0) return {Random(predictions).action, "drop"};
  if (Uniform() < matching_share) return {current, "keep"};
  const std::vector<int> others = Advocated(predictions, current);
  if (others.empty()) return {current, "keep"};
  return {others[Below(others.size())], "reselect"};
}

}  // namespace naoxcs::controller
