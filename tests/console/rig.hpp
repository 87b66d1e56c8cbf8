#pragma once

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "client/console/frame_monitor.hpp"
#include "client/console/session.hpp"
#include "client/console/supervised_link.hpp"
#include "tests/console/fake_robot.hpp"

namespace naoxcs::console::testing {

/// A fake robot, its supervised link, a fake learner on it, and a session over them, with a
/// population directory of its own.
struct Rig {
  explicit Rig(SessionConfig config = {}) : link(robot), learner(link), frames(link) {
    dir = std::filesystem::temp_directory_path() /
          ("naoxcs-console-test-" + std::to_string(::getpid()) + "-" + std::to_string(++count()));
    std::filesystem::remove_all(dir);
    config.population_dir = dir;
    config.scenarios = {"two-left", "three-right"};
    session = std::make_unique<Session>(learner, link, frames, config);
  }
  ~Rig() {
    session.reset();
    frames.Stop();
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  static int& count() {
    static int n = 0;
    return n;
  }

  FakeRobotLink robot;
  SupervisedLink link;
  FakeLearner learner;
  FrameMonitor frames;
  std::filesystem::path dir;
  std::unique_ptr<Session> session;
};

}  // namespace naoxcs::console::testing
