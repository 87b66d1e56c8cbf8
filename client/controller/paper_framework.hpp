#pragma once

#include "client/controller/goal_memory.hpp"
#include "client/controller/trial_framework.hpp"

namespace naoxcs::controller {

/// The paper's framework (section III-D2), as a state machine:
///
/// - kLearning / kRelearning: explore and exploit trials alternate. An exploit trial that reaches
///   the goal is remembered (goal state and steps) and earns an extra exploit trial instead of the
///   next explore trial. When that extra trial repeats the remembered goal state in the same number
///   of steps, the sequence holds: kLearned, and the robot asks for an environment change.
/// - kWaitingForChange: exploit trials only. A failed one means the world changed unannounced:
///   kRelearning.
/// - kVerifying (after a change): one exploit trial carries out the old sequence. Reaching the goal
///   (in any number of steps) means the knowledge still applies: the memory is updated and the
///   robot keeps exploiting (kWaitingForChange). Otherwise kRelearning, with the relearning rates.
class PaperFramework final : public TrialFramework {
 public:
  FrameworkKind kind() const override { return FrameworkKind::kPaper; }
  FrameworkState state() const override { return state_; }
  TrialKind NextTrial() const override { return next_; }
  FrameworkDecision OnTrialEnd(const TrialSummary& trial) override;
  void OnChangeRequested() override;
  FrameworkDecision OnEnvironmentChanged() override;

  const GoalMemory& memory() const { return memory_; }

 private:
  FrameworkDecision OnLearningTrialEnd(const TrialSummary& trial);
  FrameworkDecision StartRelearning();

  FrameworkState state_ = FrameworkState::kLearning;
  TrialKind next_ = TrialKind::kExplore;
  GoalMemory memory_;
  bool extra_exploit_ = false;  ///< the next exploit trial is the extra one after a success
};

}  // namespace naoxcs::controller
