#include "client/console/learner_settings.hpp"

#include <utility>

#include "client/console/api_json.hpp"
#include "client/console/command_args.hpp"
#include "client/console/session.hpp"

namespace naoxcs::console {

using nlohmann::json;

RatesUpdate RatesUpdate::Parse(const json& args) {
  if (args.empty()) throw CommandError(400, "give at least one of beta_p, beta_eps, beta_f");
  RatesUpdate update;
  for (const auto& [key, target] :
       {std::pair{"beta_p", &update.beta_p}, std::pair{"beta_eps", &update.beta_eps},
        std::pair{"beta_f", &update.beta_f}}) {
    if (args.contains(key)) *target = GetNumber(args, key);
  }
  return update;
}

json SetMode(Session& session, RunMode mode) {
  session.UseLearner([&](Learner& learner) { learner.SetMode(mode); });
  return {{"ok", true}, {"mode", ToString(mode)}};
}

json SetStrategy(Session& session, controller::ExploreStrategy strategy) {
  session.UseLearner([&](Learner& learner) { learner.SetStrategy(strategy); });
  return {{"ok", true}, {"strategy", controller::ToString(strategy)}};
}

json SetRates(Session& session, const RatesUpdate& update) {
  controller::LearningRates rates;
  session.UseLearner([&](Learner& learner) {
    rates = learner.learning_rates();
    rates.prediction = update.beta_p.value_or(rates.prediction);
    rates.error = update.beta_eps.value_or(rates.error);
    rates.fitness = update.beta_f.value_or(rates.fitness);
    ParseArgument([&] { learner.SetLearningRates(rates); });
  });
  return {{"ok", true}, {"rates", RatesJson(rates)}};
}

}  // namespace naoxcs::console
