#include "common/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace naoxcs {
namespace {

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("naoxcs-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(AtomicFileTest, WritesAndReplacesWholeFilesCreatingFolders) {
  const auto dir = TempDir("atomic");
  const auto file = dir / "a" / "b.txt";
  WriteFileAtomically(file, "first");
  EXPECT_EQ(ReadFile(file), "first");
  WriteFileAtomically(file, "second, longer");
  EXPECT_EQ(ReadFile(file), "second, longer");
  // No temporary file is left behind.
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "a")) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFileTest, FailureLeavesTheOldFileAndNamesThePath) {
  const auto dir = TempDir("atomic-fail");
  const auto file = dir / "keep.txt";
  WriteFileAtomically(file, "precious");
  // A folder where the file should go cannot be replaced by a file.
  std::filesystem::create_directories(dir / "blocked");
  try {
    WriteFileAtomically(dir / "blocked", "x");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("blocked"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadFile(file), "precious");
  EXPECT_THROW(ReadFile(dir / "missing.txt"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace naoxcs
