#pragma once

#include <string>
#include <vector>

#include "client/controller/trial_record.hpp"

namespace naoxcs::experiment {

/// A trial as a run's trials.csv holds it: the controller's record plus where it lies relative
/// to the environment change.
struct TrialRow {
  controller::TrialRecord record;
  std::uint32_t trials_since_change = 0;  ///< 0 before the change, 1 for the first trial after it
};

/// The header and rows of trials.csv.
std::string TrialsCsv(const std::vector<TrialRow>& rows);
/// The header and rows of steps.csv.
std::string StepsCsv(const std::vector<controller::StepRecord>& steps);

/// Parses a trials.csv written by TrialsCsv(); throws std::runtime_error naming `source` and the
/// line for anything else (a wrong header, a short row, a bad number).
std::vector<TrialRow> ParseTrialsCsv(const std::string& text, const std::string& source);

}  // namespace naoxcs::experiment
