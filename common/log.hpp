#pragma once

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

/// Writes one line to stderr, prefixed with wall time, level and the program name. Thread-safe:
/// each line is written whole.
void WriteLogLine(LogLevel level, std::string_view text);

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
