#include "client/controller/controller_config.hpp"

#include <sstream>
#include <stdexcept>

namespace naoxcs::controller {

void ControllerConfig::Validate() const {
  std::ostringstream errors;
  const auto collect = [&errors](const char* field, const auto& part) {
    try {
      part.Validate();
    } catch (const std::invalid_argument& e) {
      errors << " " << field << ": " << e.what() << ";";
    }
  };
  collect("trial", trial);
  collect("rates", rates);
  collect("relearning_rates", relearning_rates);
  if (!(semi_uniform_p_greedy >= 0.0 && semi_uniform_p_greedy <= 1.0)) {
    errors << " semi_uniform_p_greedy=" << semi_uniform_p_greedy << " (must be in [0, 1]);";
  }
  if (!errors.str().empty()) throw std::invalid_argument("bad controller config:" + errors.str());
}

}  // namespace naoxcs::controller
