#include "client/experiment/preset.hpp"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/world_image_scenario.hpp"

namespace naoxcs::experiment {
namespace {

std::string Number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

using controller::ExploreStrategy;
using controller::FrameworkKind;
using controller::LearningRates;

ConditionSpec Table2Condition(ExploreStrategy strategy, FrameworkKind framework, double seconds) {
  ConditionSpec c;
  c.name = std::string(controller::ToString(strategy)) + "-" +
           std::string(controller::ToString(framework));
  const char* actions = strategy == ExploreStrategy::kUniform       ? "uniform actions"
                        : strategy == ExploreStrategy::kSemiUniform ? "semi-uniform actions"
                                                                    : "consistent actions";
  c.label =
      std::string(actions) + (framework == FrameworkKind::kWilson ? " within Wilson's framework"
                                                                  : " within our framework");
  c.controller.strategy = strategy;
  c.controller.framework = framework;
  c.paper_seconds = seconds;
  return c;
}

ConditionSpec RelearnCondition(const LearningRates& rates) {
  ConditionSpec c;
  std::ostringstream name;
  name << "beta-" << rates.prediction << "-" << rates.error << "-" << rates.fitness;
  c.name = name.str();
  c.label = "beta" + rates.ToString();
  c.controller.strategy = ExploreStrategy::kConsistent;
  c.controller.framework = FrameworkKind::kPaper;
  c.controller.rates = {};  // every run learns the first task with the default 0.2
  c.controller.relearning_rates = rates;
  return c;
}

}  // namespace

std::vector<std::string> PresetNames() {
  return {"table2", "relearn"};
}

PresetSpec MakePreset(std::string_view name) {
  PresetSpec p;
  p.name = std::string(name);
  if (name == "table2") {
    p.description =
        "Table II / Fig. 3: five explore strategy x framework conditions on the two-left task, "
        "with the paper's environment change once the robot has learned";
    p.initial_scenario = "two-left";
    // The paper turns the robot's body; after the change one step left reaches the goal.
    p.change.kind = msg::EnvironmentChangeKind::kRotateBody;
    p.change.yaw_rad = 0.1;
    p.change_description = "rotate the body 0.1 rad to the left: one step left reaches the goal";
    p.training_trials = 20;
    p.trials_before_change_max = 20;
    p.test_trials = 2;
    // Run k of every condition has the same seed, so conditions are compared by paired tests.
    p.paired_seeds = true;
    p.conditions = {
        Table2Condition(ExploreStrategy::kUniform, FrameworkKind::kWilson, 34.2),
        Table2Condition(ExploreStrategy::kSemiUniform, FrameworkKind::kWilson, 30.5),
        Table2Condition(ExploreStrategy::kSemiUniform, FrameworkKind::kPaper, 24.4),
        Table2Condition(ExploreStrategy::kConsistent, FrameworkKind::kWilson, 20.2),
        Table2Condition(ExploreStrategy::kConsistent, FrameworkKind::kPaper, 19.5),
    };
    p.paper_reference =
        "Table II (average time per trial, s): uniform/Wilson 34.2, semi-uniform/Wilson 30.5, "
        "semi-uniform/ours 24.4, consistent/Wilson 20.2, consistent/ours 19.5. Fig. 3(a): "
        "consistent actions steadily decrease from the 10th trial.";
    return p;
  }
  if (name == "relearn") {
    p.description =
        "Fig. 4: learn two-up-two-left with beta = (0.2, 0.2, 0.2), change to three-right, and "
        "relearn with different learning rates beta(beta_p, beta_eps, beta_F)";
    p.initial_scenario = "two-up-two-left";
    p.change.kind = msg::EnvironmentChangeKind::kScenario;
    p.change.scenario = "three-right";
    p.change_description = "switch to the three-right scenario: the old knowledge misleads";
    p.training_trials = 0;
    p.trials_before_change_max = 40;
    p.trials_after_change = 30;
    p.test_trials = 2;
    p.paired_seeds = true;
    p.conditions = {
        RelearnCondition({0.2, 0.2, 0.2}), RelearnCondition({0.8, 0.2, 0.2}),
        RelearnCondition({0.2, 0.8, 0.2}), RelearnCondition({0.2, 0.2, 0.8}),
        RelearnCondition({0.8, 0.8, 0.8}),
    };
    p.paper_reference =
        "Fig. 4: beta_p = 0.8 performs better than the default 0.2 and stably converges around "
        "the 15th trial.";
    return p;
  }
  std::string known;
  for (const auto& n : PresetNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown experiment preset '" + std::string(name) +
                              "' (known: " + known + ")");
}

ChangeSpec ParseChange(std::string_view text) {
  const auto bad = [&text](const std::string& why) {
    return std::invalid_argument("bad environment change '" + std::string(text) + "': " + why +
                                 " (expected scenario:NAME, rotate:YAW or move:YAW,PITCH, angles "
                                 "in rad)");
  };
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) throw bad("no kind");
  const std::string kind(text.substr(0, colon));
  const std::string value(text.substr(colon + 1));
  const auto number = [&bad](const std::string& s, double limit) {
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(s, &used);
    } catch (const std::exception&) {
      throw bad("'" + s + "' is not a number");
    }
    if (used != s.size() || !std::isfinite(x) || std::abs(x) > limit) {
      throw bad("'" + s + "' is not a number in [-" + Number(limit) + ", " + Number(limit) + "]");
    }
    return x;
  };
  ChangeSpec spec;
  if (kind == "scenario") {
    if (value.empty()) throw bad("no scenario name");
    spec.change.kind = msg::EnvironmentChangeKind::kScenario;
    spec.change.scenario = value;
    spec.description = "switch to the scenario " + value;
  } else if (kind == "rotate") {
    spec.change.kind = msg::EnvironmentChangeKind::kRotateBody;
    spec.change.yaw_rad = number(value, 3.2);
    spec.description = "rotate the body " + Number(spec.change.yaw_rad) + " rad (positive left)";
  } else if (kind == "move") {
    const std::size_t comma = value.find(',');
    if (comma == std::string::npos) throw bad("move needs YAW,PITCH");
    spec.change.kind = msg::EnvironmentChangeKind::kMoveTarget;
    spec.change.yaw_rad = number(value.substr(0, comma), 3.2);
    spec.change.pitch_rad = number(value.substr(comma + 1), 1.5);
    spec.description = "move the target to yaw " + Number(spec.change.yaw_rad) + ", pitch " +
                       Number(spec.change.pitch_rad) + " rad";
  } else {
    throw bad("unknown kind '" + kind + "'");
  }
  return spec;
}

