#pragma once

// What the process-level tests read of a running console's GET /api/state.
#include <chrono>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

namespace naoxcs::testing {

/// The seq of the newest frame the console has seen (0 before the first).
inline std::uint64_t FrameSeq(const nlohmann::json& state) {
  const nlohmann::json& seq = state["connection"]["frame_seq"];
  return seq.is_number() ? seq.get<std::uint64_t>() : 0;
}

/// The server's commands_received as the console reports it (0 before the first status).
inline std::uint64_t CommandsReceived(const nlohmann::json& state) {
  const nlohmann::json& status = state["connection"]["status"];
  return status.is_object() ? status["commands_received"].get<std::uint64_t>() : 0;
}

/// Reads the state with `read` (nullopt: the console did not answer) every `poll` until `accept`
/// holds or `bound` has passed; the last state read, null if none was.
inline nlohmann::json AwaitConsoleState(const std::function<std::optional<nlohmann::json>()>& read,
                                        const std::function<bool(const nlohmann::json&)>& accept,
                                        std::chrono::milliseconds bound,
                                        std::chrono::milliseconds poll) {
  const auto deadline = std::chrono::steady_clock::now() + bound;
  nlohmann::json state;
  while (std::chrono::steady_clock::now() < deadline) {
    if (auto answer = read()) {
      state = std::move(*answer);
      if (accept(state)) return state;
    }
    std::this_thread::sleep_for(poll);
  }
  return state;
}

}  // namespace naoxcs::testing
