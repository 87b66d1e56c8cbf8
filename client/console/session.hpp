#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "client/console/frame_monitor.hpp"
#include "client/console/learner.hpp"
#include "client/console/session_config.hpp"
#include "client/console/supervised_link.hpp"

namespace naoxcs::console {

/// Where the session's run is.
enum class RunState : std::uint8_t {
  kIdle = 0,     ///< not started, or stopped
  kRunning = 1,  ///< stepping continuously
  kPaused = 2,   ///< stopped between two steps; the open trial goes on at the next step
  kHalted = 3,   ///< emergency stop engaged; nothing moves until it is released
};
std::string_view ToString(RunState state);

/// A console session: owns the learning loop on its own thread and carries out the operator's
/// commands — the same commands for the web page and the terminal.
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

  /// Carries out `command` with `args` (an object; null counts as empty). Throws CommandError.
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

  const SessionConfig& config() const { return config_; }

 private:
  void Loop();
  void StepOnce(std::unique_lock<std::mutex>& learner_lock);
  std::unique_lock<std::mutex> LockLearner();
  void RefreshSnapshot(bool with_population);
  void Bump();

  nlohmann::json Start();
  nlohmann::json Pause();
  nlohmann::json SingleStep();
  nlohmann::json Stop();
  nlohmann::json SetMode(const nlohmann::json& args);
  nlohmann::json SetStrategy(const nlohmann::json& args);
  nlohmann::json SetRates(const nlohmann::json& args);
  nlohmann::json MoveHead(const nlohmann::json& args);
  nlohmann::json StepHead(const nlohmann::json& args);
  nlohmann::json ResetHead();
  nlohmann::json EmergencyStop();
  nlohmann::json Release();
  nlohmann::json ChangeEnvironment(const nlohmann::json& args);
  nlohmann::json ConfirmChange();
  nlohmann::json SavePopulation(const nlohmann::json& args);
  nlohmann::json LoadPopulation(const nlohmann::json& args);

  nlohmann::json SendManual(msg::HeadCommand command, msg::HeadPose target);
  std::filesystem::path PopulationPath(const nlohmann::json& args) const;
  nlohmann::json ConnectionJson() const;

  Learner& learner_;
  SupervisedLink& link_;
  FrameMonitor& frames_;
  const SessionConfig config_;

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

  // Snapshot for the viewers, guarded by mutex_.
  std::optional<StepReport> last_step_;
  std::uint64_t steps_total_ = 0;
  std::uint64_t attempts_ = 0;  // steps tried, answered or not
  std::deque<msg::LearningProgress> trials_;
  RunMode mode_ = RunMode::kPaper;
  Strategy strategy_ = Strategy::kConsistent;
  LearningRates rates_;
  FrameworkView framework_;
  std::vector<ClassifierRow> population_;
  std::chrono::steady_clock::time_point population_at_;
  std::string last_error_;
  struct Environment {
    std::uint64_t requests = 0;
    std::string last_request;  // what was asked, in words
    std::string outcome;       // "applied", "operator-must-act", "rejected", "confirmed"
    std::string detail;        // the server's detail
    bool awaiting_confirmation = false;
  } environment_;
  std::string last_saved_;
  std::string last_loaded_;

  std::thread thread_;
};

}  // namespace naoxcs::console
