#include "client/controller/learning_rates.hpp"

#include <sstream>
#include <stdexcept>

namespace naoxcs::controller {
namespace {

void CheckRate(std::ostringstream& errors, const char* name, double value) {
  if (!(value > 0.0 && value <= 1.0)) {
    errors << " " << name << "=" << value << " (must be in (0, 1]);";
  }
}

}  // namespace

void LearningRates::Validate() const {
  std::ostringstream errors;
  CheckRate(errors, "beta_p", prediction);
  CheckRate(errors, "beta_eps", error);
  CheckRate(errors, "beta_f", fitness);
  if (!errors.str().empty()) throw std::invalid_argument("bad learning rates:" + errors.str());
}

std::string LearningRates::ToString() const {
  std::ostringstream out;
  out << "(" << prediction << ", " << error << ", " << fitness << ")";
  return out.str();
}

}  // namespace naoxcs::controller
