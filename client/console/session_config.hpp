#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace naoxcs::console {

/// An inclusive range of head angles, radians.
struct AngleRange {
  double min_rad = 0.0;
  double max_rad = 0.0;
  bool Contains(double rad) const { return rad >= min_rad && rad <= max_rad; }
};

/// Settings of a console session. Defaults suit the paper's task on a NAO.
struct SessionConfig {
  /// Manual head moves must stay inside these (the learning task's boundary, which is inside the
  /// NAO's joint range, common/nao_head.hpp).
  AngleRange manual_yaw{-0.5, 0.5};
  AngleRange manual_pitch{-0.5, 0.5};
  double manual_step_rad = 0.1;          ///< one manual step, as one learning step
  double manual_speed_rad_per_s = 0.05;  ///< the paper's head speed
  /// How long a head command, an environment change or a halt may take to be answered.
  std::chrono::milliseconds command_timeout{10000};
  std::chrono::milliseconds change_timeout{5000};
  std::chrono::milliseconds halt_timeout{2000};
  /// A pause between learning steps, so a person can follow a fast simulated run (0: none).
  std::chrono::milliseconds step_delay{0};
  /// Frames older than this, while frames are expected, raise the "frames stopped" warning.
  std::chrono::milliseconds frame_stall{2000};
  /// Where population files are saved and loaded; a request names only a file in it.
  std::filesystem::path population_dir = "populations";
  /// The camera's field of view, to turn a click on the image into a direction for the target
  /// (the NAO's top camera: 60.97 x 47.64 degrees).
  double horizontal_fov_rad = 1.0641;
  double vertical_fov_rad = 0.8315;
  /// Scenario names the page offers (the sim's); empty when the backend has none to offer.
  std::vector<std::string> scenarios;
  /// The fewest steps a trial needs in each named scenario (its solution's length: trials start
  /// at (0, 0)), drawn as the steps plot's reference line while the world is that scenario.
  std::map<std::string, std::uint32_t> optimal_steps;
  /// Trials kept for the plots; older ones are dropped from memory (not from
  /// the trial log).
  std::size_t max_trials_kept = 10000;
  /// The plots' history (GET /api/plot): the newest `plot_recent_trials` trials in full, every
  /// older one folded into at most `plot_buckets` buckets (see PlotHistory).
  std::size_t plot_recent_trials = 1000;
  std::size_t plot_buckets = 200;
  /// Where every finished trial of the session is written as CSV (GET /api/trials.csv); empty: a
  /// file in the temporary directory, removed when the session ends. Replaced at the start.
  std::filesystem::path trial_log;

  /// Throws std::invalid_argument naming every bad field with its value and valid range (a
  /// common/config_checker.hpp report). Called by Session's constructor and the console command.
  void Validate() const;
};

}  // namespace naoxcs::console
