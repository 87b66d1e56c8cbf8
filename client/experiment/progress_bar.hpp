#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace naoxcs::experiment {

/// A progress bar on a terminal ("[#####.....] 12/50 runs  consistent-paper run 3 trial 7"),
/// redrawn in place at most ten times a second. On std::cerr it is the log's status line
/// (SetLogStatusLine), so log lines written meanwhile scroll above it instead of breaking it up.
/// On anything but a terminal it prints one plain line per finished unit instead, so logs stay
/// readable.
class ProgressBar {
 public:
  /// `out` is usually std::cerr; `unit` names what is counted ("runs").
  ProgressBar(std::ostream& out, std::size_t total, std::string unit, bool terminal);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Shows `done` units finished and what is going on now.
  void Update(std::size_t done, const std::string& detail);
  /// Ends the bar with a newline (also done by the destructor).
  void Finish();

  /// True when stderr is a terminal.
  static bool StderrIsTerminal();

 private:
  void Draw(const std::string& detail);

  std::ostream& out_;
  std::size_t total_;
  std::string unit_;
  bool terminal_;
  bool log_status_;  ///< drawn as the log's status line (a terminal std::cerr)
  std::size_t done_ = 0;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace naoxcs::experiment
