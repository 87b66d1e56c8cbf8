#include "client/console/session.hpp"

#include <utility>

#include "client/console/command_args.hpp"
#include "client/console/command_error.hpp"
#include "client/console/command_table.hpp"
#include "client/console/connection_report.hpp"
#include "client/console/emergency_stop.hpp"
#include "client/console/population_query.hpp"
#include "client/console/step_attempt.hpp"
#include "common/log.hpp"

namespace naoxcs::console {

using nlohmann::json;

namespace {

constexpr auto kPopulationRefresh = std::chrono::milliseconds(250);

void CheckNotHalted(RunState state) {
  if (state == RunState::kHalted) {
    throw CommandError(409, "the emergency stop is engaged: release it first");
  }
}

}  // namespace

Session::Session(Learner& learner, SupervisedLink& link, FrameMonitor& frames, SessionConfig config)
    : learner_(learner),
      link_(link),
      frames_(frames),
      config_(std::move(config)),
      store_(config_.population_dir),
      trial_log_(config_.trial_log) {
  config_.Validate();
  view_.plot = PlotHistory(config_.plot_recent_trials, config_.plot_buckets);
  {
    std::lock_guard learner_lock(learner_mutex_);
    RefreshSnapshot(true);
  }
  thread_ = std::thread([this] { Loop(); });
}

Session::~Session() {
  Shutdown();
}

void Session::Shutdown() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    ++version_;
  }
  wake_.notify_all();
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::uint64_t Session::version() const {
  std::lock_guard lock(mutex_);
  return version_;
}

std::uint64_t Session::WaitForChange(std::uint64_t seen, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return quit_ || version_ > seen; });
  return version_;
}

void Session::Bump() {
  ++version_;
  changed_.notify_all();
}

std::unique_lock<std::mutex> Session::LockLearner() {
  std::unique_lock learner_lock(learner_mutex_);
  bool abort = false;
  {
    std::lock_guard lock(mutex_);
    abort = std::exchange(abort_trial_, false);
  }
  if (abort) learner_.AbortTrial();
  return learner_lock;
}

// Called with learner_mutex_ held.
void Session::RefreshSnapshot(bool with_population) {
  const RunMode mode = learner_.mode();
  const controller::ExploreStrategy strategy = learner_.strategy();
  const controller::LearningRates rates = learner_.learning_rates();
  FrameworkView framework = learner_.framework();
  std::vector<ClassifierRow> population;
  if (with_population) population = learner_.Population();
  std::lock_guard lock(mutex_);
  if (framework.change_request && !view_.framework.change_request) {
    view_.Mark("request", *framework.change_request);
  }
  view_.mode = mode;
  view_.strategy = strategy;
  view_.rates = rates;
  view_.framework = std::move(framework);
  if (with_population) {
    view_.population = std::move(population);
    view_.population_at = std::chrono::steady_clock::now();
  }
  Bump();
}

void Session::Loop() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] {
      return quit_ || run_state_ == RunState::kRunning ||
             (pending_steps_ > 0 && run_state_ != RunState::kHalted);
    });
    if (quit_) return;
    const bool single = run_state_ != RunState::kRunning;
    if (single) --pending_steps_;
    stepping_ = true;
    lock.unlock();
    {
      std::unique_lock learner_lock = LockLearner();
      StepOnce();
    }
    lock.lock();
    stepping_ = false;
    changed_.notify_all();
    if (run_state_ == RunState::kRunning && config_.step_delay.count() > 0) {
      wake_.wait_for(lock, config_.step_delay,
                     [&] { return quit_ || run_state_ != RunState::kRunning; });
    }
  }
}

