#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "client/controller/action_selector.hpp"
#include "client/controller/explore_strategy.hpp"
#include "client/controller/robot_environment.hpp"
#include "client/controller/trial_record.hpp"
#include "client/xcs/xcs.hpp"

namespace naoxcs::controller {

/// One trial and every step of it.
struct TrialResult {
  TrialRecord record;
  std::vector<StepRecord> steps;
};

/// Runs one trial of the paper's section IV-A4: the head starts at (0, 0); each step encodes the
/// view, lets the XCS choose a move, makes it, and rewards it, until the goal (bit 5), the
/// boundary (a failed trial) or N_s steps.
///
/// Explore trials learn (multi-step XCS: [A]-1 is updated towards r + gamma max PA, and [A]
/// towards r when the goal, the boundary or N_s ends the trial; with
/// TrialConfig::learn_at_step_limit off, a trial cut off at N_s steps updates nothing for its last
/// move). Exploit and test trials choose greedily and change nothing.
/// With consistent actions an explore trial keeps its action while the 9 bits stay the same and
/// learns only when they change (see docs/controller.md).
class TrialRunner {
 public:
  /// Sees every step as soon as it is made, before the next one starts.
  using StepObserver = std::function<void(const StepRecord&)>;

  /// All three must outlive the runner.
  TrialRunner(RobotEnvironment& environment, xcs::Xcs& xcs, ActionSelector& selector)
      : environment_(environment), xcs_(xcs), selector_(selector) {}

  /// Runs trial `number` (1-based) of `kind`; `strategy` matters only for explore trials;
  /// `p_greedy` is the semi-uniform strategy's chance of a greedy move. The same as Begin(),
  /// Step() until done(), Finish().
  TrialResult Run(std::uint32_t number, TrialKind kind, ExploreStrategy strategy,
                  double p_greedy = 0.5);

  /// Opens trial `number`: resets the head to (0, 0) and reads the view there. Any open trial is
  /// abandoned first. Throws client::LinkError when the robot does not answer (no trial is open
  /// then).
  void Begin(std::uint32_t number, TrialKind kind, ExploreStrategy strategy, double p_greedy = 0.5);

  /// Makes the open trial's next step and returns it. Throws std::logic_error when no trial is
  /// open or it is done; client::LinkError or RobotError from the robot (then Abandon() it).
  const StepRecord& Step();

  /// True once the open trial reached the goal, the boundary or N_s steps.
  bool done() const { return done_; }
  /// True between Begin() and Finish() / Abandon().
  bool open() const { return open_; }

  /// Closes a done trial and returns it with its record. Throws std::logic_error otherwise.
  TrialResult Finish();

  /// Closes the open trial unfinished, learning nothing more from it (stop, a robot that did
  /// not answer); [A]-1 is dropped so the next trial's first update does not reach back.
  void Abandon();

  /// Where and when the last finished trial ended: its last frame's pose and robot time (a stamp
  /// of 0: no trial has finished yet). The next trial's reset starts there, and its
  /// reset_seconds is measured from that frame.
  struct LastEnd {
    std::int64_t stamp_ns = 0;
    msg::HeadPose pose;
  };
  LastEnd last_end() const { return {last_end_ns_, last_end_pose_}; }
  /// Sets last_end() without robot traffic (a controller going back to a checkpoint).
  void RestoreLastEnd(const LastEnd& end) {
    last_end_ns_ = end.stamp_ns;
    last_end_pose_ = end.pose;
  }

  /// Makes `end` the last trial's end again, learning nothing (a run redoing a trial after its
  /// link failed): the head is moved back to end.pose and the frame seen there stands for the
  /// last trial's last frame, so the next trial's reset_seconds is what it would have been
  /// without the interruption, on the same robot or a restarted one whose clock began afresh.
  /// Abandons an open trial first. Throws client::LinkError or RobotError from the robot.
  void ResumeAfter(const LastEnd& end);

  /// Called after every step (an operator console follows a run step by step). An exception it
  /// throws ends the trial unfinished, as a LinkError does.
  void set_step_observer(StepObserver observer) { observer_ = std::move(observer); }

  /// The first moves consistent-action explore trials have started with, per view (9 bits): bit
  /// a of a view's mask is set once a trial started from it with move a.
  using ExploreStarts = std::map<std::string, std::uint32_t>;
  /// With a memory, a consistent-action explore trial starts with a move its view's mask does not
  /// hold yet (ExploreStart::kFresh; reason "fresh") and adds it; a full mask starts a new round.
  /// Without one (nullptr, the default) the first move is uniform. The memory must outlive the
  /// runner's use of it; the caller clears it when the environment changes.
  void set_explore_starts(ExploreStarts* memory) { explore_starts_ = memory; }

 private:
  ActionChoice Choose(TrialKind kind, ExploreStrategy strategy, double p_greedy);
  ActionChoice FreshStart(const PredictionValues& values);
  double MatchingShareOfPrevious(const xcs::BitString& input) const;

  RobotEnvironment& environment_;
  xcs::Xcs& xcs_;
  ActionSelector& selector_;
  StepObserver observer_;
  ExploreStarts* explore_starts_ = nullptr;

  // The open trial.
  bool open_ = false;
  bool done_ = false;
  bool learning_ = false;
  bool consistent_ = false;
  ExploreStrategy strategy_ = ExploreStrategy::kConsistent;
  double p_greedy_ = 0.5;
  TrialResult result_;
  Observation current_;
  std::int64_t start_ns_ = 0;
  std::int64_t last_end_ns_ = 0;  ///< the last frame of the last finished trial (0: none yet)
  msg::HeadPose last_end_pose_;   ///< the head's pose in that frame
  // With consistent actions, `decided_` is the input the current action was chosen on; the XCS
  // sees a new step only when the bits differ from it.
  int action_ = 0;
  ActionChoice choice_;
  std::string decided_;
  double predicted_ = 0.0;
};

/// The 9 bits as the XCS input.
xcs::BitString ToBitString(const Observation& observation);

/// The prediction array in the controller's form.
PredictionValues ToPredictionValues(const xcs::PredictionArray& array);

}  // namespace naoxcs::controller
