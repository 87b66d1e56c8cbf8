#pragma once

#include "client/xcs/bit_string.hpp"
#include "client/xcs/condition.hpp"
#include "client/xcs/parameters.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// Niche mutation (Butz & Wilson 2001): each position mutates with probability `mu`; a '#' becomes
/// the input bit and a 0/1 becomes '#', so the condition still matches `input`.
void MutateNiche(Condition& condition, const BitString& input, double mu, Random& random);

/// Free mutation: each position mutates with probability `mu` into one of the two other symbols,
/// chosen at random; the condition may stop matching the input.
void MutateFree(Condition& condition, double mu, Random& random);

/// With probability `mu` replaces `action` by a different action drawn uniformly from the other
/// `action_count` - 1.
void MutateAction(int& action, int action_count, double mu, Random& random);

/// Mutates condition and action with the operator `parameters.mutation` names.
void Mutate(Condition& condition, int& action, const BitString& input, int action_count,
            const Parameters& parameters, Random& random);

}  // namespace naoxcs::xcs
