#include "client/xcs/parameters.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "common/config_checker.hpp"

namespace naoxcs::xcs {

namespace {

using Field = std::variant<int Parameters::*, double Parameters::*, bool Parameters::*,
                           ParentSelection Parameters::*, CrossoverKind Parameters::*,
                           MutationKind Parameters::*, UpdateOrder Parameters::*,
                           OffspringFitness Parameters::*>;

struct FieldInfo {
  const char* key;
  Field field;
};

// The keys follow Butz & Wilson's notation so that --set reads like the literature.
const std::vector<FieldInfo>& Fields() {
  static const std::vector<FieldInfo> fields = {
      {"N", &Parameters::population_size},
      {"beta_p", &Parameters::beta_p},
      {"beta_eps", &Parameters::beta_eps},
      {"beta_F", &Parameters::beta_f},
      {"beta_as", &Parameters::beta_as},
      {"alpha", &Parameters::alpha},
      {"epsilon_0", &Parameters::epsilon_0},
      {"nu", &Parameters::nu},
      {"gamma", &Parameters::gamma},
      {"theta_GA", &Parameters::theta_ga},
      {"chi", &Parameters::chi},
      {"mu", &Parameters::mu},
      {"theta_del", &Parameters::theta_del},
      {"delta", &Parameters::delta},
      {"theta_sub", &Parameters::theta_sub},
      {"P_hash", &Parameters::p_hash},
      {"p_I", &Parameters::prediction_initial},
      {"epsilon_I", &Parameters::error_initial},
      {"F_I", &Parameters::fitness_initial},
      {"p_explr", &Parameters::p_explore},
      {"theta_mna", &Parameters::theta_mna},
      {"doGASubsumption", &Parameters::do_ga_subsumption},
      {"doActionSetSubsumption", &Parameters::do_action_set_subsumption},
      {"selection", &Parameters::selection},
      {"tau", &Parameters::tau},
      {"crossover", &Parameters::crossover},
      {"mutation", &Parameters::mutation},
      {"offspring_fitness_factor", &Parameters::offspring_fitness_factor},
      {"doSpecify", &Parameters::do_specify},
      {"P_sp", &Parameters::specify_probability},
      {"N_sp", &Parameters::specify_experience},
      {"offspring_fitness", &Parameters::offspring_fitness},
      {"update_order", &Parameters::update_order},
      {"GA_subsumption_fallback", &Parameters::ga_subsumption_fallback},
  };
  return fields;
}

std::string FormatDouble(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

[[noreturn]] void BadValue(std::string_view key, std::string_view value,
                           std::string_view expected) {
  throw std::invalid_argument("parameter " + std::string(key) + ": cannot read \"" +
                              std::string(value) + "\" as " + std::string(expected));
}

int ParseInt(std::string_view key, std::string_view text) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    BadValue(key, text, "an integer");
  }
  return value;
}

double ParseDouble(std::string_view key, std::string_view text) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    BadValue(key, text, "a number");
  }
  return value;
}

bool ParseBool(std::string_view key, std::string_view text) {
  if (text == "1" || text == "true" || text == "on" || text == "yes") {
    return true;
  }
  if (text == "0" || text == "false" || text == "off" || text == "no") {
    return false;
  }
  BadValue(key, text, "a boolean (true/false, 1/0, on/off)");
}

std::string ToText(ParentSelection v) {
  return v == ParentSelection::kTournament ? "tournament" : "roulette";
}
std::string ToText(CrossoverKind v) {
  switch (v) {
    case CrossoverKind::kUniform:
      return "uniform";
    case CrossoverKind::kOnePoint:
      return "one-point";
    case CrossoverKind::kTwoPoint:
      break;
  }
  return "two-point";
}
std::string ToText(MutationKind v) {
  return v == MutationKind::kFree ? "free" : "niche";
}
std::string ToText(UpdateOrder v) {
  return v == UpdateOrder::kErrorFirst ? "error-first" : "prediction-first";
}
std::string ToText(OffspringFitness v) {
  return v == OffspringFitness::kPerMicro ? "per-micro" : "whole";
}

// Reads an enumerated value by its ToText() name.
template <typename T>
T ParseNamed(std::string_view key, std::string_view text, std::initializer_list<T> values) {
  std::string names;
  for (const T v : values) {
    if (text == ToText(v)) {
      return v;
    }
    names += (names.empty() ? "" : " or ") + ToText(v);
  }
  BadValue(key, text, names);
}

}  // namespace

