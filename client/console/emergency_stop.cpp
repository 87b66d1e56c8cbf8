#include "client/console/emergency_stop.hpp"

#include "client/console/api_json.hpp"
#include "client/console/supervised_link.hpp"

namespace naoxcs::console {

EmergencyStop EmergencyStop::Send(SupervisedLink& link, std::chrono::milliseconds timeout) {
  const auto start = std::chrono::steady_clock::now();
  EmergencyStop stop;
  stop.state = link.Halt(timeout);
  stop.halt_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return stop;
}

nlohmann::json EmergencyStop::Answer() const {
  nlohmann::json result = {
      {"ok", true}, {"halt_answered", state.has_value()}, {"halt_ms", halt_ms}};
  if (state) result["pose"] = state->pose;
  return result;
}

}  // namespace naoxcs::console
