#include "client/experiment/execute_run.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <sstream>

#include "client/controller/learning_controller.hpp"
#include "client/experiment/population_table.hpp"
#include "client/link/forwarding_robot_link.hpp"
#include "client/vision/grid_config_file.hpp"
#include "client/xcs/parameters.hpp"
#include "common/atomic_file.hpp"

namespace naoxcs::experiment {
namespace {

constexpr std::chrono::milliseconds kChangeTimeout{10000};

std::uint64_t SplitMix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t Fnv1a(const std::string& text, std::uint64_t hash = 0xCBF29CE484222325ULL) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001B3ULL;
  }
  return hash;
}

void RequestChange(client::RobotLink& link, const msg::EnvironmentChange& change,
                   const std::string& what) {
  const msg::ServerStatus status = link.RequestEnvironmentChange(change, kChangeTimeout);
  if (status.last_change_outcome != msg::ChangeOutcome::kApplied) {
    throw std::runtime_error("the robot did not apply " + what + " (" +
                             std::string(msg::ToString(status.last_change_outcome)) +
                             (status.last_change_detail.empty() ? "" : ": ") +
                             status.last_change_detail +
                             (status.last_change_outcome == msg::ChangeOutcome::kOperatorMustAct
                                  ? "); a person must make it: give experiment --operator-command "
                                    "CMD, or run the experiment from a terminal to be prompted"
                                  : "); experiments need a backend that applies environment "
                                    "changes"));
  }
}

std::string ChangedScenario(const PresetSpec& preset) {
  if (preset.change.kind == msg::EnvironmentChangeKind::kScenario) return preset.change.scenario;
  return preset.initial_scenario + "+change";
}

nlohmann::json RatesJson(const controller::LearningRates& r) {
  return {{"beta_p", r.prediction}, {"beta_eps", r.error}, {"beta_f", r.fitness}};
}

}  // namespace

std::uint64_t RunSeed(std::uint64_t base_seed, const std::string& preset,
                      const std::string& condition, std::uint32_t run) {
  const std::uint64_t names = Fnv1a(condition, Fnv1a(preset + "/"));
  return SplitMix(SplitMix(base_seed ^ names) + run);
}

std::uint64_t ConditionRunSeed(const PresetSpec& preset, std::uint64_t base_seed,
                               const std::string& condition, std::uint32_t run) {
  return RunSeed(base_seed, preset.name, preset.paired_seeds ? std::string() : condition, run);
}

std::filesystem::path RunFolder(const std::filesystem::path& out, const std::string& condition,
                                std::uint32_t run) {
  std::ostringstream name;
  name << "run-" << (run < 10 ? "0" : "") << run;
  return out / condition / name.str();
}