std::vector<std::string> Parameters::Problems() const {
  ConfigChecker check;
  check.Require(population_size >= 1, "N = " + std::to_string(population_size) + " must be >= 1");
  check.Range("beta_p", beta_p, 0, 1, true);
  check.Range("beta_eps", beta_eps, 0, 1, true);
  check.Range("beta_F", beta_f, 0, 1, true);
  check.Range("beta_as", beta_as, 0, 1, true);
  check.Range("alpha", alpha, 0, 1, true);
  check.Range("epsilon_0", epsilon_0, 0, 1e300, true);
  check.AtLeast("nu", nu, 0);
  check.Range("gamma", gamma, 0, 1);
  check.AtLeast("theta_GA", theta_ga, 0);
  check.Range("chi", chi, 0, 1);
  check.Range("mu", mu, 0, 1);
  check.AtLeast("theta_del", theta_del, 0);
  check.Range("delta", delta, 0, 1);
  check.AtLeast("theta_sub", theta_sub, 0);
  check.Range("P_hash", p_hash, 0, 1);
  check.Finite("p_I", prediction_initial);
  check.AtLeast("epsilon_I", error_initial, 0);
  check.Range("F_I", fitness_initial, 0, 1e300, true);
  check.Range("p_explr", p_explore, 0, 1);
  check.Require(theta_mna >= 0,
                "theta_mna = " + std::to_string(theta_mna) + " must be >= 0 (0 = all actions)");
  check.Range("tau", tau, 0, 1, true);
  check.Range("offspring_fitness_factor", offspring_fitness_factor, 0, 1, true);
  check.Range("P_sp", specify_probability, 0, 1);
  check.AtLeast("N_sp", specify_experience, 0);
  return check.problems();
}

void Parameters::Validate() const {
  const auto problems = Problems();
  if (problems.empty()) {
    return;
  }
  std::string message = "invalid XCS parameters: ";
  for (std::size_t i = 0; i < problems.size(); ++i) {
    message += (i == 0 ? "" : "; ") + problems[i];
  }
  throw std::invalid_argument(message);
}

void SetParameter(Parameters& parameters, std::string_view key, std::string_view value) {
  if (key == "beta") {
    const double beta = ParseDouble(key, value);
    parameters.beta_p = parameters.beta_eps = parameters.beta_f = parameters.beta_as = beta;
    return;
  }
  for (const FieldInfo& info : Fields()) {
    if (key != info.key) {
      continue;
    }
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(parameters.*member)>;
          if constexpr (std::is_same_v<T, int>) {
            parameters.*member = ParseInt(key, value);
          } else if constexpr (std::is_same_v<T, double>) {
            parameters.*member = ParseDouble(key, value);
          } else if constexpr (std::is_same_v<T, bool>) {
            parameters.*member = ParseBool(key, value);
          } else if constexpr (std::is_same_v<T, ParentSelection>) {
            parameters.*member = ParseNamed(
                key, value, {ParentSelection::kRouletteWheel, ParentSelection::kTournament});
          } else if constexpr (std::is_same_v<T, CrossoverKind>) {
            parameters.*member = ParseNamed(
                key, value,
                {CrossoverKind::kUniform, CrossoverKind::kOnePoint, CrossoverKind::kTwoPoint});
          } else if constexpr (std::is_same_v<T, MutationKind>) {
            parameters.*member =
                ParseNamed(key, value, {MutationKind::kNiche, MutationKind::kFree});
          } else if constexpr (std::is_same_v<T, UpdateOrder>) {
            parameters.*member =
                ParseNamed(key, value, {UpdateOrder::kPredictionFirst, UpdateOrder::kErrorFirst});
          } else {
            parameters.*member =
                ParseNamed(key, value, {OffspringFitness::kWhole, OffspringFitness::kPerMicro});
          }
        },
        info.field);
    return;
  }
  std::string known;
  for (const FieldInfo& info : Fields()) {
    known += (known.empty() ? "" : ", ") + std::string(info.key);
  }
  throw std::invalid_argument("unknown parameter \"" + std::string(key) + "\" (known: beta, " +
                              known + ")");
}

std::vector<std::pair<std::string, std::string>> ParameterValues(const Parameters& parameters) {
  std::vector<std::pair<std::string, std::string>> values;
  for (const FieldInfo& info : Fields()) {
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(parameters.*member)>;
          const T& v = parameters.*member;
          std::string text;
          if constexpr (std::is_same_v<T, int>) {
            text = std::to_string(v);
          } else if constexpr (std::is_same_v<T, double>) {
            text = FormatDouble(v);
          } else if constexpr (std::is_same_v<T, bool>) {
            text = v ? "true" : "false";
          } else {
            text = ToText(v);
          }
          values.emplace_back(info.key, text);
        },
        info.field);
  }
  return values;
}

std::vector<std::string> ParameterNames() {
  std::vector<std::string> names;
  for (const FieldInfo& info : Fields()) {
    names.emplace_back(info.key);
  }
  return names;
}