void UseWorld(PresetSpec& preset, const std::string& scenario,
              const std::optional<ChangeSpec>& change) {
  if (!scenario.empty() && scenario != preset.initial_scenario) {
    preset.initial_scenario = scenario;
    preset.description +=
        "; run on " + (scenario == msg::kWorldImageScenario ? std::string("the robot's world image")
                                                            : "the scenario " + scenario);
  }
  if (change) {
    preset.change = change->change;
    preset.change_description = change->description;
  }
}

std::uint32_t PresetSpec::MaxTrainingTrials() const {
  if (TrainsAfterChange()) return trials_before_change_max + trials_after_change;
  return training_trials;
}

void PresetSpec::Validate() const {
  std::ostringstream errors;
  if (name.empty()) errors << " name is empty;";
  if (initial_scenario.empty()) errors << " initial_scenario is empty;";
  if (trials_after_change == 0 && training_trials == 0) {
    errors << " training_trials=0 (must be > 0 without trials_after_change);";
  }
  if (trials_after_change > 0 && trials_before_change_max == 0) {
    errors << " trials_before_change_max=0 (must be > 0 with trials_after_change);";
  }
  if (MaxTrainingTrials() + test_trials > 100000) errors << " too many trials per run;";
  if (conditions.empty()) errors << " no conditions;";
  std::set<std::string> names;
  for (const ConditionSpec& c : conditions) {
    if (c.name.empty() || c.name.find_first_of("/\\ ,") != std::string::npos) {
      errors << " condition name '" << c.name << "' is not a plain file name;";
    }
    if (!names.insert(c.name).second) errors << " condition '" << c.name << "' appears twice;";
    try {
      c.controller.Validate();
    } catch (const std::invalid_argument& e) {
      errors << " condition " << c.name << ": " << e.what() << ";";
    }
  }
  if (!errors.str().empty())
    throw std::invalid_argument("bad experiment '" + name + "':" + errors.str());
}

}  // namespace naoxcs::experiment
