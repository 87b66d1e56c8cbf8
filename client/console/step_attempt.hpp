#pragma once

#include <optional>
#include <string>

#include "client/console/learner.hpp"

namespace naoxcs::console {

/// One learning step tried: the learner's report, or why the step failed, in the words the
/// console shows the operator.
struct StepAttempt {
  std::optional<StepReport> report;
  std::string error;  ///< set when `report` is not

  /// Runs one step of `learner`, catching what it throws: a robot that does not answer
  /// (client::LinkError) and any other failure of the step are told apart in `error`.
  static StepAttempt Run(Learner& learner);
};

}  // namespace naoxcs::console
