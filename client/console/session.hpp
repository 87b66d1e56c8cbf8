#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "client/console/frame_monitor.hpp"
#include "client/console/learner.hpp"
#include "client/console/manual_head.hpp"
#include "client/console/population_store.hpp"
#include "client/console/run_state.hpp"
#include "client/console/session_config.hpp"
#include "client/console/session_snapshot.hpp"
#include "client/console/supervised_link.hpp"
#include "client/console/trial_log.hpp"

namespace naoxcs::console {

/// A console session: owns the learning loop on its own thread and the run's state machine
/// (idle, running, paused, halted) with its locks. The operator's commands — the same for the
/// web page and the terminal — come through the command table (command_table.hpp); those that
/// only use the learner or the snapshot live in the files named after them (learner_settings,
/// environment_change, population_commands) and reach the session through UseLearner(),
/// ReadView() and UpdateView().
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
  /// table. Throws CommandError; a result names the run state after it.
  nlohmann::json Execute(const std::string& command, const nlohmann::json& args);

  /// The names of every command with a one-line description of its arguments.
  static nlohmann::json CommandList();

  /// Everything the page shows, as one JSON object (see docs/console.md).
  nlohmann::json State() const;

  /// Trials finished since trial number `since` (exclusive), oldest first.
  nlohmann::json Trials(std::uint32_t since) const;

  /// The plots' bounded history: the newest trials in full, older ones in buckets (PlotHistory).
  nlohmann::json PlotHistoryJson() const;

  /// Every trial finished in this session as CSV, with a header (see TrialLog), oldest first;
  /// unlike Trials(), none is ever dropped.
  std::string TrialsCsv();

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

  // The state machine's commands. Each throws CommandError when the state does not allow it,
  // and returns the answer's JSON.
  nlohmann::json Start();
  nlohmann::json Pause();
  nlohmann::json SingleStep();
  nlohmann::json Stop();
  nlohmann::json EmergencyStop();
  nlohmann::json Release();
  /// A head move by hand (not while running, not while halted); it closes the open trial.
  nlohmann::json MoveHead(const ManualMove& move);

  // What the other commands use.
  /// Runs `use` on the learner once no step is in flight (an aborted trial is closed first),
  /// then refreshes the viewers' snapshot, with the population when `with_population`.
  void UseLearner(const std::function<void(Learner&)>& use, bool with_population = false);
  /// Runs `read` on the viewers' snapshot under the session's lock.
  void ReadView(const std::function<void(const SessionSnapshot&)>& read) const;
  /// Changes the viewers' snapshot under the session's lock and tells the viewers.
  void UpdateView(const std::function<void(SessionSnapshot&)>& update);
  /// Throws CommandError(409) while the run is going: "pause it before <doing>".
  void RequireNotRunning(const char* doing) const;

  const SessionConfig& config() const { return config_; }
  SupervisedLink& link() { return link_; }
  const FrameMonitor& frames() const { return frames_; }
  const PopulationStore& store() const { return store_; }

 private:
  void Loop();
  void StepOnce();
  std::unique_lock<std::mutex> LockLearner();
  void RefreshSnapshot(bool with_population);
  void Bump();
  void CheckNotRunning(const char* doing) const;  // with mutex_ held

  Learner& learner_;
  SupervisedLink& link_;
  FrameMonitor& frames_;
  const SessionConfig config_;
  const PopulationStore store_;
  TrialLog trial_log_;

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
