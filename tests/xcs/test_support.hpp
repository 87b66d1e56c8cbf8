#pragma once

#include <string>

#include "client/xcs/classifier.hpp"

namespace naoxcs::xcs::testing {

// A classifier with the given condition text, action and statistics, for hand-built populations.
inline Classifier MakeClassifier(const std::string& condition, int action, double prediction = 10,
                                 double error = 0, double fitness = 0.01,
                                 std::int64_t experience = 0, int numerosity = 1,
                                 double action_set_size = 1, std::int64_t time_stamp = 0) {
  Classifier cl;
  cl.condition = Condition::FromString(condition);
  cl.action = action;
  cl.prediction = prediction;
  cl.error = error;
  cl.fitness = fitness;
  cl.experience = experience;
  cl.numerosity = numerosity;
  cl.action_set_size = action_set_size;
  cl.time_stamp = time_stamp;
  return cl;
}

}  // namespace naoxcs::xcs::testing
