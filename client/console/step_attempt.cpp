#include "client/console/step_attempt.hpp"

#include <exception>

#include "client/link/robot_link.hpp"

namespace naoxcs::console {

StepAttempt StepAttempt::Run(Learner& learner) {
  StepAttempt attempt;
  try {
    attempt.report = learner.Step();
  } catch (const client::LinkError& e) {
    attempt.error = std::string("the robot did not answer: ") + e.what();
  } catch (const std::exception& e) {
    attempt.error = std::string("the learning step failed: ") + e.what();
  }
  return attempt;
}

}  // namespace naoxcs::console
