#include "client/console/learner_settings.hpp"

#include <stdexcept>
#include <string>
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

namespace {

controller::LearningRates Updated(controller::LearningRates rates, const RatesUpdate& update) {
  rates.prediction = update.beta_p.value_or(rates.prediction);
  rates.error = update.beta_eps.value_or(rates.error);
  rates.fitness = update.beta_f.value_or(rates.fitness);
  return rates;
}

// The first rate of `update` that alone makes `current` invalid (LearningRates::Validate(), the
// one range check, decides), so the error can name it as its field.
std::string BadRate(const controller::LearningRates& current, const RatesUpdate& update) {
  for (const auto& [key, value] :
       {std::pair{"beta_p", &RatesUpdate::beta_p}, std::pair{"beta_eps", &RatesUpdate::beta_eps},
        std::pair{"beta_f", &RatesUpdate::beta_f}}) {
    if (!(update.*value)) continue;
    RatesUpdate one;
    one.*value = update.*value;
    try {
      Updated(current, one).Validate();
    } catch (const std::invalid_argument&) {
      return key;
    }
  }
  return {};
}

}  // namespace

json SetRates(Session& session, const RatesUpdate& update) {
  controller::LearningRates rates;
  session.UseLearner([&](Learner& learner) {
    const controller::LearningRates current = learner.learning_rates();
    rates = Updated(current, update);
    try {
      learner.SetLearningRates(rates);
    } catch (const std::invalid_argument& e) {
      throw CommandError(400, e.what(), BadRate(current, update));
    }
  });
  return {{"ok", true}, {"rates", RatesJson(rates)}};
}

}  // namespace naoxcs::console