// Called with learner_mutex_ held (and mutex_ not held).
void Session::StepOnce() {
  StepAttempt attempt = StepAttempt::Run(learner_);
  bool refresh_population = true;
  {
    std::lock_guard lock(mutex_);
    if (attempt.report) {
      if (attempt.report->trial_ended && attempt.report->trial_result) {
        trial_log_.Append(*attempt.report->trial_result);
      }
      view_.RecordStep(std::move(*attempt.report), config_.max_trials_kept);
      refresh_population =
          run_state_ != RunState::kRunning ||
          std::chrono::steady_clock::now() - view_.population_at >= kPopulationRefresh;
    } else if (run_state_ == RunState::kHalted || link_.halted()) {
      // The emergency stop cut the step short: expected, and no fault of the robot's.
      pending_steps_ = 0;
    } else {
      NAOXCS_LOG(kWarn, "console: " << attempt.error);
      view_.last_error = attempt.error;
      // A robot that stops answering must not be driven on blindly: wait for the operator.
      if (run_state_ == RunState::kRunning) run_state_ = RunState::kPaused;
      pending_steps_ = 0;
    }
  }
  RefreshSnapshot(refresh_population);
  // Once learned, the paper's framework asks for the environment change and exploits on until it
  // comes: on a fast simulation that is thousands of trials a minute that say nothing. The run
  // waits for the operator instead, at the end of the trial that made the request.
  const bool asks_for_change = attempt.report && attempt.report->trial_ended &&
                               learner_.framework().change_request.has_value();
  std::lock_guard lock(mutex_);
  if (asks_for_change && run_state_ == RunState::kRunning) {
    run_state_ = RunState::kPaused;
    view_.paused_for_change = true;
  }
  ++attempts_;
  Bump();
}

json Session::CommandList() {
  return CommandListJson();
}

json Session::Execute(const std::string& name, const json& raw_args) {
  const json args = raw_args.is_null() ? json::object() : raw_args;
  if (!args.is_object()) throw CommandError(400, "arguments must be a JSON object");
  const ConsoleCommand* command = FindConsoleCommand(name);
  if (command == nullptr) {
    throw CommandError(404, "unknown command '" + name + "' (GET /api/commands lists them)");
  }
  if (command->keys) CheckKeys(args, *command->keys);
  json result = command->handler(*this, args);
  std::lock_guard lock(mutex_);
  result["run_state"] = std::string(ToString(run_state_));
  return result;
}

json Session::Start() {
  std::lock_guard lock(mutex_);
  CheckNotHalted(run_state_);
  run_state_ = RunState::kRunning;
  view_.last_error.clear();
  view_.paused_for_change = false;
  Bump();
  wake_.notify_all();
  return {{"ok", true}};
}

json Session::Pause() {
  std::unique_lock lock(mutex_);
  CheckNotHalted(run_state_);
  if (run_state_ == RunState::kRunning) run_state_ = RunState::kPaused;
  pending_steps_ = 0;
  Bump();
  wake_.notify_all();
  // Answer once the step in flight is done, so nothing moves after "paused" is reported.
  const bool settled =
      changed_.wait_for(lock, config_.command_timeout, [&] { return quit_ || !stepping_; });
  return {{"ok", true}, {"settled", settled}};
}

json Session::SingleStep() {
  std::uint64_t before = 0;
  std::uint64_t attempts_before = 0;
  {
    std::lock_guard lock(mutex_);
    CheckNotHalted(run_state_);
    CheckNotRunning("stepping");
    if (pending_steps_ >= 100) throw CommandError(409, "100 steps are already queued");
    before = view_.steps_total;
    attempts_before = attempts_ + static_cast<std::uint64_t>(pending_steps_);
    ++pending_steps_;
    run_state_ = RunState::kPaused;
    Bump();
  }
  wake_.notify_all();
  // Answer with the step's outcome when it comes quickly; a slow robot answers via the state.
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, config_.command_timeout,
                    [&] { return quit_ || attempts_ > attempts_before; });
  if (attempts_ > attempts_before && view_.steps_total == before && !view_.last_error.empty()) {
    throw CommandError(503, view_.last_error);
  }
  return {{"ok", true}, {"steps_total", view_.steps_total}};
}

