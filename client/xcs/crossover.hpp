#pragma once

#include "client/xcs/condition.hpp"
#include "client/xcs/parameters.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// Uniform crossover: every position is exchanged between `a` and `b` with probability 1/2.
void CrossoverUniform(Condition& a, Condition& b, Random& random);

/// One-point crossover: a cut x is drawn uniformly in [0, length]; positions x..length-1 are
/// exchanged.
void CrossoverOnePoint(Condition& a, Condition& b, Random& random);

/// Two-point crossover (Butz & Wilson 2001): x and y are drawn uniformly in [0, length], ordered,
/// and positions x..y-1 are exchanged.
void CrossoverTwoPoint(Condition& a, Condition& b, Random& random);

/// Applies the operator `kind` names. `a` and `b` must have the same length.
void Crossover(Condition& a, Condition& b, CrossoverKind kind, Random& random);

}  // namespace naoxcs::xcs
