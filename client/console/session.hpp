#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "client/console/api_json.hpp"
#include "client/console/environment_request.hpp"
#include "client/console/frame_monitor.hpp"
#include "client/console/learner.hpp"
#include "client/console/manual_head.hpp"
#include "client/console/population_store.hpp"
#include "client/console/run_state.hpp"
#include "client/console/session_config.hpp"
#include "client/console/session_snapshot.hpp"
#include "client/console/supervised_link.hpp"

namespace naoxcs::console {

/// A console session: owns the learning loop on its own thread and carries out the operator's
/// commands — the same commands for the web page and the terminal. It keeps the run's state
/// machine (idle, running, paused, halted) and its locks; argument reading lives in the command
/// table, the JSON shapes in api_json.hpp, the rest in the pieces named after them.
///
/// Commands are named, take a JSON object of arguments and return a JSON object; a command that
/// cannot be carried out throws CommandError with the HTTP status that says why. The learner is
/// only ever touched by one thread at a time; the state the viewers read is a snapshot refreshed
/// after every step, so a viewer never waits for the robot.
class Session {
 public:
  /// `learner`, `link` and `frames` must outlive the session; `link` must be the link the
  /// learner steps on, so an emergency stop stops the learner too.
  Session(Learner& learner, SupervisedLink& link, FrameMonitor& frames, SessionConfig config);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Carries out `command` with `args` (an object; null counts as empty) through the command
  /// table (command_table.hpp). Throws CommandError; a result names the run state after it.
  nlohmann::json Execute(const std::string& command, const nlohmann::json& args);

  /// The names of every command with a one-line description of its arguments.
  static nlohmann::json CommandList();

  /// Everything the page shows, as one JSON object (see docs/console.md).
  nlohmann::json State() const;

  /// Trials finished since trial number `since` (exclusive), oldest first.
  nlohmann::json Trials(std::uint32_t since) const;

  /// The population as the paper's Table III, sorted and filtered by `query` (keys: sort, order,
  /// condition, action, set, limit). Throws CommandError(400) on a bad query.
  nlohmann::json Population(const nlohmann::json& query) const;

  /// Population files in the population directory.
  nlohmann::json PopulationFiles() const;

  /// A counter that grows whenever the state changes.
  std::uint64_t version() const;

  /// Waits at most `timeout` for version() to pass `seen`; returns the current version.
  std::uint64_t WaitForChange(std::uint64_t seen, std::chrono::milliseconds timeout);

  /// Ends the learning loop (the destructor calls it). Wakes every WaitForChange().
  void Shutdown();

  // The commands, with their arguments read (the command table calls them). Each throws
  // CommandError when the state does not allow it, and returns the answer's JSON.
  nlohmann::json Start();
  nlohmann::json Pause();
  nlohmann::json SingleStep();
  nlohmann::json Stop();
  nlohmann::json SetMode(RunMode mode);
  nlohmann::json SetStrategy(controller::ExploreStrategy strategy);
  /// The rates to change; the others are kept.
  struct RatesUpdate {
    std::optional<double> beta_p;
    std::optional<double> beta_eps;
    std::optional<double> beta_f;
  };
  nlohmann::json SetRates(const RatesUpdate& update);
  nlohmann::json MoveHead(double yaw_rad, double pitch_rad);
  nlohmann::json StepHead(msg::Direction direction);
  nlohmann::json ResetHead();
  nlohmann::json EmergencyStop();
  nlohmann::json Release();
  nlohmann::json ChangeEnvironment(EnvironmentRequest request);
  nlohmann::json ConfirmChange();
  nlohmann::json SavePopulation(const std::string& name, bool overwrite);
  nlohmann::json LoadPopulation(const std::string& name);

  const SessionConfig& config() const { return config_; }

 private:
  void Loop();
  void StepOnce(std::unique_lock<std::mutex>& learner_lock);
  std::unique_lock<std::mutex> LockLearner();
  void RefreshSnapshot(bool with_population);
  void Bump();

  nlohmann::json SendManual(const ManualMove& move);
  void CheckNotRunning(const char* doing) const;  // with mutex_ held
  msg::HeadPose CurrentPose() const;

  Learner& learner_;
  SupervisedLink& link_;
  FrameMonitor& frames_;
  const SessionConfig config_;
  const PopulationStore store_;

  // Lock order: learner_mutex_ before mutex_, never the other way.
  std::mutex learner_mutex_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;     // the loop: run state or pending steps changed
  std::condition_variable changed_;  // viewers: version_ grew
  bool quit_ = false;
  RunState run_state_ = RunState::kIdle;
  int pending_steps_ = 0;
  bool stepping_ = false;     // the loop is inside a step
  bool abort_trial_ = false;  // the open trial must be closed before the next step
  std::uint64_t version_ = 1;

  std::uint64_t attempts_ = 0;  // steps tried, answered or not
  SessionSnapshot view_;        // for the viewers, guarded by mutex_

  std::thread thread_;
};

}  // namespace naoxcs::console
