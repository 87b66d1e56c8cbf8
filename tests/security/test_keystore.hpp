#pragma once

#include <filesystem>
#include <string>

namespace naoxcs::testing {

/// A keystore made by scripts/make-keystore.sh in a fresh temporary folder, removed again by the
/// destructor. Throws when the script fails (its output is in the message).
class TestKeystore {
 public:
  TestKeystore();
  ~TestKeystore();
  TestKeystore(const TestKeystore&) = delete;
  TestKeystore& operator=(const TestKeystore&) = delete;

  /// The keystore folder.
  const std::filesystem::path& dir() const { return dir_; }

  /// A copy of the keystore in a sibling folder called `name`, for tampering with.
  std::filesystem::path Copy(const std::string& name) const;

 private:
  std::filesystem::path root_;
  std::filesystem::path dir_;
};

}  // namespace naoxcs::testing
