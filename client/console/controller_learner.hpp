#pragma once

#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "client/console/learner.hpp"
#include "client/controller/learning_controller.hpp"

namespace naoxcs::console {

/// The console's Learner over the learning controller, one step at a time.
///
/// The controller runs whole trials; this adapter runs them on a worker thread of its own and
/// holds that thread after every step (through the controller's step observer) until the next
/// Step(), so the console can pause, single-step and stop anywhere inside a trial. Between two
/// Step() calls the worker is parked, so the controller is only ever touched by one thread.
class ControllerLearner final : public Learner {
 public:
  /// `controller` must outlive the adapter; the adapter installs its step observer.
  explicit ControllerLearner(controller::LearningController& controller);
  ~ControllerLearner() override;
  ControllerLearner(const ControllerLearner&) = delete;
  ControllerLearner& operator=(const ControllerLearner&) = delete;

  StepReport Step() override;
  void AbortTrial() override;
  void SetMode(RunMode mode) override;
  RunMode mode() const override { return mode_; }
  void SetStrategy(Strategy strategy) override;
  Strategy strategy() const override;
  void SetLearningRates(const LearningRates& rates) override;
  LearningRates learning_rates() const override;
  FrameworkView framework() const override;
  std::vector<ClassifierRow> Population() const override;
  void SavePopulation(const std::filesystem::path& path) const override;
  void LoadPopulation(const std::filesystem::path& path) override;
  void EnvironmentChanged() override;

 private:
  struct Aborted {};  // thrown through the controller to end a trial early

  void Work();
  void Observe(const controller::StepRecord& step);
  void Publish(StepReport report);
  StepReport ToReport(const controller::StepRecord& step) const;

  controller::LearningController& controller_;
  RunMode mode_ = RunMode::kPaper;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool quit_ = false;
  bool want_step_ = false;  // Step() waits for the worker's next report
  bool in_trial_ = false;   // the worker is inside RunTrial()
  bool abort_ = false;      // the parked worker must end its trial
  std::optional<StepReport> report_;
  std::exception_ptr error_;
  // [M] and [A] (or [A]-1 after the update) of the newest step, as population indices.
  std::set<std::size_t> match_set_;
  std::set<std::size_t> action_set_;
  std::thread worker_;
};

}  // namespace naoxcs::console
