#include "client/console/session.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "client/console/command_error.hpp"
#include "common/log.hpp"

namespace naoxcs::console {

using nlohmann::json;

std::string_view ToString(RunState state) {
  switch (state) {
    case RunState::kIdle:
      return "idle";
    case RunState::kRunning:
      return "running";
    case RunState::kPaused:
      return "paused";
    case RunState::kHalted:
      return "halted";
  }
  return "unknown";
}

namespace {

constexpr auto kPopulationRefresh = std::chrono::milliseconds(250);

void CheckKeys(const json& args, std::initializer_list<const char*> allowed) {
  if (!args.is_object()) throw CommandError(400, "arguments must be a JSON object");
  for (const auto& [key, value] : args.items()) {
    const bool known =
        std::any_of(allowed.begin(), allowed.end(), [&](const char* name) { return key == name; });
    if (!known) {
      std::string list;
      for (const char* name : allowed) list += std::string(list.empty() ? "" : ", ") + name;
      throw CommandError(
          400, "unknown argument '" + key + "'" +
                   (list.empty() ? " (this command takes none)" : " (expected " + list + ")"));
    }
  }
}

double GetNumber(const json& args, const char* key) {
  if (!args.contains(key)) throw CommandError(400, std::string("missing argument '") + key + "'");
  const json& v = args.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw CommandError(400, std::string("argument '") + key + "' must be a finite number");
  }
  return v.get<double>();
}

std::string GetString(const json& args, const char* key) {
  if (!args.contains(key)) throw CommandError(400, std::string("missing argument '") + key + "'");
  const json& v = args.at(key);
  if (!v.is_string())
    throw CommandError(400, std::string("argument '") + key + "' must be a string");
  return v.get<std::string>();
}

json PoseJson(const msg::HeadPose& pose) {
  return {{"yaw_rad", pose.yaw_rad}, {"pitch_rad", pose.pitch_rad}};
}

json TrialJson(const msg::LearningProgress& t) {
  return {{"trial", t.trial},
          {"exploit", t.exploit},
          {"reached_goal", t.reached_goal},
          {"steps", t.steps},
          {"payoff", t.payoff},
          {"macro_population", t.macro_population},
          {"micro_population", t.micro_population},
          {"robot_seconds", t.robot_seconds},
          {"framework_state", t.framework_state}};
}

json RowJson(const ClassifierRow& r) {
  return {{"id", r.id},
          {"condition", r.condition},
          {"action", msg::ToString(r.action)},
          {"action_bits", std::string{static_cast<char>('0' + (static_cast<int>(r.action) >> 1)),
                                      static_cast<char>('0' + (static_cast<int>(r.action) & 1))}},
          {"prediction", r.prediction},
          {"error", r.error},
          {"fitness", r.fitness},
          {"experience", r.experience},
          {"numerosity", r.numerosity},
          {"in_match_set", r.in_match_set},
          {"in_action_set", r.in_action_set}};
}

}  // namespace

