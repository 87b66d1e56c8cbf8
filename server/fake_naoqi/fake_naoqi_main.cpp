// naoxcs-fake-naoqi: a simulated NAO behind naoqi_driver2's ROS 2 topics, for running
// `naoxcs-server --backend naoqi-ros2` without a robot. The head and camera are naoxcs's simulator;
// everything on the wire is what naoqi_driver2 publishes and subscribes.
#include <signal.h>

#include <atomic>
#include <condition_variable>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <thread>

#include "common/cli.hpp"
#include "common/log.hpp"
#include "common/shutdown_signal.hpp"
#include "server/fake_naoqi/fake_naoqi_driver.hpp"
#include "sim/scenario_file.hpp"
#include "sim/simulated_robot.hpp"

namespace {

// SIGUSR1 stands for the person at the robot rearranging the scene: blocked here, before any
// thread exists, so that only ChangeOnSignal's sigtimedwait() receives it.
sigset_t BlockChangeSignal() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGUSR1);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  return set;
}

// Applies `apply` for every SIGUSR1 until `stop` is set (checked every 100 ms).
void ChangeOnSignal(const sigset_t& set, const std::atomic<bool>& stop,
                    const std::function<void()>& apply) {
  const timespec period{0, 100'000'000};
  while (!stop.load()) {
    if (sigtimedwait(&set, nullptr, &period) == SIGUSR1) apply();
  }
}

// The scenario name in `path`: its first line, without surrounding blanks.
std::string SceneNamedIn(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) throw std::runtime_error("cannot read --scene-file " + path);
  const auto first = line.find_first_not_of(" \t\r");
  const auto last = line.find_last_not_of(" \t\r");
  if (first == std::string::npos) throw std::runtime_error("--scene-file " + path + " is empty");
  return line.substr(first, last - first + 1);
}

}  // namespace

int main(int argc, char** argv) {
  const sigset_t change_signal = BlockChangeSignal();
  naoxcs::ShutdownSignal shutdown;
  CLI::App app{
      "a simulated NAO speaking naoqi_driver's ROS 2 topics (camera/front/image_raw, "
      "/joint_states, /joint_angles, /speech)",
      "naoxcs-fake-naoqi"};
  naoxcs::cli::CommonOptions common;
  naoxcs::cli::AddCommonOptions(app, common);
  naoxcs::server::FakeNaoqiOptions driver;
  std::string scenario;
  std::uint64_t seed = 1;
  app.add_option("--scenario", scenario, "scenario name or file (default two-left)");
  app.add_option("--seed", seed, "seed of the simulated camera's noise")->capture_default_str();
  app.add_option("--namespace", driver.ros_namespace, "the driver node's ROS namespace");
  app.add_option("--fps", driver.frame_rate_hz, "camera frames per second")
      ->check(CLI::Range(0.5, 60.0))
      ->capture_default_str();
  app.add_option("--joint-state-hz", driver.joint_state_rate_hz, "joint states per second")
      ->check(CLI::Range(1.0, 500.0))
      ->capture_default_str();
  app.add_option("--width", driver.width, "image width")
      ->check(CLI::Range(16, 1280))
      ->capture_default_str();
  app.add_option("--height", driver.height, "image height")
      ->check(CLI::Range(16, 960))
      ->capture_default_str();
  std::string change_scenario;
  auto* change_option =
      app.add_option("--change-scenario", change_scenario,
                     "on SIGUSR1 switch to this scenario (a name), as a person changing the scene");
  std::string scene_file;
  app.add_option("--scene-file", scene_file,
                 "on SIGUSR1 switch to the scenario named in this file (read at the signal), as a "
                 "person setting up whichever scene they are asked for")
      ->excludes(change_option);
  bool best_effort = false;
  app.add_flag("--best-effort-images", best_effort, "publish images best effort (a fault)");

  return naoxcs::cli::Run(app, argc, argv, common, [&] {
    driver.domain = static_cast<std::uint32_t>(common.domain);
    driver.reliable_images = !best_effort;
    naoxcs::sim::SimulatedRobotConfig config;
    config.camera.width = static_cast<int>(driver.width);
    config.camera.height = static_cast<int>(driver.height);
    config.frame_rate_hz = driver.frame_rate_hz;
    config.seed = seed;
    naoxcs::sim::SimulatedRobot robot(config, naoxcs::sim::LoadScenario(scenario));
    std::mutex robot_mutex;  // the driver's thread renders, the signal thread changes the world
    auto render = [&robot, &robot_mutex](const naoxcs::msg::HeadPose& pose, std::uint32_t width,
                                         std::uint32_t height, std::vector<std::uint8_t>& rgb) {
      cv::Mat bgr;
      {
        std::lock_guard lock(robot_mutex);
        bgr = robot.RenderAt(pose);
      }
      rgb.assign(std::size_t{width} * height * 3, 0);
      for (int y = 0; y < std::min<int>(bgr.rows, static_cast<int>(height)); ++y) {
        const auto* row = bgr.ptr<cv::Vec3b>(y);
        for (int x = 0; x < std::min<int>(bgr.cols, static_cast<int>(width)); ++x) {
          std::uint8_t* out = &rgb[(std::size_t(y) * width + std::size_t(x)) * 3];
          out[0] = row[x][2];
          out[1] = row[x][1];
          out[2] = row[x][0];
        }
      }
    };
    naoxcs::server::FakeNaoqiDriver fake(driver, render);
    std::atomic<bool> changer_stop{false};
    std::thread changer;
    if (!change_scenario.empty() || !scene_file.empty()) {
      // refuses an unknown name at start
      if (!change_scenario.empty()) naoxcs::sim::LoadNamedScenario(change_scenario);
      changer = std::thread(ChangeOnSignal, change_signal, std::cref(changer_stop), [&] {
        std::lock_guard lock(robot_mutex);
        try {
          naoxcs::msg::EnvironmentChange change;
          change.kind = naoxcs::msg::EnvironmentChangeKind::kScenario;
          change.scenario = scene_file.empty() ? change_scenario : SceneNamedIn(scene_file);
          NAOXCS_LOG(kInfo, "environment changed: " << robot.ApplyChange(change));
        } catch (const std::exception& e) {
          NAOXCS_LOG(kError, "environment change refused: " << e.what());
        }
      });
    }
    NAOXCS_LOG(kInfo, "simulated NAO on DDS domain "
                          << driver.domain << ": camera "
                          << (driver.ros_namespace.empty() ? "" : driver.ros_namespace + "/")
                          << "camera/front/image_raw at " << driver.frame_rate_hz
                          << " fps, /joint_states, /joint_angles, /speech; Ctrl-C stops");
    // Shared with the shutdown callback, which may run after this scope has ended.
    struct Stop {
      std::mutex mutex;
      std::condition_variable cv;
      bool requested = false;
    };
    auto stop = std::make_shared<Stop>();
    const auto registration = shutdown.OnShutdown([stop] {
      std::lock_guard lock(stop->mutex);
      stop->requested = true;
      stop->cv.notify_all();
    });
    {
      std::unique_lock lock(stop->mutex);
      stop->cv.wait(lock, [&] { return stop->requested; });
    }
    changer_stop = true;
    if (changer.joinable()) changer.join();
    NAOXCS_LOG(kInfo, "published " << fake.images_published() << " images");
    return 0;
  });
}
