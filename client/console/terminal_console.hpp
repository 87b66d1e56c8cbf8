#pragma once

#include <atomic>
#include <istream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "client/console/session.hpp"

namespace naoxcs::console {

/// The console's commands on a terminal: one command a line, the same names and arguments as the
/// HTTP API (`mode explore`, `rates beta_p=0.8`, `change scenario two-left`). Answers are made for
/// reading: `state` as key/value rows, `trials` (the last 20, `trials N`, `trials --all`,
/// `since=K`) and `population` (the first 30, `limit=N`, `--all`) as aligned columns, a command's
/// answer on one `ok key=value ...` line, a failure as `error: <message>`. With JSON output (the
/// client's --json, or `--json` on a line) every answer is the HTTP API's JSON on one line and a
/// failure its `{"error", "status"}`.
class TerminalConsole {
 public:
  static constexpr std::size_t kDefaultTrials = 20;
  static constexpr int kDefaultClassifiers = 30;

  explicit TerminalConsole(Session& session, bool json = false) : session_(session), json_(json) {}

  /// Reads commands from `in` line by line (a pipe or a file) until end of input or `quit`;
  /// returns the number of commands that failed.
  int Run(std::istream& in, std::ostream& out);

  /// The same on a terminal (stdin and stdout), through the line editor: a prompt with history,
  /// TAB completion of command names and arguments, and a live status line above the prompt.
  /// Returns at end of input, `quit`, or soon after Stop().
  int RunEditor(std::ostream& out);

  /// Makes RunEditor() return once the command in progress (if any) is answered; any thread.
  void Stop() { stop_ = true; }

  /// Carries out one line; returns false when the line asked to quit. Writes the answer to `out`.
  bool HandleLine(const std::string& line, std::ostream& out, bool* failed = nullptr);

  /// Splits a line into a command name and its JSON arguments: `key=value` pairs, and positional
  /// values for the command's usual arguments. Throws CommandError(400) on a malformed line.
  static std::pair<std::string, nlohmann::json> Parse(const std::string& line);

 private:
  // A query's answer: the API's JSON, or the table made from it.
  std::string Answer(const std::string& name, nlohmann::json& args, bool as_json, bool all);

  Session& session_;
  const bool json_;
  std::atomic<bool> stop_{false};
};

}  // namespace naoxcs::console