Session::Session(Learner& learner, SupervisedLink& link, FrameMonitor& frames, SessionConfig config)
    : learner_(learner), link_(link), frames_(frames), config_(std::move(config)) {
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
  const Strategy strategy = learner_.strategy();
  const LearningRates rates = learner_.learning_rates();
  FrameworkView framework = learner_.framework();
  std::vector<ClassifierRow> population;
  if (with_population) population = learner_.Population();
  std::lock_guard lock(mutex_);
  mode_ = mode;
  strategy_ = strategy;
  rates_ = rates;
  framework_ = std::move(framework);
  if (with_population) {
    population_ = std::move(population);
    population_at_ = std::chrono::steady_clock::now();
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
      ++steps_total_;
      if (report->trial_ended && report->trial_result) {
        trials_.push_back(*report->trial_result);
        while (trials_.size() > config_.max_trials_kept) trials_.pop_front();
      }
      last_step_ = std::move(report);
      last_error_.clear();
      refresh_population = run_state_ != RunState::kRunning ||
                           std::chrono::steady_clock::now() - population_at_ >= kPopulationRefresh;
    } else if (run_state_ == RunState::kHalted || link_.halted()) {
      // The emergency stop cut the step short: expected, and no fault of the robot's.
      pending_steps_ = 0;
      refresh_population = true;
    } else {
      NAOXCS_LOG(kWarn, "console: " << error);
      last_error_ = error;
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
  return json::array({
      {{"command", "start"}, {"args", "{}"}, {"does", "run steps continuously"}},
      {{"command", "pause"}, {"args", "{}"}, {"does", "stop between two steps"}},
      {{"command", "step"}, {"args", "{}"}, {"does", "one step, then pause"}},
      {{"command", "stop"}, {"args", "{}"}, {"does", "pause and close the open trial"}},
      {{"command", "mode"},
       {"args", "{mode: explore|exploit|alternate|paper}"},
       {"does", "which trials run"}},
      {{"command", "strategy"},
       {"args", "{strategy: uniform|semi-uniform|consistent}"},
       {"does", "the explore strategy"}},
      {{"command", "rates"},
       {"args", "{beta_p?, beta_eps?, beta_f?: (0, 1]}"},
       {"does", "the learning rates, live"}},
      {{"command", "head"},
       {"args", "{yaw_rad, pitch_rad}"},
       {"does", "move the head there (not while running)"}},
      {{"command", "head-step"},
       {"args", "{direction: up|right|down|left}"},
       {"does", "one manual head step (not while running)"}},
      {{"command", "head-reset"}, {"args", "{}"}, {"does", "head to (0, 0) (not while running)"}},
      {{"command", "emergency-stop"}, {"args", "{}"}, {"does", "halt the head at once"}},
      {{"command", "release"}, {"args", "{}"}, {"does", "release the emergency stop"}},
      {{"command", "change"},
       {"args",
        "{kind: scenario {scenario} | move-target {yaw_rad, pitch_rad} | target-at-pixel {x, y "
        "in [0, 1]} | rotate-body {yaw_rad} | randomize {seed?}}"},
       {"does", "change the environment"}},
      {{"command", "confirm-change"}, {"args", "{}"}, {"does", "the operator made the change"}},
      {{"command", "save"},
       {"args", "{name, overwrite?: bool}"},
       {"does", "save the population in the population directory"}},
      {{"command", "load"}, {"args", "{name}"}, {"does", "load a population (not while running)"}},
  });
}

json Session::Execute(const std::string& command, const json& raw_args) {
  const json args = raw_args.is_null() ? json::object() : raw_args;
  if (!args.is_object()) throw CommandError(400, "arguments must be a JSON object");
  json result;
  if (command == "start") {
    CheckKeys(args, {});
    result = Start();
  } else if (command == "pause") {
    CheckKeys(args, {});
    result = Pause();
  } else if (command == "step") {
    CheckKeys(args, {});
    result = SingleStep();
  } else if (command == "stop") {
    CheckKeys(args, {});
    result = Stop();
  } else if (command == "mode") {
    result = SetMode(args);
  } else if (command == "strategy") {
    result = SetStrategy(args);
  } else if (command == "rates") {
    result = SetRates(args);
  } else if (command == "head") {
    result = MoveHead(args);
  } else if (command == "head-step") {
    result = StepHead(args);
  } else if (command == "head-reset") {
    CheckKeys(args, {});
    result = ResetHead();
  } else if (command == "emergency-stop") {
    CheckKeys(args, {});
    result = EmergencyStop();
  } else if (command == "release") {
    CheckKeys(args, {});
    result = Release();
  } else if (command == "change") {
    result = ChangeEnvironment(args);
  } else if (command == "confirm-change") {
    CheckKeys(args, {});
    result = ConfirmChange();
  } else if (command == "save") {
    result = SavePopulation(args);
  } else if (command == "load") {
    result = LoadPopulation(args);
  } else {
    throw CommandError(404, "unknown command '" + command + "' (GET /api/commands lists them)");
  }
  std::lock_guard lock(mutex_);
  result["run_state"] = std::string(ToString(run_state_));
  return result;
}

json Session::Start() {
  std::lock_guard lock(mutex_);
  if (run_state_ == RunState::kHalted) {
    throw CommandError(409, "the emergency stop is engaged: release it first");
  }
  run_state_ = RunState::kRunning;
  last_error_.clear();
  Bump();
  wake_.notify_all();
  return {{"ok", true}};
}

json Session::Pause() {
  std::unique_lock lock(mutex_);
  if (run_state_ == RunState::kHalted) {
    throw CommandError(409, "the emergency stop is engaged: release it first");
  }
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
    if (run_state_ == RunState::kHalted) {
      throw CommandError(409, "the emergency stop is engaged: release it first");
    }
    if (run_state_ == RunState::kRunning) {
      throw CommandError(409, "the run is going: pause it before stepping");
    }
    if (pending_steps_ >= 100) throw CommandError(409, "100 steps are already queued");
    before = steps_total_;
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
  if (attempts_ > attempts_before && steps_total_ == before && !last_error_.empty()) {
    throw CommandError(503, last_error_);
  }
  return {{"ok", true}, {"steps_total", steps_total_}};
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

json Session::SetMode(const json& args) {
  CheckKeys(args, {"mode"});
  RunMode mode{};
  try {
    mode = ParseRunMode(GetString(args, "mode"));
  } catch (const std::invalid_argument& e) {
    throw CommandError(400, e.what());
  }
  std::unique_lock learner_lock = LockLearner();
  learner_.SetMode(mode);
  RefreshSnapshot(false);
  return {{"ok", true}, {"mode", ToString(mode)}};
}

json Session::SetStrategy(const json& args) {
  CheckKeys(args, {"strategy"});
  Strategy strategy{};
  try {
    strategy = ParseStrategy(GetString(args, "strategy"));
  } catch (const std::invalid_argument& e) {
    throw CommandError(400, e.what());
  }
  std::unique_lock learner_lock = LockLearner();
  learner_.SetStrategy(strategy);
  RefreshSnapshot(false);
  return {{"ok", true}, {"strategy", ToString(strategy)}};
}

json Session::SetRates(const json& args) {
  CheckKeys(args, {"beta_p", "beta_eps", "beta_f"});
  if (args.empty()) throw CommandError(400, "give at least one of beta_p, beta_eps, beta_f");
  std::unique_lock learner_lock = LockLearner();
  LearningRates rates = learner_.learning_rates();
  for (const auto& [key, target] :
       {std::pair{"beta_p", &rates.beta_p}, std::pair{"beta_eps", &rates.beta_eps},
        std::pair{"beta_f", &rates.beta_f}}) {
    if (!args.contains(key)) continue;
    const double v = GetNumber(args, key);
    if (!(v > 0.0 && v <= 1.0)) {
      std::ostringstream text;
      text << key << " must be in (0, 1] (got " << v << ")";
      throw CommandError(400, text.str());
    }
    *target = v;
  }
  try {
    learner_.SetLearningRates(rates);
  } catch (const std::invalid_argument& e) {
    throw CommandError(400, e.what());
  }
  RefreshSnapshot(false);
  return {{"ok", true},
          {"rates",
           {{"beta_p", rates.beta_p}, {"beta_eps", rates.beta_eps}, {"beta_f", rates.beta_f}}}};
}

json Session::SendManual(msg::HeadCommand command, msg::HeadPose target) {
  if (!config_.manual_yaw.Contains(target.yaw_rad) ||
      !config_.manual_pitch.Contains(target.pitch_rad)) {
    std::ostringstream text;
    text << "head target (yaw " << target.yaw_rad << ", pitch " << target.pitch_rad
         << ") is outside the manual limits: yaw " << config_.manual_yaw.min_rad << ".."
         << config_.manual_yaw.max_rad << ", pitch " << config_.manual_pitch.min_rad << ".."
         << config_.manual_pitch.max_rad << " rad";
    throw CommandError(400, text.str());
  }
  {
    std::lock_guard lock(mutex_);
    if (run_state_ == RunState::kHalted) {
      throw CommandError(409, "the emergency stop is engaged: release it first");
    }
    if (run_state_ == RunState::kRunning) {
      throw CommandError(409, "the run is going: pause it before moving the head by hand");
    }
    // Moving the head by hand breaks the open trial's sequence of states.
    abort_trial_ = true;
  }
  std::unique_lock learner_lock = LockLearner();
  client::StepResult result;
  try {
    result = link_.Execute(command, config_.command_timeout);
  } catch (const client::LinkError& e) {
    throw CommandError(503, std::string("the robot did not answer: ") + e.what());
  }
  {
    std::lock_guard lock(mutex_);
    Bump();
  }
  if (result.state.status == msg::CommandStatus::kRejected) {
    throw CommandError(422, "the robot rejected the move: " + result.state.reason);
  }
  return {{"ok", true},
          {"pose", PoseJson(result.state.pose)},
          {"status", msg::ToString(result.state.status)}};
}

namespace {
msg::HeadPose CurrentPose(const SupervisedLink& link, const FrameMonitor& frames) {
  if (auto state = link.LatestHeadState()) return state->pose;
  if (auto frame = frames.latest()) return frame->pose;
  return {};
}
}  // namespace

json Session::MoveHead(const json& args) {
  CheckKeys(args, {"yaw_rad", "pitch_rad"});
  msg::HeadCommand command;
  command.kind = msg::HeadCommandKind::kSetAngles;
  command.target.yaw_rad = GetNumber(args, "yaw_rad");
  command.target.pitch_rad = GetNumber(args, "pitch_rad");
  command.speed_rad_per_s = config_.manual_speed_rad_per_s;
  return SendManual(command, command.target);
}

json Session::StepHead(const json& args) {
  CheckKeys(args, {"direction"});
  msg::HeadCommand command;
  command.kind = msg::HeadCommandKind::kStep;
  try {
    command.direction = ParseDirection(GetString(args, "direction"));
  } catch (const std::invalid_argument& e) {
    throw CommandError(400, e.what());
  }
  command.step_rad = config_.manual_step_rad;
  command.speed_rad_per_s = config_.manual_speed_rad_per_s;
  msg::HeadPose target = CurrentPose(link_, frames_);
  // NAO conventions: positive yaw turns left, positive pitch tilts down.
  switch (command.direction) {
    case msg::Direction::kUp:
      target.pitch_rad -= command.step_rad;
      break;
    case msg::Direction::kDown:
      target.pitch_rad += command.step_rad;
      break;
    case msg::Direction::kLeft:
      target.yaw_rad += command.step_rad;
      break;
    case msg::Direction::kRight:
      target.yaw_rad -= command.step_rad;
      break;
  }
  return SendManual(command, target);
}

json Session::ResetHead() {
  msg::HeadCommand command;
  command.kind = msg::HeadCommandKind::kReset;
  command.speed_rad_per_s = config_.manual_speed_rad_per_s;
  return SendManual(command, msg::HeadPose{});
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
  if (state) result["pose"] = PoseJson(state->pose);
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

json Session::ChangeEnvironment(const json& args) {
  if (!args.is_object() || !args.contains("kind")) {
    throw CommandError(400,
                       "missing argument 'kind' (scenario, move-target, target-at-pixel, "
                       "rotate-body or randomize)");
  }
  const std::string kind = GetString(args, "kind");
  msg::EnvironmentChange change;
  std::ostringstream words;
  if (kind == "scenario") {
    CheckKeys(args, {"kind", "scenario"});
    change.kind = msg::EnvironmentChangeKind::kScenario;
    change.scenario = GetString(args, "scenario");
    if (change.scenario.empty()) throw CommandError(400, "argument 'scenario' must not be empty");
    words << "scenario " << change.scenario;
  } else if (kind == "move-target") {
    CheckKeys(args, {"kind", "yaw_rad", "pitch_rad"});
    change.kind = msg::EnvironmentChangeKind::kMoveTarget;
    change.yaw_rad = GetNumber(args, "yaw_rad");
    change.pitch_rad = GetNumber(args, "pitch_rad");
    words << "move the target to yaw " << change.yaw_rad << ", pitch " << change.pitch_rad;
  } else if (kind == "target-at-pixel") {
    CheckKeys(args, {"kind", "x", "y"});
    const double x = GetNumber(args, "x");
    const double y = GetNumber(args, "y");
    if (x < 0.0 || x > 1.0 || y < 0.0 || y > 1.0) {
      throw CommandError(400, "x and y are fractions of the image and must be in [0, 1]");
    }
    // The click is on the image the viewers see; its pose is where the head looked.
    std::optional<msg::HeadPose> pose;
    if (auto frame = frames_.latest()) {
      pose = frame->pose;
    } else if (auto head = link_.LatestHeadState()) {
      pose = head->pose;
    }
    if (!pose) throw CommandError(409, "no camera frame yet to click on");
    // Image x grows to the right (negative yaw), image y grows down (positive pitch).
    change.kind = msg::EnvironmentChangeKind::kMoveTarget;
    change.yaw_rad = pose->yaw_rad - (x - 0.5) * config_.horizontal_fov_rad;
    change.pitch_rad = pose->pitch_rad + (y - 0.5) * config_.vertical_fov_rad;
    words << "move the target to the clicked point (yaw " << change.yaw_rad << ", pitch "
          << change.pitch_rad << ")";
  } else if (kind == "rotate-body") {
    CheckKeys(args, {"kind", "yaw_rad"});
    change.kind = msg::EnvironmentChangeKind::kRotateBody;
    change.yaw_rad = GetNumber(args, "yaw_rad");
    words << "rotate the body by " << change.yaw_rad << " rad";
  } else if (kind == "randomize") {
    CheckKeys(args, {"kind", "seed"});
    change.kind = msg::EnvironmentChangeKind::kRandomize;
    if (args.contains("seed")) {
      if (!args["seed"].is_number_unsigned()) {
        throw CommandError(400, "argument 'seed' must be a non-negative integer");
      }
      change.seed = args["seed"].get<std::uint64_t>();
    }
    words << "move the target to a random place (seed " << change.seed << ")";
  } else {
    throw CommandError(400, "unknown change kind '" + kind +
                                "' (expected scenario, move-target, target-at-pixel, "
                                "rotate-body or randomize)");
  }
  msg::ServerStatus status;
  try {
    status = link_.RequestEnvironmentChange(change, config_.change_timeout);
  } catch (const client::LinkError& e) {
    throw CommandError(503, std::string("the server did not answer the change: ") + e.what());
  }
  std::string outcome;
  switch (status.last_change_outcome) {
    case msg::ChangeOutcome::kApplied:
      outcome = "applied";
      break;
    case msg::ChangeOutcome::kOperatorMustAct:
      outcome = "operator-must-act";
      break;
    case msg::ChangeOutcome::kRejected:
      outcome = "rejected";
      break;
    case msg::ChangeOutcome::kNone:
      outcome = "unanswered";
      break;
  }
  if (status.last_change_outcome == msg::ChangeOutcome::kApplied) {
    std::unique_lock learner_lock = LockLearner();
    learner_.EnvironmentChanged();
    RefreshSnapshot(false);
  }
  {
    std::lock_guard lock(mutex_);
    ++environment_.requests;
    environment_.last_request = words.str();
    environment_.outcome = outcome;
    environment_.detail = status.last_change_detail;
    environment_.awaiting_confirmation =
        status.last_change_outcome == msg::ChangeOutcome::kOperatorMustAct;
    Bump();
  }
  if (status.last_change_outcome == msg::ChangeOutcome::kRejected) {
    throw CommandError(422, "the server rejected the change: " + status.last_change_detail);
  }
  if (status.last_change_outcome == msg::ChangeOutcome::kNone) {
    throw CommandError(503, "the server did not report an outcome for the change");
  }
  return {{"ok", true}, {"outcome", outcome}, {"detail", status.last_change_detail}};
}

json Session::ConfirmChange() {
  {
    std::lock_guard lock(mutex_);
    if (!environment_.awaiting_confirmation && !framework_.change_request) {
      throw CommandError(409, "no environment change is waiting to be confirmed");
    }
  }
  std::unique_lock learner_lock = LockLearner();
  learner_.EnvironmentChanged();
  RefreshSnapshot(false);
  std::lock_guard lock(mutex_);
  environment_.awaiting_confirmation = false;
  environment_.outcome = "confirmed";
  Bump();
  return {{"ok", true}};
}

std::filesystem::path Session::PopulationPath(const json& args) const {
  const std::string name = GetString(args, "name");
  // A plain file name: no directories, nothing hidden, nothing a shell or a URL would mangle.
  auto allowed = [](char c, bool first) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    return alnum || c == '_' || (!first && (c == '.' || c == '-'));
  };
  bool ok = !name.empty() && name.size() <= 100;
  for (std::size_t i = 0; ok && i < name.size(); ++i) ok = allowed(name[i], i == 0);
  if (!ok) {
    throw CommandError(400, "population name '" + name +
                                "' must be 1-100 letters, digits, '.', '_' or '-', not starting "
                                "with '.' or '-' (a file in the population directory)");
  }
  return config_.population_dir / name;
}

json Session::SavePopulation(const json& args) {
  CheckKeys(args, {"name", "overwrite"});
  const std::filesystem::path path = PopulationPath(args);
  bool overwrite = false;
  if (args.contains("overwrite")) {
    if (!args["overwrite"].is_boolean())
      throw CommandError(400, "'overwrite' must be true or false");
    overwrite = args["overwrite"].get<bool>();
  }
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !overwrite) {
    throw CommandError(409, "population file '" + path.filename().string() +
                                "' exists: pass overwrite=true to replace it");
  }
  std::filesystem::create_directories(config_.population_dir, ec);
  if (ec) {
    throw CommandError(500, "cannot create the population directory " +
                                config_.population_dir.string() + ": " + ec.message());
  }
  // Written beside the target and renamed over it, so a failed save never leaves half a file.
  const std::filesystem::path temp =
      config_.population_dir /
      ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()));
  std::size_t classifiers = 0;
  {
    std::unique_lock learner_lock = LockLearner();
    try {
      learner_.SavePopulation(temp);
    } catch (const std::exception& e) {
      std::filesystem::remove(temp, ec);
      throw CommandError(500, std::string("saving the population failed: ") + e.what());
    }
    classifiers = learner_.Population().size();
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw CommandError(500, "saving the population failed: cannot rename into " + path.string());
  }
  {
    std::lock_guard lock(mutex_);
    last_saved_ = path.filename().string();
    Bump();
  }
  return {{"ok", true}, {"file", path.string()}, {"classifiers", classifiers}};
}

