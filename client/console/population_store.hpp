#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "client/console/learner.hpp"

namespace naoxcs::console {

/// The population directory: which names a request may use, the files in it, and saving into
/// it atomically. Errors are CommandErrors with the HTTP status that says why.
class PopulationStore {
 public:
  explicit PopulationStore(std::filesystem::path directory) : directory_(std::move(directory)) {}

  /// The file `name` stands for: a plain file name (1-100 letters, digits, '.', '_' or '-', not
  /// starting with '.' or '-'), nothing a shell or a URL would mangle. Throws CommandError(400).
  std::filesystem::path PathFor(const std::string& name) const;

  /// Writes `content` to `path` through WriteFileAtomically (flushed to disk, then renamed over
  /// it), so a failed save never leaves half a file. Throws CommandError 409 when `path` exists
  /// and `overwrite` is false, 500 on a failed write.
  void Save(const std::filesystem::path& path, bool overwrite, std::string_view content) const;

  /// Throws CommandError(404) when `path` is no regular file of the directory.
  void CheckExists(const std::filesystem::path& path) const;

  /// The learner's population as the text a save writes; a failure is CommandError(500).
  static std::string Serialize(const Learner& learner);

  /// Replaces the learner's population by the one in `path` (checked with CheckExists first). A
  /// file that does not load is CommandError(422), and the learner keeps its current population.
  static void LoadInto(Learner& learner, const std::filesystem::path& path);

  /// A save's or load's answer: {ok, file, classifiers}.
  static nlohmann::json Answer(const std::filesystem::path& path, std::size_t classifiers);

  /// {directory, files: [{name, bytes}]}, sorted by name, hidden files left out.
  nlohmann::json Files() const;

  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path directory_;
};

}  // namespace naoxcs::console
