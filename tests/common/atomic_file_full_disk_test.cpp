// WriteFileAtomically on a full disk: a 64 KiB tmpfs (root only; skipped with a message
// otherwise) that cannot hold the new file.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "common/atomic_file.hpp"

namespace naoxcs {
namespace {

class SmallDisk {
 public:
  SmallDisk() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "naoxcs-full-disk-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) return;
    dir_ = pattern;
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=64k") == 0) {
      mounted_ = true;
    } else {
      why_ = std::strerror(errno);
    }
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
    if (!dir_.empty()) ::rmdir(dir_.c_str());
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
  std::string why_ = "no temporary folder";
};

TEST(AtomicFileFullDiskTest, FullDiskLeavesTheOldFileAndNoPartialOne) {
  SmallDisk disk;
  if (!disk.mounted()) GTEST_SKIP() << "SKIPPED, NOT RUN: cannot mount a tmpfs: " << disk.why();
  const auto path = disk.dir() / "plot.png";
  WriteFileAtomically(path, "old plot");
  const std::string big(1 << 20, 'x');  // 1 MiB on a 64 KiB disk
  try {
    WriteFileAtomically(path, big);
    FAIL() << "a 1 MiB file was written to a 64 KiB disk";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(disk.dir().string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadFile(path), "old plot");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(disk.dir())) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "plot.png") << "left behind: " << entry.path();
  }
  EXPECT_EQ(files, 1);
}

}  // namespace
}  // namespace naoxcs