json Session::LoadPopulation(const json& args) {
  CheckKeys(args, {"name"});
  const std::filesystem::path path = PopulationPath(args);
  {
    std::lock_guard lock(mutex_);
    if (run_state_ == RunState::kRunning) {
      throw CommandError(409, "the run is going: pause it before loading a population");
    }
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw CommandError(404, "no population file '" + path.filename().string() + "' in " +
                                config_.population_dir.string());
  }
  std::size_t classifiers = 0;
  {
    std::unique_lock learner_lock = LockLearner();
    try {
      learner_.LoadPopulation(path);
    } catch (const std::exception& e) {
      throw CommandError(422, "population file '" + path.filename().string() +
                                  "' was not loaded (the current population is kept): " + e.what());
    }
    RefreshSnapshot(true);
    std::lock_guard lock(mutex_);
    classifiers = population_.size();
    last_loaded_ = path.filename().string();
    Bump();
  }
  return {{"ok", true}, {"file", path.string()}, {"classifiers", classifiers}};
}

json Session::ConnectionJson() const {
  // Called with mutex_ held; the link's observers never wait for the robot.
  const std::optional<msg::ServerStatus> status = link_.LatestStatus();
  const bool alive = link_.ServerAlive();
  const LinkFigures link = link_.figures();
  const FrameFigures frames = frames_.figures();
  json c;
  c["backend"] = status ? status->backend : "";
  c["driver"] = status ? status->driver : "";
  c["server"] = !status ? "waiting" : (alive ? "connected" : "lost");
  c["fps"] = frames.frames_per_second;
  c["frames_seen"] = frames.frames_seen;
  c["frame_seq"] = frames.last_seq;
  c["frame_age_ms"] = frames.age_ms ? json(*frames.age_ms) : json(nullptr);
  c["latency_ms"] = link.last_latency_ms;
  c["mean_latency_ms"] = link.mean_latency_ms;
  c["commands"] = link.commands;
  c["link_errors"] = link.link_errors;
  c["last_link_error"] = link.last_error;
  const bool streaming = status && (status->capabilities & msg::kCapStreaming) != 0;
  c["streaming"] = streaming;
  c["applies_changes"] = status && (status->capabilities & msg::kCapAppliesEnvironmentChanges) != 0;
  if (status) {
    c["status"] = {{"clock_mode", msg::ToString(status->clock_mode)},
                   {"realtime_factor", status->realtime_factor},
                   {"robot_time_s", static_cast<double>(status->robot_time_ns) * 1e-9},
                   {"frames_published", status->frames_published},
                   {"commands_received", status->commands_received},
                   {"commands_rejected", status->commands_rejected},
                   {"commands_clamped", status->commands_clamped},
                   {"malformed_messages", status->malformed_messages}};
  }
  // Frames are expected when the robot streams, or while the learner is stepping a lockstep one.
  const bool expecting = streaming || run_state_ == RunState::kRunning;
  const double stall_ms = static_cast<double>(config_.frame_stall.count());
  json warnings = json::array();
  if (status && !alive) warnings.push_back("the server disappeared: waiting for it to return");
  if (!status) warnings.push_back("no server status yet: is naoxcs-server running?");
  if (expecting && (!frames.age_ms || *frames.age_ms > stall_ms)) {
    warnings.push_back(frames.age_ms ? "frames stopped: none for " +
                                           std::to_string(static_cast<long>(*frames.age_ms)) + " ms"
                                     : "no camera frame yet");
  }
  if (!last_error_.empty()) warnings.push_back(last_error_);
  c["warnings"] = warnings;
  return c;
}

