#include "client/controller/trial_framework.hpp"

#include "client/controller/paper_framework.hpp"
#include "client/controller/wilson_framework.hpp"

namespace naoxcs::controller {

std::unique_ptr<TrialFramework> MakeTrialFramework(FrameworkKind kind, LearnedRule rule) {
  if (kind == FrameworkKind::kPaper) return std::make_unique<PaperFramework>(rule);
  return std::make_unique<WilsonFramework>();
}

}  // namespace naoxcs::controller