json Session::Stop() {
  {
    std::lock_guard lock(mutex_);
    if (run_state_ != RunState::kHalted) run_state_ = RunState::kIdle;
    pending_steps_ = 0;
    abort_trial_ = true;
    Bump();
  }
  wake_.notify_all();
  {
    // LockLearner waits for the step in flight, then closes the trial.
    std::unique_lock learner_lock = LockLearner();
    RefreshSnapshot(true);
  }
  return {{"ok", true}};
}

void Session::CheckNotRunning(const char* doing) const {
  if (run_state_ == RunState::kRunning) {
    throw CommandError(409, std::string("the run is going: pause it before ") + doing);
  }
}

void Session::RequireNotRunning(const char* doing) const {
  std::lock_guard lock(mutex_);
  CheckNotRunning(doing);
}

void Session::UseLearner(const std::function<void(Learner&)>& use, bool with_population) {
  std::unique_lock learner_lock = LockLearner();
  use(learner_);
  RefreshSnapshot(with_population);
}

void Session::ReadView(const std::function<void(const SessionSnapshot&)>& read) const {
  std::lock_guard lock(mutex_);
  read(view_);
}

void Session::UpdateView(const std::function<void(SessionSnapshot&)>& update) {
  std::lock_guard lock(mutex_);
  update(view_);
  Bump();
}

json Session::MoveHead(const ManualMove& move) {
  move.CheckLimits(config_);
  {
    std::lock_guard lock(mutex_);
    CheckNotHalted(run_state_);
    CheckNotRunning("moving the head by hand");
    // Moving the head by hand breaks the open trial's sequence of states.
    abort_trial_ = true;
  }
  std::unique_lock learner_lock = LockLearner();
  const client::StepResult result = move.Send(link_, config_);
  {
    std::lock_guard lock(mutex_);
    Bump();
  }
  return ManualMove::Answer(result);
}

json Session::EmergencyStop() {
  // The halt goes out first, before any lock another thread may hold for a whole step.
  const console::EmergencyStop halt = console::EmergencyStop::Send(link_, config_.halt_timeout);
  {
    std::lock_guard lock(mutex_);
    run_state_ = RunState::kHalted;
    pending_steps_ = 0;
    abort_trial_ = true;
    NAOXCS_LOG(kWarn, "console: emergency stop engaged");
    Bump();
  }
  wake_.notify_all();
  return halt.Answer();
}

json Session::Release() {
  std::lock_guard lock(mutex_);
  if (run_state_ != RunState::kHalted) {
    throw CommandError(409, "the emergency stop is not engaged");
  }
  link_.Release();
  run_state_ = RunState::kPaused;
  Bump();
  return {{"ok", true}};
}

json Session::State() const {
  std::lock_guard lock(mutex_);
  json s = view_.ToJson(config_);
  s["version"] = version_;
  s["run_state"] = ToString(run_state_);
  s["halted"] = run_state_ == RunState::kHalted;
  s["head"] = HeadReport(link_, frames_);
  json world = WorldReport(link_);
  world["optimal_steps"] = nullptr;
  if (!view_.world_altered && !world["photo"].get<bool>()) {
    const auto known = config_.optimal_steps.find(world["scenario"].get<std::string>());
    if (known != config_.optimal_steps.end()) world["optimal_steps"] = known->second;
  }
  s["world"] = world;
  s["connection"] =
      ConnectionReport(link_, frames_, config_, run_state_ == RunState::kRunning, view_.last_error);
  return s;
}

json Session::Trials(std::uint32_t since) const {
  std::lock_guard lock(mutex_);
  return view_.Trials(since);
}

json Session::PlotHistoryJson() const {
  std::lock_guard lock(mutex_);
  return view_.plot.ToJson();
}

std::string Session::TrialsCsv() {
  return trial_log_.Csv();
}

json Session::Population(const json& query) const {
  const PopulationQuery parsed = PopulationQuery::Parse(query);
  std::vector<ClassifierRow> rows;
  {
    std::lock_guard lock(mutex_);
    rows = view_.population;
  }
  return QueryPopulation(std::move(rows), parsed);
}

json Session::PopulationFiles() const {
  return store_.Files();
}

}  // namespace naoxcs::console
