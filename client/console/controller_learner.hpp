#pragma once

#include <set>

#include "client/console/learner.hpp"
#include "client/controller/learning_controller.hpp"

namespace naoxcs::console {

/// The console's Learner over the learning controller, one step at a time.
///
/// Steps the controller's trials through its step-wise API (BeginTrial(), StepTrial(),
/// FinishTrial()), so the console can pause, single-step and stop anywhere inside a trial with
/// no thread of its own: the controller is only touched on the caller's thread.
class ControllerLearner final : public Learner {
 public:
  /// `controller` must outlive the adapter.
  explicit ControllerLearner(controller::LearningController& controller);
  ~ControllerLearner() override;
  ControllerLearner(const ControllerLearner&) = delete;
  ControllerLearner& operator=(const ControllerLearner&) = delete;

  StepReport Step() override;
  void AbortTrial() override;
  void SetMode(RunMode mode) override;
  RunMode mode() const override { return mode_; }
  void SetStrategy(controller::ExploreStrategy strategy) override;
  controller::ExploreStrategy strategy() const override;
  void SetLearningRates(const controller::LearningRates& rates) override;
  controller::LearningRates learning_rates() const override;
  FrameworkView framework() const override;
  std::vector<ClassifierRow> Population() const override;
  void SavePopulation(std::ostream& out) const override;
  void LoadPopulation(const std::filesystem::path& path) override;
  void EnvironmentChanged() override;

 private:
  void NoteSets();
  StepReport ToReport(const controller::StepRecord& step) const;

  controller::LearningController& controller_;
  RunMode mode_ = RunMode::kPaper;
  // [M] and [A] (or [A]-1 after the update) of the newest step, as population indices.
  std::set<std::size_t> match_set_;
  std::set<std::size_t> action_set_;
};

}  // namespace naoxcs::console
