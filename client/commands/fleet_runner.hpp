#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "client/experiment/experiment_runner.hpp"
#include "common/dds/participant.hpp"

#include "client/vision/grid_config.hpp"

namespace naoxcs::client {

/// The robots `--robots` chooses among those on the domain: "all" (every sim server), a number
/// N (the first N sim servers by name) or a comma-separated list of names (those, whatever their
/// backend: a real robot only ever runs an experiment when it is named). Throws
/// std::runtime_error when too few are found, naming those present.
std::vector<std::string> ChooseRobots(const dds::Participant& participant, const std::string& spec,
                                      std::chrono::milliseconds timeout);

/// What RunOverFleet() did, beyond the runs' own files.
struct FleetOutcome {
  std::size_t completed = 0;
  std::vector<std::string> failed;      ///< "condition run N: why"
  std::vector<std::string> reassigned;  ///< "condition run N: robot R vanished; redone on S"
  bool stopped = false;
};

/// The link a run on `robot` talks to, lent from that robot's `link` (e.g. a decorator).
using LendLink =
    std::function<std::unique_ptr<RobotLink>(RobotLink& link, const std::string& robot)>;

/// Runs `tasks` over `robots`, one run per robot at a time, each robot leased by its own link
/// (one thread each). Every run keeps the seed PlanRuns() gave it, so its records are those of a
/// one-server run. A run whose robot vanishes is put back and redone from its seed by another
/// robot (the vanished one takes no more); a run that fails otherwise is reported in `failed`.
/// Each run talks to `lend(link, robot)`, or to the robot's link itself without `lend`.
FleetOutcome RunOverFleet(const experiment::PresetSpec& preset,
                          const std::vector<experiment::RunTask>& tasks,
                          const std::vector<std::string>& robots, std::uint32_t domain,
                          std::chrono::milliseconds connect_timeout,
                          const std::filesystem::path& out, const experiment::StopRequested& stop,
                          const vision::GridConfig& grid = {}, const LendLink& lend = {});

}  // namespace naoxcs::client
