#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "client/console/api_json.hpp"
#include "client/console/learner.hpp"
#include "client/console/plot_history.hpp"
#include "client/console/session_config.hpp"

namespace naoxcs::console {

/// What the viewers see of a session's learner, refreshed after every step so a viewer never
/// waits for the robot. The session guards it with its lock.
struct SessionSnapshot {
  std::optional<StepReport> last_step;
  std::uint64_t steps_total = 0;
  std::deque<msg::LearningProgress> trials;  ///< the newest, at most max_trials_kept
  /// The plots' bounded history: the newest trials in full, older ones in buckets.
  PlotHistory plot{SessionConfig{}.plot_recent_trials, SessionConfig{}.plot_buckets};
  RunMode mode = RunMode::kPaper;
  controller::ExploreStrategy strategy = controller::ExploreStrategy::kConsistent;
  controller::LearningRates rates;
  FrameworkView framework;
  std::vector<ClassifierRow> population;
  std::chrono::steady_clock::time_point population_at;  ///< when `population` was read
  std::string last_error;
  /// The run paused itself because the robot asks for the environment change (paper mode): it
  /// waits for the operator instead of exploiting on until the change comes.
  bool paused_for_change = false;
  EnvironmentJson environment;  ///< its scenarios are filled in when shown
  std::string last_saved;
  std::string last_loaded;
  /// The plots' vertical lines, the newest kMaxMarkers.
  std::deque<PlotMarkerJson> markers;
  /// An applied change other than a scenario (a moved target, a turned body) made the world
  /// differ from its named scenario, whose optimum then no longer holds.
  bool world_altered = false;

  static constexpr std::size_t kMaxMarkers = 100;

  /// Adds a marker after the last finished trial.
  void Mark(std::string kind, std::string text);

  /// Counts a step the learner made, keeping its trial (in `trials` and `plot`) when it ended
  /// one.
  void RecordStep(StepReport report, std::size_t max_trials_kept);

  /// The learner's part of the state (see docs/console.md): mode, strategy, rates, steps, trial,
  /// framework, population, environment, limits and last error.
  nlohmann::json ToJson(const SessionConfig& config) const;

  /// Trials finished after trial number `since`, oldest first.
  nlohmann::json Trials(std::uint32_t since) const;
};

}  // namespace naoxcs::console