json Session::State() const {
  std::lock_guard lock(mutex_);
  json s;
  s["version"] = version_;
  s["run_state"] = ToString(run_state_);
  s["halted"] = run_state_ == RunState::kHalted;
  s["mode"] = ToString(mode_);
  s["strategy"] = ToString(strategy_);
  s["rates"] = {
      {"beta_p", rates_.beta_p}, {"beta_eps", rates_.beta_eps}, {"beta_f", rates_.beta_f}};
  s["steps_total"] = steps_total_;
  json step = nullptr;
  json trial = {{"number", 0}, {"exploit", false}, {"steps", 0}};
  if (last_step_) {
    const StepReport& r = *last_step_;
    step = {{"bits", r.bits},     {"next_bits", r.next_bits}, {"action", msg::ToString(r.action)},
            {"reward", r.reward}, {"pose", PoseJson(r.pose)}, {"trial_ended", r.trial_ended}};
    trial = {{"number", r.trial}, {"exploit", r.exploit}, {"steps", r.step_in_trial}};
    trial["open"] = !r.trial_ended;
  }
  s["last_step"] = step;
  s["trial"] = trial;
  s["trials_finished"] = trials_.empty() ? 0 : trials_.back().trial;
  if (const auto head = link_.LatestHeadState()) {
    s["head"] = {{"pose", PoseJson(head->pose)},
                 {"moving", head->moving},
                 {"status", msg::ToString(head->status)},
                 {"reason", head->reason}};
  } else if (const auto frame = frames_.latest()) {
    s["head"] = {
        {"pose", PoseJson(frame->pose)}, {"moving", false}, {"status", "ok"}, {"reason", ""}};
  } else {
    s["head"] = nullptr;
  }
  json fw = {{"state", framework_.state}, {"goal_memory", nullptr}, {"change_request", nullptr}};
  if (framework_.goal_memory) {
    fw["goal_memory"] = {{"goal_bits", framework_.goal_memory->goal_bits},
                         {"steps", framework_.goal_memory->steps}};
  }
  if (framework_.change_request) fw["change_request"] = *framework_.change_request;
  s["framework"] = fw;
  std::uint32_t macro = 0;
  std::uint32_t micro = 0;
  for (const ClassifierRow& r : population_) {
    ++macro;
    micro += r.numerosity;
  }
  s["population"] = {{"macro", macro},
                     {"micro", micro},
                     {"last_saved", last_saved_},
                     {"last_loaded", last_loaded_}};
  s["environment"] = {{"requests", environment_.requests},
                      {"last_request", environment_.last_request},
                      {"outcome", environment_.outcome},
                      {"detail", environment_.detail},
                      {"awaiting_confirmation", environment_.awaiting_confirmation},
                      {"scenarios", config_.scenarios}};
  s["limits"] = {{"yaw", {config_.manual_yaw.min_rad, config_.manual_yaw.max_rad}},
                 {"pitch", {config_.manual_pitch.min_rad, config_.manual_pitch.max_rad}}};
  s["last_error"] = last_error_;
  s["connection"] = ConnectionJson();
  return s;
}

