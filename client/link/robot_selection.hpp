#pragma once

#include <chrono>
#include <functional>
#include <string>

#include "common/dds/participant.hpp"

namespace naoxcs::client {

/// Which robot a link talks to: `wanted` when given (it must appear within `timeout`), else the
/// only one on the domain. Throws LinkError when the wanted robot does not appear (listing those
/// that did), when none does, or when several do and none was named ("3 robots on domain 0:
/// nao-lab-1 (naoqi-ros2), sim-a (sim), sim-b (sim); choose one with --robot"). `should_stop`
/// (may be empty) ends the wait with LinkError.
std::string SelectRobot(const dds::Participant& participant, const std::string& wanted,
                        std::chrono::milliseconds timeout,
                        const std::function<bool()>& should_stop);

}  // namespace naoxcs::client
