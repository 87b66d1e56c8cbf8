#include "tests/dds/dds_test_environment.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace naoxcs::testing {

const std::string& IsolateDds() {
  static const std::string tag = [] {
    const std::string uri =
        std::string("file://") + NAOXCS_SOURCE_DIR + "/config/cyclonedds-loopback.xml";
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    std::string value = "naoxcs-test-" + std::to_string(::getpid()) + "-" + std::to_string(now);
    if (::setenv("CYCLONEDDS_URI", uri.c_str(), 1) != 0 ||
        ::setenv("NAOXCS_DDS_TAG", value.c_str(), 1) != 0) {
      throw std::runtime_error("cannot set the DDS test environment");
    }
    return value;
  }();
  return tag;
}

std::uint32_t IsolateDdsByDomain() {
  static const std::uint32_t domain = [] {
    const std::string uri =
        std::string("file://") + NAOXCS_SOURCE_DIR + "/tests/dds/cyclonedds-loopback-untagged.xml";
    if (::setenv("CYCLONEDDS_URI", uri.c_str(), 1) != 0 || ::unsetenv("NAOXCS_DDS_TAG") != 0) {
      throw std::runtime_error("cannot set the DDS test environment");
    }
    const char* tmp = std::getenv("TMPDIR");
    const std::string dir = tmp != nullptr && *tmp != '\0' ? tmp : "/tmp";
    for (std::uint32_t id = 100; id < 230; ++id) {
      const std::string path = dir + "/naoxcs-test-domain-" + std::to_string(id) + ".lock";
      const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      // The descriptor stays open (and the lock held) for the life of the process.
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return id;
      ::close(fd);
    }
    throw std::runtime_error("no free DDS test domain in [100, 230)");
  }();
  return domain;
}

}  // namespace naoxcs::testing
