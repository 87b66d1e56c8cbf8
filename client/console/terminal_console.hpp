#pragma once

#include <istream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "client/console/session.hpp"

namespace naoxcs::console {

/// The console's commands on a terminal: one command a line, the same names and arguments as the
/// HTTP API (`mode explore`, `rates beta_p=0.8`, `change scenario two-left`), each answered with
/// one line of JSON, or `error <status>: <message>`.
class TerminalConsole {
 public:
  explicit TerminalConsole(Session& session) : session_(session) {}

  /// Reads commands from `in` until end of input or `quit`; returns the number of commands that
  /// failed.
  int Run(std::istream& in, std::ostream& out);

  /// Carries out one line; returns false when the line asked to quit. Writes the answer to `out`.
  bool HandleLine(const std::string& line, std::ostream& out, bool* failed = nullptr);

  /// Splits a line into a command name and its JSON arguments: `key=value` pairs, and positional
  /// values for the command's usual arguments. Throws CommandError(400) on a malformed line.
  static std::pair<std::string, nlohmann::json> Parse(const std::string& line);

 private:
  Session& session_;
};

}  // namespace naoxcs::console
