#pragma once

#include <string>
#include <string_view>

namespace naoxcs::server {

/// Throws std::invalid_argument unless `name` is 1 to 63 characters of [A-Za-z0-9._-] (it names
/// a DDS partition, so it must never hold the partition wildcards, and it appears in logs).
void ValidateRobotName(std::string_view name);

/// The default robot name: this host's name and the backend, e.g. "lab-pc-sim", cut down to the
/// characters ValidateRobotName() allows.
std::string DefaultRobotName(std::string_view backend);

/// Where this process runs, for people: "<host> pid <pid>".
std::string ThisProcess();

}  // namespace naoxcs::server
