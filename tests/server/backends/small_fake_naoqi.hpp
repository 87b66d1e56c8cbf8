#pragma once

#include "server/fake_naoqi/fake_naoqi_driver.hpp"
#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::server {

/// The stand-in driver on this test process's own domain, at a small image size (32x24);
/// everything else as naoqi_driver2 behaves.
inline FakeNaoqiOptions SmallFakeNaoqi() {
  FakeNaoqiOptions options;
  options.domain = naoxcs::testing::IsolateDdsByDomain();
  options.width = 32;
  options.height = 24;
  return options;
}

}  // namespace naoxcs::server