json Session::Trials(std::uint32_t since) const {
  std::lock_guard lock(mutex_);
  json out = json::array();
  for (const msg::LearningProgress& t : trials_) {
    if (t.trial > since) out.push_back(TrialJson(t));
  }
  return out;
}

json Session::Population(const json& query) const {
  static const char* kColumns[] = {"id",    "condition", "action",     "prediction",
                                   "error", "fitness",   "experience", "numerosity"};
  std::string sort = "fitness";
  bool descending = true;
  std::string condition;
  std::optional<msg::Direction> action;
  std::string set;
  std::size_t limit = 0;
  for (const auto& [key, value] : query.items()) {
    if (!value.is_string()) throw CommandError(400, "query parameter '" + key + "' must be text");
    const std::string v = value.get<std::string>();
    if (key == "sort") {
      if (std::none_of(std::begin(kColumns), std::end(kColumns),
                       [&](const char* c) { return v == c; })) {
        throw CommandError(400,
                           "cannot sort by '" + v +
                               "' (expected id, condition, action, prediction, error, fitness, "
                               "experience or numerosity)");
      }
      sort = v;
    } else if (key == "order") {
      if (v != "asc" && v != "desc") throw CommandError(400, "order must be asc or desc");
      descending = v == "desc";
    } else if (key == "condition") {
      if (v.size() > 9 || v.find_first_not_of("01#?") != std::string::npos) {
        throw CommandError(400, "condition filter '" + v +
                                    "' must be up to 9 characters of 0, 1, # (a '?' matches any)");
      }
      condition = v;
    } else if (key == "action") {
      try {
        action = ParseDirection(v);
      } catch (const std::invalid_argument& e) {
        throw CommandError(400, e.what());
      }
    } else if (key == "set") {
      if (v != "M" && v != "A" && v != "all") throw CommandError(400, "set must be M, A or all");
      set = v == "all" ? "" : v;
    } else if (key == "limit") {
      try {
        std::size_t used = 0;
        const long n = std::stol(v, &used);
        if (used != v.size() || n < 0) throw std::invalid_argument(v);
        limit = static_cast<std::size_t>(n);
      } catch (const std::exception&) {
        throw CommandError(400, "limit must be a non-negative integer (got '" + v + "')");
      }
    } else {
      throw CommandError(400, "unknown query parameter '" + key +
                                  "' (expected sort, order, condition, action, set, limit)");
    }
  }
  std::vector<ClassifierRow> rows;
  std::size_t total = 0;
  {
    std::lock_guard lock(mutex_);
    rows = population_;
  }
  total = rows.size();
  auto matches = [&](const ClassifierRow& r) {
    if (action && r.action != *action) return false;
    if (set == "M" && !r.in_match_set) return false;
    if (set == "A" && !r.in_action_set) return false;
    // The filter is a prefix pattern over the condition: '?' stands for any symbol.
    if (condition.size() > r.condition.size()) return false;
    for (std::size_t i = 0; i < condition.size(); ++i) {
      if (condition[i] != '?' && condition[i] != r.condition[i]) return false;
    }
    return true;
  };
  rows.erase(
      std::remove_if(rows.begin(), rows.end(), [&](const ClassifierRow& r) { return !matches(r); }),
      rows.end());
  auto key_less = [&](const ClassifierRow& a, const ClassifierRow& b) {
    if (sort == "id") return a.id < b.id;
    if (sort == "condition") return a.condition < b.condition;
    if (sort == "action") return a.action < b.action;
    if (sort == "prediction") return a.prediction < b.prediction;
    if (sort == "error") return a.error < b.error;
    if (sort == "experience") return a.experience < b.experience;
    if (sort == "numerosity") return a.numerosity < b.numerosity;
    return a.fitness < b.fitness;
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const ClassifierRow& a, const ClassifierRow& b) {
    return descending ? key_less(b, a) : key_less(a, b);
  });
  const std::size_t matched = rows.size();
  if (limit > 0 && rows.size() > limit) rows.resize(limit);
  json out = {{"total", total},
              {"matched", matched},
              {"sort", sort},
              {"order", descending ? "desc" : "asc"}};
  json list = json::array();
  for (const ClassifierRow& r : rows) list.push_back(RowJson(r));
  out["classifiers"] = list;
  return out;
}

json Session::PopulationFiles() const {
  json files = json::array();
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(config_.population_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || name.empty() || name[0] == '.') continue;
    files.push_back({{"name", name}, {"bytes", entry.file_size(ec)}});
  }
  std::sort(files.begin(), files.end(),
            [](const json& a, const json& b) { return a["name"] < b["name"]; });
  return {{"directory", config_.population_dir.string()}, {"files", files}};
}

}  // namespace naoxcs::console
