#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "client/console/learner.hpp"

namespace naoxcs::console {

class Session;

/// The learning rates a `rates` command changes; the others are kept.
struct RatesUpdate {
  std::optional<double> beta_p;
  std::optional<double> beta_eps;
  std::optional<double> beta_f;

  /// Reads {beta_p?, beta_eps?, beta_f?}; throws CommandError(400) when none is given or one is
  /// not a finite number.
  static RatesUpdate Parse(const nlohmann::json& args);
};

// The live settings of the learner (the `mode`, `strategy` and `rates` commands). Each takes
// effect as the learner's setter says, and answers {ok, <the setting>}.
nlohmann::json SetMode(Session& session, RunMode mode);
nlohmann::json SetStrategy(Session& session, controller::ExploreStrategy strategy);
/// Throws CommandError(400) for a rate outside (0, 1], keeping the rates in force.
nlohmann::json SetRates(Session& session, const RatesUpdate& update);

}  // namespace naoxcs::console
