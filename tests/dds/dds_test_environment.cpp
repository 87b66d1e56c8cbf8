#include "tests/dds/dds_test_environment.hpp"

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

}  // namespace naoxcs::testing
