#pragma once

#include <chrono>
#include <functional>

namespace naoxcs::dds {

/// Polls `condition` until it holds or `timeout` passes; returns whether it held. Used for
/// discovery-time conditions (matches, liveliness), which Cyclone reports as status changes that
/// settle within tens of milliseconds; the poll period is 1 ms.
bool WaitUntil(const std::function<bool()>& condition, std::chrono::milliseconds timeout);

}  // namespace naoxcs::dds
