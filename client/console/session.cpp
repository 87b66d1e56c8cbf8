#include "client/console/session.hpp"

#include <exception>
#include <utility>

#include "client/console/command_args.hpp"
#include "client/console/command_error.hpp"
#include "client/console/command_table.hpp"
#include "client/console/connection_report.hpp"
#include "client/console/population_query.hpp"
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
      store_(config_.population_dir) {
  config_.Validate();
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
      StepOnce(learner_lock);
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
void Session::StepOnce(std::unique_lock<std::mutex>& /*learner_lock*/) {
  std::optional<StepReport> report;
  std::string error;
  try {
    report = learner_.Step();
  } catch (const client::LinkError& e) {
    error = std::string("the robot did not answer: ") + e.what();
  } catch (const std::exception& e) {
    error = std::string("the learning step failed: ") + e.what();
  }
  bool refresh_population = false;
  {
    std::lock_guard lock(mutex_);
    if (report) {
      view_.RecordStep(std::move(*report), config_.max_trials_kept);
      refresh_population =
          run_state_ != RunState::kRunning ||
          std::chrono::steady_clock::now() - view_.population_at >= kPopulationRefresh;
    } else if (run_state_ == RunState::kHalted || link_.halted()) {
      // The emergency stop cut the step short: expected, and no fault of the robot's.
      pending_steps_ = 0;
      refresh_population = true;
    } else {
      NAOXCS_LOG(kWarn, "console: " << error);
      view_.last_error = error;
      // A robot that stops answering must not be driven on blindly: wait for the operator.
      if (run_state_ == RunState::kRunning) run_state_ = RunState::kPaused;
      pending_steps_ = 0;
      refresh_population = true;
    }
  }
  RefreshSnapshot(refresh_population);
  std::lock_guard lock(mutex_);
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

json Session::SetMode(RunMode mode) {
  std::unique_lock learner_lock = LockLearner();
  learner_.SetMode(mode);
  RefreshSnapshot(false);
  return {{"ok", true}, {"mode", ToString(mode)}};
}

json Session::SetStrategy(controller::ExploreStrategy strategy) {
  std::unique_lock learner_lock = LockLearner();
  learner_.SetStrategy(strategy);
  RefreshSnapshot(false);
  return {{"ok", true}, {"strategy", controller::ToString(strategy)}};
}

json Session::SetRates(const RatesUpdate& update) {
  std::unique_lock learner_lock = LockLearner();
  controller::LearningRates rates = learner_.learning_rates();
  rates.prediction = update.beta_p.value_or(rates.prediction);
  rates.error = update.beta_eps.value_or(rates.error);
  rates.fitness = update.beta_f.value_or(rates.fitness);
  ParseArgument([&] { learner_.SetLearningRates(rates); });
  RefreshSnapshot(false);
  return {{"ok", true}, {"rates", ToJson(rates)}};
}

json Session::SendManual(const ManualMove& move) {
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

msg::HeadPose Session::CurrentPose() const {
  if (auto state = link_.LatestHeadState()) return state->pose;
  if (auto frame = frames_.latest()) return frame->pose;
  return {};
}

json Session::MoveHead(double yaw_rad, double pitch_rad) {
  return SendManual(ManualMove::To(yaw_rad, pitch_rad, config_));
}

json Session::StepHead(msg::Direction direction) {
  return SendManual(ManualMove::Step(direction, CurrentPose(), config_));
}

json Session::ResetHead() {
  return SendManual(ManualMove::Reset(config_));
}

json Session::EmergencyStop() {
  // The halt goes out first, before any lock another thread may hold for a whole step.
  const auto start = std::chrono::steady_clock::now();
  std::optional<msg::HeadState> state = link_.Halt(config_.halt_timeout);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  {
    std::lock_guard lock(mutex_);
    run_state_ = RunState::kHalted;
    pending_steps_ = 0;
    abort_trial_ = true;
    NAOXCS_LOG(kWarn, "console: emergency stop engaged");
    Bump();
  }
  wake_.notify_all();
  json result = {{"ok", true}, {"halt_answered", state.has_value()}, {"halt_ms", ms}};
  if (state) result["pose"] = ToJson(state->pose);
  return result;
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

json Session::ChangeEnvironment(EnvironmentRequest request) {
  const msg::ServerStatus status = request.Send(link_, frames_, config_);
  if (status.last_change_outcome == msg::ChangeOutcome::kApplied) {
    std::unique_lock learner_lock = LockLearner();
    learner_.EnvironmentChanged();
    RefreshSnapshot(false);
  }
  {
    std::lock_guard lock(mutex_);
    request.Record(status, view_.environment);
    Bump();
  }
  return EnvironmentRequest::Answer(status);
}

json Session::ConfirmChange() {
  {
    std::lock_guard lock(mutex_);
    if (!view_.environment.awaiting_confirmation && !view_.framework.change_request) {
      throw CommandError(409, "no environment change is waiting to be confirmed");
    }
  }
  std::unique_lock learner_lock = LockLearner();
  learner_.EnvironmentChanged();
  RefreshSnapshot(false);
  std::lock_guard lock(mutex_);
  view_.environment.awaiting_confirmation = false;
  view_.environment.outcome = "confirmed";
  Bump();
  return {{"ok", true}};
}

json Session::SavePopulation(const std::string& name, bool overwrite) {
  const std::filesystem::path path = store_.PathFor(name);
  std::string text;
  std::size_t classifiers = 0;
  {
    std::unique_lock learner_lock = LockLearner();
    text = PopulationStore::Serialize(learner_);
    classifiers = learner_.Population().size();
  }
  store_.Save(path, overwrite, text);
  std::lock_guard lock(mutex_);
  view_.last_saved = path.filename().string();
  Bump();
  return PopulationStore::Answer(path, classifiers);
}

json Session::LoadPopulation(const std::string& name) {
  const std::filesystem::path path = store_.PathFor(name);
  {
    std::lock_guard lock(mutex_);
    CheckNotRunning("loading a population");
  }
  store_.CheckExists(path);
  std::unique_lock learner_lock = LockLearner();
  PopulationStore::LoadInto(learner_, path);
  RefreshSnapshot(true);
  std::lock_guard lock(mutex_);
  view_.last_loaded = path.filename().string();
  Bump();
  return PopulationStore::Answer(path, view_.population.size());
}

json Session::State() const {
  std::lock_guard lock(mutex_);
  json s = view_.ToJson(config_);
  s["version"] = version_;
  s["run_state"] = ToString(run_state_);
  s["halted"] = run_state_ == RunState::kHalted;
  s["head"] = HeadReport(link_, frames_);
  s["connection"] =
      ConnectionReport(link_, frames_, config_, run_state_ == RunState::kRunning, view_.last_error);
  return s;
}

json Session::Trials(std::uint32_t since) const {
  std::lock_guard lock(mutex_);
  return view_.Trials(since);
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
