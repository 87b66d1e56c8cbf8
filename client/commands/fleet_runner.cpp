#include "client/commands/fleet_runner.hpp"

#include <algorithm>
#include <deque>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "client/link/dds_robot_link.hpp"
#include "client/link/forwarding_robot_link.hpp"
#include "common/dds/robot_directory.hpp"
#include "common/log.hpp"

namespace naoxcs::client {
namespace {

// Time for discovery to find every server before the robots are chosen.
constexpr std::chrono::milliseconds kSettle{500};

// One run's view of its robot's link; the link outlives the runs.
class LentLink final : public ForwardingRobotLink {
 public:
  using ForwardingRobotLink::ForwardingRobotLink;
};

std::string RunName(const experiment::PresetSpec& preset, const experiment::RunTask& task) {
  return preset.conditions[task.condition].name + " run " + std::to_string(task.run);
}

}  // namespace

std::vector<std::string> ChooseRobots(const dds::Participant& participant, const std::string& spec,
                                      std::chrono::milliseconds timeout) {
  dds::RobotDirectory directory(participant);
  const auto robots = directory.Discover(kSettle, std::max(timeout, kSettle));
  const std::string present = dds::DescribeRobots(robots, participant.domain_id());
  std::vector<std::string> sims;
  for (const auto& r : robots) {
    if (r.backend == "sim") sims.push_back(r.robot_name);
  }
  if (spec == "all" || (!spec.empty() && std::all_of(spec.begin(), spec.end(), [](char c) {
        return c >= '0' && c <= '9';
      }))) {
    const std::size_t wanted = spec == "all" ? sims.size() : std::stoul(spec);
    if (wanted == 0 || sims.size() < wanted) {
      throw std::runtime_error("--robots " + spec + ": " + std::to_string(sims.size()) +
                               " sim servers found (" + present +
                               "); a real robot runs an experiment only when named");
    }
    sims.resize(wanted);
    return sims;
  }
  std::vector<std::string> named;
  std::istringstream in(spec);
  for (std::string name; std::getline(in, name, ',');) {
    const bool found = std::any_of(robots.begin(), robots.end(), [&](const msg::ServerStatus& r) {
      return r.robot_name == name;
    });
    if (!found) throw std::runtime_error("--robots: no robot '" + name + "' (" + present + ")");
    if (std::find(named.begin(), named.end(), name) == named.end()) named.push_back(name);
  }
  if (named.empty()) throw std::runtime_error("--robots: no robot named");
  return named;
}

FleetOutcome RunOverFleet(const experiment::PresetSpec& preset,
                          const std::vector<experiment::RunTask>& tasks,
                          const std::vector<std::string>& robots, std::uint32_t domain,
                          std::chrono::milliseconds connect_timeout,
                          const std::filesystem::path& out, const experiment::StopRequested& stop,
                          const vision::GridConfig& grid, const LendLink& lend) {
  std::mutex mutex;
  std::deque<experiment::RunTask> queue(tasks.begin(), tasks.end());
  std::size_t busy = 0;  // runs in progress: a vanished robot's run may still come back
  FleetOutcome outcome;

  auto serve = [&](const std::string& robot) {
    std::unique_ptr<DdsRobotLink> link;
    try {
      DdsLinkOptions options;
      options.domain_id = domain;
      options.connect_timeout = connect_timeout;
      options.robot = robot;
      options.role = "experiment";
      link = std::make_unique<DdsRobotLink>(options);
      link->AcquireLease(connect_timeout);
    } catch (const std::exception& e) {
      NAOXCS_LOG(kError, "robot '" << robot << "' takes no runs: " << e.what());
      return;
    }
    std::string came_from;
    for (;;) {
      experiment::RunTask task;
      {
        std::unique_lock lock(mutex);
        // Wait while the queue is empty but another robot's run may still be put back.
        while (queue.empty() && busy > 0) {
          lock.unlock();
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
          lock.lock();
        }
        if (queue.empty() || (stop && stop())) return;
        task = queue.front();
        queue.pop_front();
        ++busy;
      }
      const auto result = experiment::RunTasks(preset, {task},
                                               [&]() -> std::unique_ptr<RobotLink> {
                                                 if (lend) return lend(*link, robot);
                                                 return std::make_unique<LentLink>(*link);
                                               },
                                               grid, out, stop, {});
      std::lock_guard lock(mutex);
      --busy;
      outcome.completed += result.completed;
      outcome.stopped = outcome.stopped || result.stopped;
      if (result.failed.empty()) continue;
      if (!link->ServerAlive() && !result.stopped) {
        queue.push_front(task);
        outcome.reassigned.push_back(RunName(preset, task) + ": robot '" + robot +
                                     "' vanished mid-run; redone from its seed elsewhere");
        NAOXCS_LOG(kWarn, outcome.reassigned.back() << " (" << result.failed.front() << ")");
        return;
      }
      outcome.failed.insert(outcome.failed.end(), result.failed.begin(), result.failed.end());
    }
  };

  std::vector<std::thread> threads;
  for (const std::string& robot : robots) threads.emplace_back(serve, robot);
  for (std::thread& t : threads) t.join();
  for (const auto& task : queue) {
    outcome.failed.push_back(RunName(preset, task) + ": no robot left to run it");
  }
  return outcome;
}

}  // namespace naoxcs::client
