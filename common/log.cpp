#include "common/log.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>

namespace naoxcs {
namespace {

std::atomic<LogLevel> g_level{LogLevel::kInfo};
std::mutex g_mutex;
std::string& ProgramName() {
  static std::string name = "naoxcs";
  return name;
}
std::string& StatusLine() {
  static std::string line;
  return line;
}
std::function<bool(const std::string&)>& LineSink() {
  static std::function<bool(const std::string&)> sink;
  return sink;
}
// Returns the cursor to the start of the terminal line and erases it.
constexpr const char* kEraseLine = "\r\033[K";

}  // namespace

LogLevel ParseLogLevel(std::string_view text) {
  if (text == "trace") return LogLevel::kTrace;
  if (text == "debug") return LogLevel::kDebug;
  if (text == "info") return LogLevel::kInfo;
  if (text == "warn" || text == "warning") return LogLevel::kWarn;
  if (text == "error") return LogLevel::kError;
  if (text == "off") return LogLevel::kOff;
  throw std::invalid_argument("unknown log level '" + std::string(text) +
                              "' (expected trace, debug, info, warn, error or off)");
}

std::string_view ToString(LogLevel level) {
  switch (level) {
    case LogLevel::kTrace:
      return "trace";
    case LogLevel::kDebug:
      return "debug";
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarn:
      return "warn";
    case LogLevel::kError:
      return "error";
    case LogLevel::kOff:
      return "off";
  }
  return "?";
}

void SetLogLevel(LogLevel level) {
  g_level.store(level);
}
LogLevel GetLogLevel() {
  return g_level.load();
}

void SetLogProgramName(std::string_view name) {
  std::lock_guard lock(g_mutex);
  ProgramName() = std::string(name);
}

std::string EscapeForLog(std::string_view text, std::size_t max_bytes) {
  std::string out;
  const std::size_t kept = std::min(text.size(), max_bytes);
  out.reserve(kept);
  for (std::size_t i = 0; i < kept; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (kept < text.size()) {
    out += "... (" + std::to_string(text.size() - kept) + " more bytes)";
  }
  return out;
}

void WriteLogLine(LogLevel level, std::string_view raw) {
  const std::string text = EscapeForLog(raw);
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  localtime_r(&seconds, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%H:%M:%S", &tm);
  std::lock_guard lock(g_mutex);
  char head[96];
  std::snprintf(head, sizeof head, "%s.%03d [", stamp, static_cast<int>(millis));
  const std::string line =
      std::string(head) + ProgramName() + "] " + std::string(ToString(level)) + ": " + text;
  if (const auto& sink = LineSink(); sink && sink(line)) return;
  const std::string& status = StatusLine();
  if (!status.empty()) std::fputs(kEraseLine, stderr);
  std::fprintf(stderr, "%s\n", line.c_str());
  if (!status.empty()) {
    std::fputs(status.c_str(), stderr);
    std::fflush(stderr);
  }
}

void SetLogLineSink(std::function<bool(const std::string& line)> sink) {
  std::lock_guard lock(g_mutex);
  LineSink() = std::move(sink);
}

void SetLogStatusLine(std::string_view line) {
  std::lock_guard lock(g_mutex);
  std::string& status = StatusLine();
  if (!status.empty() || !line.empty()) std::fputs(kEraseLine, stderr);
  status = EscapeForLog(line);
  std::fputs(status.c_str(), stderr);
  std::fflush(stderr);
}

void KeepLogStatusLine() {
  std::lock_guard lock(g_mutex);
  std::string& status = StatusLine();
  if (status.empty()) return;
  std::fputs("\n", stderr);
  std::fflush(stderr);
  status.clear();
}

}  // namespace naoxcs
