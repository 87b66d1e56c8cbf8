#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace naoxcs::server {

/// The name a starting naoxcs-server serves under, after looking at the robots already on
/// `domain` (dds::RobotDirectory, for `wait`): `requested` if given and free; without one,
/// DefaultRobotName(backend), or that name plus "-<pid>" when another server on the domain
/// already has it (two servers of one backend on one host). Throws std::runtime_error when
/// `requested` is taken, naming the server that has it.
std::string ClaimRobotName(std::uint32_t domain, const std::string& requested,
                           std::string_view backend, std::chrono::milliseconds wait);

}  // namespace naoxcs::server
