#pragma once

#include <cstdint>

#include "client/xcs/parameters.hpp"
#include "client/xcs/population.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// Roulette-wheel parent selection: classifier i of `set` is chosen with probability F_i / sum F.
/// With zero total fitness every classifier is equally likely. `set` must not be empty.
std::uint32_t SelectRouletteWheel(const Population& population, const IndexSet& set,
                                  Random& random);

/// Tournament parent selection (Butz, Sastry & Goldberg 2003): every micro-classifier of `set`
/// joins the tournament with probability `tau`; the macro-classifier with the highest
/// micro-classifier fitness F/n among those with at least one participant wins (the earliest on a
/// tie). Repeats until someone participates. `set` must not be empty.
std::uint32_t SelectTournament(const Population& population, const IndexSet& set, double tau,
                               Random& random);

/// Selects one parent with the scheme `parameters.selection` names.
std::uint32_t SelectParent(const Population& population, const IndexSet& set,
                           const Parameters& parameters, Random& random);

}  // namespace naoxcs::xcs
