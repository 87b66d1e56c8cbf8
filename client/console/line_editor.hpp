#pragma once

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "client/console/terminal_completion.hpp"

struct editline;
struct history;

namespace naoxcs::console {

/// The terminal's line editor, on libedit (BSD licence) through its native API (histedit.h):
/// emacs-style editing, in-memory history kept in a file between sessions, TAB completion, and a
/// status line just above the prompt that is refreshed while the operator is idle. While a line
/// is being typed, log lines (common/log.hpp) are drawn above the status line, and the prompt and
/// the half-typed line below them again, instead of landing inside that line.
///
/// The native API rather than libedit's readline emulation because it lets the editor read its
/// keys through a function of ours (EL_GETCFN): that function waits on stdin with poll() and a
/// deadline, so the idle refresh happens inside the editor's own read: that function rewrites the
/// status and has the editor redraw the prompt and the line (EL_REFRESH) before it waits on; no
/// key is made up for it, and no second thread ever writes to the terminal while a line is being
/// typed. Only for a terminal:
/// TerminalConsole reads a pipe line by line.
class LineEditor {
 public:
  struct Hooks {
    /// What TAB does with the line up to the cursor.
    std::function<Completion(const std::string& before)> complete;
    /// The status line's text (one line; cut to the terminal's width when shown).
    std::function<std::string()> status;
    /// True once ReadLine() should give up and return nullopt (polled about every 100 ms).
    std::function<bool()> stopped;
  };

  /// `history_file` empty: history only for this session. A file that cannot be read or
  /// written is not an error.
  LineEditor(std::string prompt, std::filesystem::path history_file, Hooks hooks,
             std::chrono::milliseconds status_period = std::chrono::milliseconds(500));
  ~LineEditor();
  LineEditor(const LineEditor&) = delete;
  LineEditor& operator=(const LineEditor&) = delete;

  /// Shows the status line and the prompt and reads one line (without its newline); nullopt at
  /// end of input (Ctrl-D on an empty line) or once `stopped` says so. A line that is not blank
  /// goes into the history.
  std::optional<std::string> ReadLine();

  /// Where the history is kept: $NAOXCS_CONSOLE_HISTORY when set (empty: nowhere), else
  /// $XDG_STATE_HOME/naoxcs_console_history, else ~/.naoxcs_console_history; empty without HOME.
  static std::filesystem::path DefaultHistoryFile();

 private:
  static int ReadKey(editline* el, wchar_t* key);
  static unsigned char CompleteKey(editline* el, int key);
  static unsigned char StatusKey(editline* el, int key);
  static unsigned char ClearKey(editline* el, int key);
  // The log's sink: takes `line` while a line is being read, and wakes the read function.
  bool TakeLogLine(const std::string& line);
  // Draws the log lines taken above the status line and the prompt; not while the line wraps
  // (they wait for the end of the line then).
  void ShowLogLines();
  // The log lines taken and not yet shown; clears them.
  std::vector<std::string> PendingLogLines();
  // Rewrites the status line above the prompt and redraws the prompt and the line under it; not
  // while the line wraps.
  void RefreshStatus();
  // True while the line being typed is longer than the terminal's width: the row above the
  // prompt is then not the status row.
  bool LineWraps();
  // Rewrites the rows above the prompt (`log_lines`, then the status line) and has the editor
  // redraw the prompt and the line under them.
  void RedrawAbovePrompt(const std::vector<std::string>& log_lines);
  static char* Prompt(editline* el);
  static LineEditor& Of(editline* el);
  // The status line, cut to the terminal's width, ending in "\r\n".
  std::string StatusText();
  int Columns();
  bool Stopped() const { return hooks_.stopped && hooks_.stopped(); }

  std::string prompt_;
  std::filesystem::path history_file_;
  Hooks hooks_;
  std::chrono::milliseconds status_period_;
  std::FILE* out_ = stdout;
  editline* el_ = nullptr;
  history* history_ = nullptr;
  std::string shown_status_;
  std::chrono::steady_clock::time_point next_status_{};
  int wake_[2] = {-1, -1};  // a pipe: a log line came while ReadKey waits
  std::mutex log_mutex_;
  bool reading_ = false;  // within ReadLine: log lines are drawn above the line
  std::vector<std::string> log_lines_;
};

}  // namespace naoxcs::console