RunResult ExecuteRun(const PresetSpec& preset, const ConditionSpec& condition, std::uint32_t run,
                     std::uint64_t seed, client::RobotLink& link, const vision::GridConfig& grid,
                     const std::filesystem::path& out, const StopRequested& stop,
                     const TrialCallback& on_trial, const Relink& relink) {
  // Every call goes through `robot`, so that after a link failure the run goes on over the link
  // `relink` gives.
  client::ForwardingRobotLink robot(link);
  msg::EnvironmentChange initial;
  initial.kind = msg::EnvironmentChangeKind::kScenario;
  initial.scenario = preset.initial_scenario;
  const auto request_initial = [&]() {
    RequestChange(robot, initial, "the scenario '" + preset.initial_scenario + "'");
  };

  const xcs::Parameters parameters = xcs::Preset(preset.xcs_preset);
  controller::LearningController controller(robot, xcs::Xcs(parameters, 9, 4, SplitMix(seed ^ 1)),
                                            grid, condition.controller, SplitMix(seed ^ 2));
  RunResult result;
  bool changed = false;
  std::string scenario = preset.initial_scenario;
  const auto make_change = [&]() {
    RequestChange(robot, preset.change, "the environment change");
    changed = true;
    scenario = ChangedScenario(preset);
    result.change_after_trial = static_cast<std::int32_t>(controller.trials_run());
  };
  controller.set_change_handler([&]() {
    ++result.robot_requests;
    if (changed) return false;
    make_change();
    result.change_requested_by_robot = true;
    return true;
  });

  std::uint32_t since_change = 0;
  const auto record = [&](controller::TrialResult trial) {
    if (stop && stop()) throw RunStopped("stopped");
    trial.record.scenario = scenario;
    TrialRow row{trial.record, changed ? ++since_change : 0};
    // A change made by the handler at the end of this trial belongs to the next trial.
    if (changed && result.change_after_trial == static_cast<std::int32_t>(trial.record.trial)) {
      row.trials_since_change = 0;
      row.record.scenario = preset.initial_scenario;
      since_change = 0;
    }
    result.trials.push_back(row);
    result.steps.insert(result.steps.end(), trial.steps.begin(), trial.steps.end());
    if (on_trial) on_trial(row.record);
  };

  // The run between two trials, kept (only when the run can go on after a link failure) so that
  // a trial the link broke off is redone from the state it started in.
  struct Saved {
    controller::LearningController::Checkpoint controller;
    std::size_t trials = 0;
    std::size_t steps = 0;
    std::int32_t change_after_trial = -1;
    bool change_requested_by_robot = false;
    std::uint32_t robot_requests = 0;
    bool changed = false;
    std::string scenario;
    std::uint32_t since_change = 0;
  };
  std::optional<Saved> saved;
  int recoveries = 0;
  // The world as it was when the saved trial began: the scenario, the change if it was made,
  // and the head where the last trial ended (a restarted server starts in its own scenario
  // with the head at (0, 0)).
  const auto restore_world = [&]() {
    request_initial();
    if (changed) RequestChange(robot, preset.change, "the environment change (again)");
    controller.ResumeOnRobot();
  };
  // Runs `unit` (one trial and what comes before it); when the link fails and `relink` gives
  // another, goes back to the state before it and runs it again, so the results are those of
  // an uninterrupted run.
  const auto guarded = [&](const std::function<void()>& unit) {
    if (relink) {
      saved = Saved{controller.SaveCheckpoint(),
                    result.trials.size(),
                    result.steps.size(),
                    result.change_after_trial,
                    result.change_requested_by_robot,
                    result.robot_requests,
                    changed,
                    scenario,
                    since_change};
    }
    for (bool redo = false;; redo = true) {
      try {
        if (redo) restore_world();
        unit();
        return;
      } catch (const client::LinkError& e) {
        if (!relink || recoveries >= kMaxLinkRecoveries) throw;
        client::RobotLink* next = relink(e);
        if (next == nullptr) throw;
        ++recoveries;
        robot.Rebind(*next);
        controller.RestoreCheckpoint(saved->controller);
        result.trials.resize(saved->trials);
        result.steps.resize(saved->steps);
        result.change_after_trial = saved->change_after_trial;
        result.change_requested_by_robot = saved->change_requested_by_robot;
        result.robot_requests = saved->robot_requests;
        changed = saved->changed;
        scenario = saved->scenario;
        since_change = saved->since_change;
      }
    }
  };

  const auto training_done = [&]() {
    const std::uint32_t n = controller.trials_run();
    if (preset.trials_after_change == 0) return n >= preset.training_trials;
    return changed && since_change >= preset.trials_after_change;
  };
  guarded(request_initial);
  while (!training_done()) {
    guarded([&]() {
      if (!changed && controller.trials_run() >= preset.trials_before_change_max) {
        make_change();
        controller.NotifyEnvironmentChanged();
      }
      record(controller.RunTrial());
    });
  }
  guarded([&]() {
    if (changed) return;
    make_change();
    controller.NotifyEnvironmentChanged();
  });
  for (std::uint32_t i = 0; i < preset.test_trials; ++i) {
    guarded([&]() { record(controller.RunTestTrial()); });
  }

  if (out.empty()) return result;
  const std::filesystem::path dir = RunFolder(out, condition.name, run);
  WriteFileAtomically(dir / "trials.csv", TrialsCsv(result.trials));
  WriteFileAtomically(dir / "steps.csv", StepsCsv(result.steps));
  controller.xcs().Save(dir / "population.xcs");
  WriteFileAtomically(dir / "population.txt", PopulationTable(controller.xcs().population()));

  nlohmann::json params;
  for (const auto& [key, value] : xcs::ParameterValues(parameters)) params[key] = value;
  const controller::ControllerConfig& c = condition.controller;
  nlohmann::json run_json = {
      {"format", "naoxcs-run"},
      {"version", 1},
      {"status", "complete"},
      {"preset", preset.name},
      {"condition", condition.name},
      {"label", condition.label},
      {"run", run},
      {"seed", seed},
      {"initial_scenario", preset.initial_scenario},
      {"change",
       {{"kind", std::string(msg::ToString(preset.change.kind))},
        {"scenario", preset.change.scenario},
        {"yaw_rad", preset.change.yaw_rad},
        {"pitch_rad", preset.change.pitch_rad},
        {"description", preset.change_description},
        {"after_trial", result.change_after_trial},
        {"requested_by_robot", result.change_requested_by_robot},
        {"robot_requests", result.robot_requests}}},
      {"controller",
       {{"strategy", std::string(controller::ToString(c.strategy))},
        {"framework", std::string(controller::ToString(c.framework))},
        {"learned_rule", std::string(controller::ToString(c.learned_rule))},
        {"explore_start", std::string(controller::ToString(c.explore_start))},
        {"learn_at_step_limit", c.trial.learn_at_step_limit},
        {"rates", RatesJson(c.rates)},
        {"relearning_rates", RatesJson(c.relearning_rates)},
        {"semi_uniform_p_greedy", c.semi_uniform_p_greedy},
        {"step_rad", c.trial.step_rad},
        {"speed_rad_per_s", c.trial.speed_rad_per_s},
        {"boundary_rad", c.trial.boundary_rad},
        {"max_steps", c.trial.max_steps}}},
      {"vision", vision::GridConfigToJson(grid)},
      {"xcs_preset", preset.xcs_preset},
      {"xcs_parameters", params},
      {"trials", result.trials.size()},
      {"final_state", std::string(controller::ToString(controller.state()))},
      {"macro_population", controller.xcs().macro_size()},
  };
  WriteFileAtomically(dir / "run.json", run_json.dump(2) + "\n");
  return result;
}

}  // namespace naoxcs::experiment
