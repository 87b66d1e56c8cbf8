#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "client/controller/action_selector.hpp"
#include "client/controller/controller_config.hpp"
#include "client/controller/robot_environment.hpp"
#include "client/controller/trial_framework.hpp"
#include "client/controller/trial_runner.hpp"
#include "client/link/robot_link.hpp"
#include "client/vision/grid_config.hpp"
#include "client/xcs/xcs.hpp"

namespace naoxcs::controller {

/// Called when the controller asks for an environment change; returns true if the change was
/// made (the framework then verifies the old sequence), false if none is coming.
using ChangeHandler = std::function<bool()>;

/// The learning robot: runs trials one after another on a RobotLink, with an explore strategy and
/// a framework deciding between explore and exploit trials, asks for an environment change when
/// the framework says it has learned (saying so through the robot), and switches learning rates
/// for relearning.
class LearningController {
 public:
  /// `link` must outlive the controller; `xcs` is the population to learn with (empty, or loaded
  /// from a file). `seed` drives the controller's own action choices. Throws std::invalid_argument
  /// for a bad config or an XCS that is not 9 bits x 4 actions.
  LearningController(client::RobotLink& link, xcs::Xcs xcs, const vision::GridConfig& grid,
                     const ControllerConfig& config, std::uint64_t seed);

  /// Runs the next training trial (explore or exploit, as the framework decides).
  TrialResult RunTrial();
  /// Runs a test trial: greedy and frozen, whatever the framework's state.
  TrialResult RunTestTrial();

  /// The next training trial one step at a time: RunTrial() is BeginTrial(), StepTrial() until
  /// trial_done(), FinishTrial(). A trial that cannot go on (stop, a robot that did not answer)
  /// is closed with AbandonTrial(): nothing more is learned from it and the framework does not
  /// see it end. Throws as TrialRunner's Begin(), Step() and Finish() do.
  void BeginTrial();
  const StepRecord& StepTrial() { return runner_.Step(); }
  TrialResult FinishTrial();
  void AbandonTrial() { runner_.Abandon(); }
  bool trial_open() const { return runner_.open(); }
  bool trial_done() const { return runner_.done(); }

  /// The counters and choices the controller carries from one trial to the next.
  struct Carried {
    std::uint32_t trials_run = 0;
    std::uint32_t changes_requested = 0;
    std::uint32_t changes_made = 0;
    bool changed_since_last_trial = false;
    std::optional<TrialKind> forced_kind;
    /// ExploreStart::kFresh: the first moves explore trials started with since the run began or
    /// the environment last changed.
    TrialRunner::ExploreStarts explore_starts;
  };
  /// Everything the controller carries from one trial to the next: the population with its
  /// generator and time step, the action selector's generator, the framework with its goal
  /// memory, the counters, the settings and where the last trial ended.
  struct Checkpoint {
    xcs::Xcs xcs;
    ActionSelector selector;
    std::unique_ptr<TrialFramework> framework;
    ControllerConfig config;
    Carried carried;
    TrialRunner::LastEnd last_end;
  };

  /// The state between two trials (throws std::logic_error while a trial is open).
  Checkpoint SaveCheckpoint() const;
  /// Goes back to `checkpoint` (which stays usable), abandoning an open trial; no robot traffic.
  /// The trials after it then run as they ran from it the first time, given the same views,
  /// once ResumeOnRobot() has put the head back.
  void RestoreCheckpoint(const Checkpoint& checkpoint);
  /// Puts the head back where the last finished trial ended (TrialRunner::ResumeAfter()); after
  /// RestoreCheckpoint(), on the same robot or a new one. Throws client::LinkError, RobotError.
  void ResumeOnRobot() { runner_.ResumeAfter(runner_.last_end()); }

  /// Who makes the environment changes the controller asks for (none: requests are only said).
  void set_change_handler(ChangeHandler handler) { change_handler_ = std::move(handler); }

  /// Tells the controller the environment was changed by someone else (an operator, an
  /// experiment's schedule). The next trial is marked as the first after a change.
  void NotifyEnvironmentChanged();

  /// Sees every step of every trial as it is made (see TrialRunner::set_step_observer).
  void set_step_observer(TrialRunner::StepObserver observer) {
    runner_.set_step_observer(std::move(observer));
  }

  /// Makes every following training trial one of `kind` (kExplore or kExploit) whatever the
  /// framework says; std::nullopt gives the choice back to the framework. The framework still
  /// sees every trial's end.
  void ForceTrialKind(std::optional<TrialKind> kind);
  std::optional<TrialKind> forced_trial_kind() const { return carried_.forced_kind; }

  /// Changes the explore strategy from the next trial on.
  void SetStrategy(ExploreStrategy strategy) { config_.strategy = strategy; }

  /// Replaces the framework with a new one of `kind`, in its initial state (an empty goal memory).
  void SetFramework(FrameworkKind kind);

  /// The XCS, for replacing its population between trials (a population loaded from a file).
  xcs::Xcs& mutable_xcs() { return xcs_; }

  /// Replaces the learning rates from the next step on.
  void SetLearningRates(const LearningRates& rates);
  LearningRates learning_rates() const;

  FrameworkState state() const { return framework_->state(); }
  const TrialFramework& framework() const { return *framework_; }
  const xcs::Xcs& xcs() const { return xcs_; }
  const ControllerConfig& config() const { return config_; }
  std::uint32_t trials_run() const { return carried_.trials_run; }
  std::uint32_t changes_requested() const { return carried_.changes_requested; }
  std::uint32_t changes_made() const { return carried_.changes_made; }

 private:
  TrialResult Run(TrialKind kind);
  void Begin(TrialKind kind);
  void Apply(const FrameworkDecision& decision);
  /// Gives the runner the controller's explore-start memory when config_ asks for fresh starts.
  void BindExploreStarts();

  ControllerConfig config_;
  xcs::Xcs xcs_;
  RobotEnvironment environment_;
  ActionSelector selector_;
  TrialRunner runner_;
  std::unique_ptr<TrialFramework> framework_;
  client::RobotLink& link_;
  ChangeHandler change_handler_;
  Carried carried_;
  FrameworkState state_at_begin_ = FrameworkState::kLearning;  // of the open trial
};

}  // namespace naoxcs::controller
