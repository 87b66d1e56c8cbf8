#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace naoxcs::sim::testing {

// A directory of its own under the system's temporary directory, removed with everything in it.
class TempDirectory {
 public:
  explicit TempDirectory(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() /
              ("naoxcs-" + tag + "-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;
  ~TempDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace naoxcs::sim::testing
