#include "client/controller/learned_rule.hpp"

#include <stdexcept>
#include <string>

namespace naoxcs::controller {

std::string_view ToString(LearnedRule rule) {
  switch (rule) {
    case LearnedRule::kOneExploit:
      return "one-exploit";
    case LearnedRule::kRepeatedExploit:
      return "repeated-exploit";
  }
  return "?";
}

LearnedRule ParseLearnedRule(std::string_view text) {
  if (text == "one-exploit") return LearnedRule::kOneExploit;
  if (text == "repeated-exploit") return LearnedRule::kRepeatedExploit;
  throw std::invalid_argument("unknown learned rule '" + std::string(text) +
                              "' (expected one-exploit or repeated-exploit)");
}

}  // namespace naoxcs::controller
