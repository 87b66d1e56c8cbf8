#include "client/experiment/experiment_runner.hpp"

#include <nlohmann/json.hpp>

#include <exception>

#include "client/vision/grid_config_file.hpp"
#include "common/atomic_file.hpp"

namespace naoxcs::experiment {

std::vector<RunTask> PlanRuns(const PresetSpec& preset, std::uint32_t runs,
                              std::uint64_t base_seed) {
  std::vector<RunTask> tasks;
  for (std::size_t c = 0; c < preset.conditions.size(); ++c) {
    for (std::uint32_t r = 1; r <= runs; ++r) {
      tasks.push_back({c, r, ConditionRunSeed(preset, base_seed, preset.conditions[c].name, r)});
    }
  }
  return tasks;
}

bool RunIsComplete(const std::filesystem::path& out, const PresetSpec& preset, const RunTask& task,
                   const vision::GridConfig& grid) {
  const std::filesystem::path file =
      RunFolder(out, preset.conditions[task.condition].name, task.run) / "run.json";
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadFile(file));
    // A run made under another "learned" rule (or before runs recorded it), another first explore
    // move (runs before it was recorded started uniformly), in another world, at
    // another head speed or with other vision settings is run again.
    const nlohmann::json vision =
        j.contains("vision") ? j["vision"] : vision::GridConfigToJson(vision::GridConfig{});
    const controller::ControllerConfig& c = preset.conditions[task.condition].controller;
    const std::string rule(controller::ToString(c.learned_rule));
    const std::string start(controller::ToString(c.explore_start));
    return j.value("status", "") == "complete" && j.value("seed", std::uint64_t{0}) == task.seed &&
           j.value("preset", "") == preset.name &&
           j.value(nlohmann::json::json_pointer("/controller/learned_rule"), std::string()) ==
               rule &&
           j.value(nlohmann::json::json_pointer("/controller/explore_start"),
                   std::string("uniform")) == start &&
           j.value("initial_scenario", "") == preset.initial_scenario &&
           j.value(nlohmann::json::json_pointer("/change/description"), std::string()) ==
               preset.change_description &&
           j.value(nlohmann::json::json_pointer("/controller/speed_rad_per_s"), -1.0) ==
               c.trial.speed_rad_per_s &&
           vision == vision::GridConfigToJson(grid);
  } catch (const std::exception&) {
    return false;
  }
}

TasksOutcome RunTasks(const PresetSpec& preset, const std::vector<RunTask>& tasks,
                      const LinkFactory& make_link, const vision::GridConfig& grid,
                      const std::filesystem::path& out, const StopRequested& stop,
                      const ProgressCallback& progress, const RecoverLink& recover) {
  TasksOutcome outcome;
  std::size_t done = 0;
  for (const RunTask& task : tasks) {
    const ConditionSpec& condition = preset.conditions[task.condition];
    const std::string name = condition.name + " run " + std::to_string(task.run);
    if (stop && stop()) {
      outcome.stopped = true;
      break;
    }
    if (RunIsComplete(out, preset, task, grid)) {
      ++outcome.skipped;
      if (progress) progress(++done, name + " (already done)");
      continue;
    }
    try {
      std::unique_ptr<client::RobotLink> link = make_link();
      Relink relink;
      if (recover) {
        relink = [&](const client::LinkError& e) -> client::RobotLink* {
          if (stop && stop()) return nullptr;
          if (progress) progress(done, name + ": link lost, waiting for naoxcs-server");
          if (!recover(e)) return nullptr;
          link = make_link();
          if (progress) progress(done, name + ": link back, redoing the interrupted trial");
          return link.get();
        };
      }
      ExecuteRun(
          preset, condition, task.run, task.seed, *link, grid, out, stop,
          [&](const controller::TrialRecord& trial) {
            if (progress) progress(done, name + " trial " + std::to_string(trial.trial));
          },
          relink);
      ++outcome.completed;
    } catch (const RunStopped&) {
      outcome.stopped = true;
      outcome.failed.push_back(name + ": interrupted");
      break;
    } catch (const std::exception& e) {
      outcome.failed.push_back(name + ": " + e.what());
    }
    if (progress) progress(++done, name);
  }
  return outcome;
}

}  // namespace naoxcs::experiment
