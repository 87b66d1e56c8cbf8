#include "client/controller/framework_state.hpp"

namespace naoxcs::controller {

std::string_view ToString(FrameworkState state) {
  switch (state) {
    case FrameworkState::kLearning:
      return "learning";
    case FrameworkState::kLearned:
      return "learned";
    case FrameworkState::kWaitingForChange:
      return "waiting-for-change";
    case FrameworkState::kVerifying:
      return "verifying";
    case FrameworkState::kRelearning:
      return "relearning";
  }
  return "?";
}

}  // namespace naoxcs::controller
