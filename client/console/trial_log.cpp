#include "client/console/trial_log.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <charconv>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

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

nlohmann::json TrialLog::ParseCsv(const std::string& csv, std::uint32_t since) {
  nlohmann::json trials = nlohmann::json::array();
  std::size_t at = csv.find('\n');  // after the header
  std::size_t next_line = 2;        // the line the next row starts on
  while (at != std::string::npos && at + 1 < csv.size()) {
    ++at;
    const std::size_t line = next_line++;
    // The fields of one row (RFC 4180: a quoted field may hold commas, quotes and line breaks).
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (; at < csv.size(); ++at) {
      const char c = csv[at];
      if (quoted) {
        if (c == '"' && at + 1 < csv.size() && csv[at + 1] == '"') {
          fields.back() += '"';
          ++at;
        } else if (c == '"') {
          quoted = false;
        } else {
          if (c == '\n') ++next_line;
          fields.back() += c;
        }
      } else if (c == '"') {
        quoted = true;
      } else if (c == ',') {
        fields.emplace_back();
      } else if (c == '\n') {
        break;
      } else {
        fields.back() += c;
      }
    }
    const auto bad = [&](const std::string& why) {
      return std::runtime_error("trial log line " + std::to_string(line) + ": " + why);
    };
    if (quoted) throw bad("a quoted field is not closed");
    if (fields.size() != 9) throw bad(std::to_string(fields.size()) + " fields, not 9");
    const auto integer = [&](const std::string& text) {
      std::uint64_t value = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (ec != std::errc() || end != text.data() + text.size()) throw bad("'" + text + "'");
      return value;
    };
    const auto number = [&](const std::string& text) {
      std::size_t used = 0;
      double value = 0;
      try {
        value = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (text.empty() || used != text.size()) throw bad("'" + text + "'");
      return value;
    };
    const std::uint64_t trial = integer(fields[0]);
    if (trial <= since) continue;
    trials.push_back({{"trial", trial},
                      {"exploit", integer(fields[1]) != 0},
                      {"reached_goal", integer(fields[2]) != 0},
                      {"steps", integer(fields[3])},
                      {"payoff", number(fields[4])},
                      {"macro_population", integer(fields[5])},
                      {"micro_population", integer(fields[6])},
                      {"robot_seconds", number(fields[7])},
                      {"framework_state", fields[8]}});
  }
  return trials;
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
