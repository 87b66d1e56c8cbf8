#pragma once

#include <string>

#include "client/xcs/population.hpp"

namespace naoxcs::experiment {

/// The population printed like the paper's Table III (condition, action as two bits, prediction,
/// error, fitness, experience, numerosity), most experienced first.
std::string PopulationTable(const xcs::Population& population);

}  // namespace naoxcs::experiment
