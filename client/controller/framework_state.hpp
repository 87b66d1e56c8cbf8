#pragma once

#include <string_view>

namespace naoxcs::controller {

/// Where a framework is in its life cycle. Wilson's framework only ever reports kLearning.
enum class FrameworkState {
  kLearning,          ///< explore/exploit alternate; a successful exploit trial earns an extra one
  kLearned,           ///< the remembered sequence held: stop exploring, ask for a change
  kWaitingForChange,  ///< exploit only, until the environment is changed (or a trial fails)
  kVerifying,         ///< the environment changed: carry out the old sequence once
  kRelearning,        ///< the old sequence failed after the change: learning again
};

/// "learning", "learned", "waiting-for-change", "verifying" or "relearning".
std::string_view ToString(FrameworkState state);

}  // namespace naoxcs::controller
