#pragma once

#include <cstddef>
#include <functional>
#include <sstream>
#include <string>
#include <string_view>

namespace naoxcs {

/// Severity of a log line, in increasing order.
enum class LogLevel { kTrace, kDebug, kInfo, kWarn, kError, kOff };

/// Parses "trace", "debug", "info", "warn", "error" or "off"; throws std::invalid_argument
/// otherwise.
LogLevel ParseLogLevel(std::string_view text);
std::string_view ToString(LogLevel level);

/// Sets the process-wide threshold; lines below it are not formatted at all.
void SetLogLevel(LogLevel level);
LogLevel GetLogLevel();
inline bool LogEnabled(LogLevel level) {
  return level >= GetLogLevel() && level != LogLevel::kOff;
}

/// `text` made safe for one log line: control characters (newlines, escape sequences that
/// could rewrite a terminal) and DEL become \xNN, and anything beyond `max_bytes` is cut off
/// with a note of how much was left out. WriteLogLine applies it to every line.
std::string EscapeForLog(std::string_view text, std::size_t max_bytes = 4096);

/// Writes one line to stderr, prefixed with wall time, level and the program name. Thread-safe:
/// each line is written whole.
void WriteLogLine(LogLevel level, std::string_view text);

/// Keeps `line` as the status line at the bottom of a terminal (an experiment's progress bar):
/// it is drawn at once in place of the one before, and every WriteLogLine erases it, writes its
/// log line and draws it again, so log lines scroll above the bar instead of breaking it up. An
/// empty `line` erases the status line. Only for a terminal stderr: it writes "\r" and ESC [K.
void SetLogStatusLine(std::string_view line);
/// Ends the status line where it stands (a newline) and stops redrawing it under log lines.
void KeepLogStatusLine();

/// Hands every log line (formatted, without its newline) to `sink` instead of stderr while the
/// sink answers true; false writes the line to stderr as usual. The terminal console's line
/// editor takes the lines while a line is being typed and draws them above it. The sink is called
/// with the log's lock held (so a sink cleared with nullptr is never called afterwards): it must
/// not log. nullptr removes it.
void SetLogLineSink(std::function<bool(const std::string& line)> sink);

/// Sets the name shown in every log line (defaults to "naoxcs").
void SetLogProgramName(std::string_view name);

}  // namespace naoxcs

// Stream-style logging: NAOXCS_LOG(kInfo, "matched " << n << " readers").
#define NAOXCS_LOG(level, expr)                                                    \
  do {                                                                             \
    if (::naoxcs::LogEnabled(::naoxcs::LogLevel::level)) {                         \
      std::ostringstream naoxcs_log_stream_;                                       \
      naoxcs_log_stream_ << expr;                                                  \
      ::naoxcs::WriteLogLine(::naoxcs::LogLevel::level, naoxcs_log_stream_.str()); \
    }                                                                              \
  } while (false)
