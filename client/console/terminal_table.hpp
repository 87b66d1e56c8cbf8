#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace naoxcs::console {

/// Rows of text under a header, printed in aligned columns: numbers (a column marked `right`)
/// right-aligned, text left-aligned, two spaces between columns, no trailing blanks.
class TextTable {
 public:
  struct Column {
    std::string header;
    bool right = false;
  };
  explicit TextTable(std::vector<Column> columns) : columns_(std::move(columns)) {}

  /// Adds a row; a row with fewer cells than columns is padded with empty cells.
  void AddRow(std::vector<std::string> cells);
  std::size_t rows() const { return rows_.size(); }

  /// The header, a rule of dashes under it and every row, each line ending in '\n'.
  std::string Render() const;

 private:
  std::vector<Column> columns_;
  std::vector<std::vector<std::string>> rows_;
};

/// `value` with exactly `decimals` digits after the point ("0.125" → "0.13" for 2; -0.0 prints
/// as 0).
std::string Fixed(double value, int decimals);

/// A JSON scalar as the terminal shows it: text without quotes, a number in its integer form or
/// with at most three decimals (trailing zeros dropped), true/false, "-" for null.
std::string ScalarText(const nlohmann::json& value);

/// How old a frame is: "40 ms", "3.2 s", or "none" for null.
std::string AgeText(const nlohmann::json& age_ms);

/// GET /api/state as key/value rows: run, trial, steps, mode and strategy, learning rates,
/// framework state, goal memory, last step (bits, action, reward), head pose, frame (seq, age,
/// fps), population size, world, server, environment, warnings.
std::string FormatState(const nlohmann::json& state);

/// The trials of GET /api/trials as columns (trial, kind, goal, steps, payoff, population, robot
/// seconds, framework). `hidden` of the asked-for trials were left out (shown in a footer).
std::string FormatTrials(const nlohmann::json& trials, std::size_t hidden);

/// GET /api/population as columns: id, condition, action, prediction (1 decimal), error (2),
/// fitness (3), experience, numerosity, M/A set; a footer says how many matched and were shown.
std::string FormatPopulation(const nlohmann::json& population);

/// GET /api/population/files as columns.
std::string FormatFiles(const nlohmann::json& files);

/// A command's answer on one line: `key value` pairs (nested objects as `outer.inner`), floats
/// at three decimals at most.
std::string FormatResult(const nlohmann::json& result);

/// The live status line: run state, trial number and kind, steps in the trial and in all, mode,
/// framework state, frame age and, when the robot is not connected, the server's state.
std::string FormatStatus(const nlohmann::json& state);

}  // namespace naoxcs::console
