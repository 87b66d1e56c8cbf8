#include "client/xcs/covering.hpp"

namespace naoxcs::xcs {

Classifier MakeCoveringClassifier(const BitString& input, int action, const Parameters& parameters,
                                  std::int64_t time_step, Random& random) {
  Classifier cl;
  cl.condition = Condition::Specific(input);
  for (std::size_t i = 0; i < input.size(); ++i) {
    if (random.Chance(parameters.p_hash)) {
      cl.condition.Set(i, '#');
    }
  }
  cl.action = action;
  cl.prediction = parameters.prediction_initial;
  cl.error = parameters.error_initial;
  cl.fitness = parameters.fitness_initial;
  cl.experience = 0;
  cl.time_stamp = time_step;
  cl.action_set_size = 1;
  cl.numerosity = 1;
  return cl;
}

}  // namespace naoxcs::xcs
