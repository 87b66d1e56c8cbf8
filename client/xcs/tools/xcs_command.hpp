#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common/cli.hpp"

namespace naoxcs::xcs {

/// Everything the naoxcs-xcs command line sets.
struct CommandOptions {
  cli::CommonOptions common;
  std::string command;              ///< "mux", "maze" or "print".
  int bits = 11;                    ///< mux: input length.
  std::string map;                  ///< maze: map file.
  int cell_bits = 0;                ///< maze: 2, 3 or 0 (chosen from the map).
  long long problems = 10000;       ///< Explore problems (each followed by an exploit problem).
  unsigned long long seed = 1;      ///< Seed of the XCS generator and (derived) of the problem.
  std::string preset;               ///< Preset name; empty: butz-wilson sized for the problem.
  std::vector<std::string> set;     ///< key=value overrides.
  std::string csv;                  ///< Learning-curve CSV path.
  std::string summary_json;         ///< Summary JSON path.
  std::string save;                 ///< Population file to write at the end.
  std::string load;                 ///< Population file to start from.
  int window = 50;                  ///< Exploit problems per curve point.
  int max_steps = 50;               ///< maze: step limit per problem.
  std::string explore = "random";   ///< random or semi-uniform.
  std::string exploit;              ///< frozen, update or learn; empty: frozen for mux, update
                                    ///< for maze.
  std::string step_limit = "drop";  ///< maze: drop, terminal or carry (LearningCurveOptions).
  double progress_seconds = 2.0;    ///< Seconds between progress lines (0: none).
  std::string population;           ///< print: population file.
  std::string sort = "fitness";     ///< print: sort key.
  bool ascending = false;           ///< print: smallest first.
  std::size_t limit = 0;            ///< print: rows to show (0 = all).
  int action_bits = 0;              ///< print: binary action digits (0 = decimal).
  std::vector<std::string> curves;  ///< aggregate: learning-curve CSV files of several seeds.
  std::string output;               ///< aggregate: output CSV file.
};

/// Declares the subcommands and flags on `app`.
void AddCommandOptions(CLI::App& app, CommandOptions& options);

/// Runs the parsed command; returns the process exit code.
int RunCommand(const CommandOptions& options);

}  // namespace naoxcs::xcs
