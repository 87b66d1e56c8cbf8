#include "client/console/trial_log.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <charconv>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace naoxcs::console {

namespace {

std::filesystem::path TemporaryPath() {
  static std::atomic<unsigned> count{0};
  return std::filesystem::temp_directory_path() /
         ("naoxcs-console-trials-" + std::to_string(::getpid()) + "-" + std::to_string(++count) +
          ".csv");
}

// Quotes a text field that holds a comma, a quote or a line break (RFC 4180).
std::string CsvText(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

// The shortest text that reads back as the same double.
std::string Number(double x) {
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return std::string(buffer.data(), end);
}

}  // namespace

TrialLog::TrialLog(const std::filesystem::path& path)
    : path_(path.empty() ? TemporaryPath() : path), temporary_(path.empty()) {
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write the console's trial log " + path_.string());
  out_ << kHeader << '\n';
  out_.flush();
}

TrialLog::~TrialLog() {
  out_.close();
  if (temporary_) {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
}

std::string TrialLog::Row(const msg::LearningProgress& t) {
  std::ostringstream row;
  row << t.trial << ',' << (t.exploit ? 1 : 0) << ',' << (t.reached_goal ? 1 : 0) << ',' << t.steps
      << ',' << Number(t.payoff) << ',' << t.macro_population << ',' << t.micro_population << ','
      << Number(t.robot_seconds) << ',' << CsvText(t.framework_state);
  return row.str();
}

void TrialLog::Append(const msg::LearningProgress& trial) {
  const std::string row = Row(trial);
  std::lock_guard lock(mutex_);
  out_ << row << '\n';
  ++rows_;
}

std::string TrialLog::Csv() {
  std::lock_guard lock(mutex_);
  out_.flush();
  if (!out_) throw std::runtime_error("the console's trial log " + path_.string() + " failed");
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read the console's trial log " + path_.string());
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::uint64_t TrialLog::rows() const {
  std::lock_guard lock(mutex_);
  return rows_;
}

}  // namespace naoxcs::console
