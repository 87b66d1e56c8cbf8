#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "client/controller/controller_config.hpp"
#include "common/messages.hpp"

namespace naoxcs::experiment {

/// One condition of an experiment: a controller configuration run `runs` times.
struct ConditionSpec {
  std::string name;   ///< file-system safe, e.g. "consistent-paper"
  std::string label;  ///< as the paper names it, e.g. "consistent actions within our framework"
  controller::ControllerConfig controller;
  std::optional<double> paper_seconds;  ///< the paper's Table II value, when it has one
};

/// A whole experiment: the task, the environment change and the conditions compared.
///
/// A run asks for `initial_scenario`, then runs training trials; the environment change is made
/// when the controller asks for it (once per run), or forced after `trials_before_change_max`
/// trials. Without `trials_after_change` the run has `training_trials` training trials in all;
/// with it, training goes on for that many trials after the change. `test_trials` greedy, frozen
/// trials end every run.
struct PresetSpec {
  std::string name;
  std::string description;
  std::string xcs_preset = "nao-paper";
  std::string initial_scenario;
  msg::EnvironmentChange change;
  std::string change_description;  ///< e.g. "rotate the body 0.1 rad left: one step left"
  std::uint32_t training_trials = 20;
  std::uint32_t trials_before_change_max = 20;
  std::uint32_t trials_after_change = 0;
  std::uint32_t test_trials = 2;
  std::vector<ConditionSpec> conditions;
  /// Run r of every condition uses the same seed (common random numbers), so conditions differ
  /// only by their settings. The relearn experiment needs it: its first task is learned with the
  /// same rates in every condition, so it is learned identically and the change comes at the same
  /// trial; only the relearning differs.
  bool paired_seeds = false;
  /// What the paper reports for this experiment, quoted in report.md.
  std::string paper_reference;

  /// Throws std::invalid_argument naming every bad field (conditions included).
  void Validate() const;
  /// The most training trials a run can have.
  std::uint32_t MaxTrainingTrials() const;
  /// Whether training goes on for trials_after_change trials after the change (Fig. 4-like),
  /// else a run trains for training_trials trials (Table II-like).
  bool TrainsAfterChange() const { return trials_after_change > 0; }
};

/// An environment change as the command line gives it, and how the report describes it.
struct ChangeSpec {
  msg::EnvironmentChange change;
  std::string description;
};

/// Parses "scenario:NAME" (switch to a scenario), "rotate:YAW" (turn the body by YAW rad,
/// positive left) or "move:YAW,PITCH" (put the target at that direction, rad). Throws
/// std::invalid_argument saying what is wrong and what is accepted.
ChangeSpec ParseChange(std::string_view text);

/// Runs `preset` in another world: `scenario` (a scenario name or file, or
/// msg::kWorldImageScenario for the robot's photograph) replaces the initial scenario when not
/// empty, `change` the environment change when set. Both go into the preset's description.
void UseWorld(PresetSpec& preset, const std::string& scenario,
              const std::optional<ChangeSpec>& change);

/// "table2" (Table II / Fig. 3) or "relearn" (Fig. 4); throws std::invalid_argument listing the
/// known names for any other.
PresetSpec MakePreset(std::string_view name);
std::vector<std::string> PresetNames();

}  // namespace naoxcs::experiment
