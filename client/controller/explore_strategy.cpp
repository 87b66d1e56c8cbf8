#include "client/controller/explore_strategy.hpp"

#include <stdexcept>
#include <string>

namespace naoxcs::controller {

std::string_view ToString(ExploreStrategy strategy) {
  switch (strategy) {
    case ExploreStrategy::kUniform:
      return "uniform";
    case ExploreStrategy::kSemiUniform:
      return "semi-uniform";
    case ExploreStrategy::kConsistent:
      return "consistent";
  }
  return "?";
}

ExploreStrategy ParseExploreStrategy(std::string_view text) {
  for (auto s :
       {ExploreStrategy::kUniform, ExploreStrategy::kSemiUniform, ExploreStrategy::kConsistent}) {
    if (text == ToString(s)) return s;
  }
  throw std::invalid_argument("unknown explore strategy '" + std::string(text) +
                              "' (expected uniform, semi-uniform or consistent)");
}

std::string_view ToString(ExploreStart start) {
  switch (start) {
    case ExploreStart::kUniform:
      return "uniform";
    case ExploreStart::kFresh:
      return "fresh";
  }
  return "?";
}

ExploreStart ParseExploreStart(std::string_view text) {
  for (auto s : {ExploreStart::kUniform, ExploreStart::kFresh}) {
    if (text == ToString(s)) return s;
  }
  throw std::invalid_argument("unknown explore start '" + std::string(text) +
                              "' (expected uniform or fresh)");
}

}  // namespace naoxcs::controller
