#include "client/console/learner.hpp"

#include <stdexcept>
#include <string>

namespace naoxcs::console {

std::string_view ToString(RunMode mode) {
  switch (mode) {
    case RunMode::kExplore:
      return "explore";
    case RunMode::kExploit:
      return "exploit";
    case RunMode::kAlternate:
      return "alternate";
    case RunMode::kPaper:
      return "paper";
  }
  return "unknown";
}

RunMode ParseRunMode(std::string_view text) {
  for (RunMode mode :
       {RunMode::kExplore, RunMode::kExploit, RunMode::kAlternate, RunMode::kPaper}) {
    if (text == ToString(mode)) return mode;
  }
  throw std::invalid_argument("unknown mode '" + std::string(text) +
                              "' (expected explore, exploit, alternate or paper)");
}

msg::Direction ParseDirection(std::string_view text) {
  for (msg::Direction d : {msg::Direction::kUp, msg::Direction::kRight, msg::Direction::kDown,
                           msg::Direction::kLeft}) {
    if (text == msg::ToString(d)) return d;
  }
  throw std::invalid_argument("unknown direction '" + std::string(text) +
                              "' (expected up, right, down or left)");
}

}  // namespace naoxcs::console