Parameters Preset(std::string_view name) {
  if (name == "butz-wilson") {
    return Parameters{};
  }
  // Wilson (1995), "Classifier fitness based on accuracy", Woods2 experiments: N = 800, beta 0.2,
  // gamma 0.71, theta_GA 25, epsilon_0 0.01 of the 1000 reward, alpha 0.1, chi 0.8, mu 0.01,
  // delta 0.1, P# 0.5, p_I 10. Subsumption came later (1998) and is off; mutation is the free
  // mutation of that paper.
  Parameters woods2;
  woods2.population_size = 800;
  woods2.gamma = 0.71;
  woods2.theta_ga = 25;
  woods2.chi = 0.8;
  woods2.mu = 0.01;
  woods2.delta = 0.1;
  woods2.p_hash = 0.5;
  woods2.prediction_initial = 10;
  woods2.error_initial = 0;
  woods2.fitness_initial = 0.01;
  woods2.do_ga_subsumption = false;
  woods2.do_action_set_subsumption = false;
  woods2.mutation = MutationKind::kFree;
  if (name == "wilson-woods2") {
    return woods2;
  }
  if (name == "nao-paper") {
    // Table I of the NAO paper, every value; the fields it does not list stay at wilson-woods2,
    // the settings the paper says it took as reference. Its trial step limit N_s = 20 belongs to
    // the trial loop, not to XCS.
    Parameters nao = woods2;
    nao.population_size = 100;
    nao.gamma = 0.7;
    nao.beta_p = 0.2;
    nao.beta_eps = 0.2;
    nao.beta_f = 0.2;
    nao.chi = 0.8;
    nao.mu = 0.04;
    nao.epsilon_0 = 10;
    nao.alpha = 0.1;
    nao.nu = 5;
    nao.prediction_initial = 10;
    nao.error_initial = 0;
    nao.fitness_initial = 0.01;
    nao.p_hash = 0.6;
    nao.theta_ga = 5;
    nao.theta_del = 20;
    // The paper lists the updates as (1), then (4) with |P - p_j|, then (5): the error is measured
    // against the prediction (1) has just moved. The offspring fitness and GA subsumption are the
    // ones the robot experiments were run with (the whole parent's fitness, parents only).
    nao.update_order = UpdateOrder::kPredictionFirst;
    nao.offspring_fitness = OffspringFitness::kWhole;
    nao.ga_subsumption_fallback = false;
    // Table I is silent on subsumption; section III-F describes GA subsumption as part of the
    // system the robot ran, so it is on. Action set subsumption is not mentioned and stays off.
    nao.do_ga_subsumption = true;
    return nao;
  }
  if (name == "mux20") {
    // The 20-multiplexer with N = 2000 (docs/xcs-validation.md, "A preset for the
    // 20-multiplexer"): covering with P# = 0.5 instead of 0.33, uniform crossover, theta_GA = 12
    // instead of 25 and mutation 0.02 instead of 0.04. On held-out seeds 11-40 the first
    // 1000-problem window at >= 99 % comes at 23 000 (19 000-28 000) explore problems, butz-wilson
    // with N = 2000 at 42 500 (34 000-47 000).
    Parameters mux20;
    mux20.population_size = 2000;
    mux20.p_hash = 0.5;
    mux20.crossover = CrossoverKind::kUniform;
    mux20.theta_ga = 12;
    mux20.mu = 0.02;
    return mux20;
  }
  if (name == "mux37") {
    // The 37-multiplexer (docs/xcs-validation.md): with P# = 0.33 covering makes rules of about 25
    // specific positions that almost never match again, so every rule keeps numerosity 1 and the
    // GA, which needs repeated action sets, starves. Butz et al. (2003) use N = 5000 with a larger
    // P# and tournament selection. Mutation mu = 0.04 flips 1.5 of the 37 positions per offspring
    // and keeps the population at ~55 % correct after 150 000 problems; 0.01 reaches 99 % at
    // 165 000-190 000 (docs/xcs-validation.md).
    Parameters mux37;
    mux37.population_size = 5000;
    mux37.p_hash = 0.65;
    mux37.selection = ParentSelection::kTournament;
    mux37.mu = 0.01;
    return mux37;
  }
  std::string known;
  for (const auto& n : PresetNames()) {
    known += (known.empty() ? "" : ", ") + n;
  }
  throw std::invalid_argument("unknown preset \"" + std::string(name) + "\" (known: " + known +
                              ")");
}

Parameters MultiStepDefaults() {
  Parameters p = Preset("butz-wilson");
  p.do_action_set_subsumption = false;
  p.do_specify = true;
  p.mu = 0.01;
  return p;
}

std::vector<std::string> PresetNames() {
  return {"butz-wilson", "wilson-woods2", "nao-paper", "mux20", "mux37"};
}

}  // namespace naoxcs::xcs
