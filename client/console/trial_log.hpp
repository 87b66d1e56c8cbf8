#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "common/messages.hpp"

namespace naoxcs::console {

/// Every finished trial of a console session, as CSV with a header, appended to a file as the
/// trials end (the plots keep only the newest; this keeps them all without holding them in
/// memory). GET /api/trials.csv serves it.
class TrialLog {
 public:
  /// The CSV's header line (without the newline), one column per LearningProgress field the
  /// console shows.
  static constexpr const char* kHeader =
      "trial,exploit,reached_goal,steps,payoff,macro_population,micro_population,robot_seconds,"
      "framework_state";

  /// Writes the header to `path`, replacing what it held. An empty path uses a fresh file in the
  /// temporary directory, removed when the log goes. Throws std::runtime_error naming the file
  /// when it cannot be written.
  explicit TrialLog(const std::filesystem::path& path);
  ~TrialLog();
  TrialLog(const TrialLog&) = delete;
  TrialLog& operator=(const TrialLog&) = delete;

  /// Appends one trial's row.
  void Append(const msg::LearningProgress& trial);

  /// The whole CSV: the header and a row per trial appended, oldest first.
  std::string Csv();

  /// Trials appended so far.
  std::uint64_t rows() const;

  const std::filesystem::path& path() const { return path_; }

  /// One trial as a CSV row (without the newline).
  static std::string Row(const msg::LearningProgress& trial);

  /// The trials of `csv` (what Csv() gives) after trial `since`, oldest first, each an object
  /// with the fields of the header as GET /api/trials has them (exploit and reached_goal as
  /// booleans). Throws std::runtime_error naming the line of a row it cannot read.
  static nlohmann::json ParseCsv(const std::string& csv, std::uint32_t since = 0);

 private:
  std::filesystem::path path_;
  bool temporary_ = false;
  mutable std::mutex mutex_;
  std::ofstream out_;
  std::uint64_t rows_ = 0;
};

}  // namespace naoxcs::console
