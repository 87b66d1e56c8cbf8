#pragma once

#include <chrono>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "client/console/learner.hpp"
#include "client/link/robot_link.hpp"

namespace naoxcs::console::testing {

/// A scripted robot for the console's tests: a head that follows commands, small frames, and
/// switches to make it slow, fail, disappear or answer changes in a chosen way.
class FakeRobotLink : public client::RobotLink {
 public:
  client::StepResult Execute(msg::HeadCommand command, std::chrono::milliseconds timeout) override {
    std::chrono::milliseconds delay{};
    {
      std::lock_guard lock(mutex_);
      commands_.push_back(command);
      if (fail_)
        throw client::LinkError("fake robot: no answer within " + std::to_string(timeout.count()) +
                                " ms");
      delay = command.kind == msg::HeadCommandKind::kHalt ? std::chrono::milliseconds(0) : delay_;
    }
    if (delay.count() > 0) std::this_thread::sleep_for(delay);
    std::lock_guard lock(mutex_);
    command.seq = ++seq_;
    switch (command.kind) {
      case msg::HeadCommandKind::kStep:
        pose_ = msg::StepPose(pose_, command.direction, command.step_rad);
        break;
      case msg::HeadCommandKind::kSetAngles:
        pose_ = command.target;
        break;
      case msg::HeadCommandKind::kReset:
        pose_ = {};
        break;
      case msg::HeadCommandKind::kHalt:
        ++halts_;
        break;
    }
    client::StepResult r;
    r.state.pose = pose_;
    r.state.last_command_seq = command.seq;
    r.frame = MakeFrameLocked(command.seq);
    frame_ = r.frame;
    return r;
  }

  std::optional<msg::CameraFrame> LatestFrame() override {
    std::lock_guard lock(mutex_);
    if (streaming_ && !frozen_) frame_ = MakeFrameLocked(frame_ ? frame_->answers_command_seq : 0);
    return frame_;
  }

  void Say(const std::string& text) override {
    std::lock_guard lock(mutex_);
    said_.push_back(text);
  }

  msg::ServerStatus RequestEnvironmentChange(msg::EnvironmentChange change,
                                             std::chrono::milliseconds) override {
    std::lock_guard lock(mutex_);
    if (fail_) throw client::LinkError("fake robot: gone");
    changes_.push_back(change);
    // As the server does: an applied scenario change is the scenario its status names next.
    if (change_outcome_ == msg::ChangeOutcome::kApplied &&
        change.kind == msg::EnvironmentChangeKind::kScenario) {
      scenario_ = change.scenario;
    }
    msg::ServerStatus s = StatusLocked();
    s.last_change_seq = changes_.size();
    s.last_change_outcome = change_outcome_;
    s.last_change_detail = change_outcome_ == msg::ChangeOutcome::kRejected
                               ? "unknown scenario '" + change.scenario + "'"
                               : std::string(msg::ToString(change.kind)) + " done";
    return s;
  }

  std::optional<msg::ServerStatus> LatestStatus() override {
    std::lock_guard lock(mutex_);
    if (!has_status_) return std::nullopt;
    return StatusLocked();
  }

  bool ServerAlive() override {
    std::lock_guard lock(mutex_);
    return has_status_ && alive_;
  }

  // Switches.
  void set_fail(bool fail) {
    std::lock_guard l(mutex_);
    fail_ = fail;
  }
  void set_alive(bool alive) {
    std::lock_guard l(mutex_);
    alive_ = alive;
  }
  void set_streaming(bool streaming) {
    std::lock_guard l(mutex_);
    streaming_ = streaming;
  }
  void set_frozen(bool frozen) {
    std::lock_guard l(mutex_);
    frozen_ = frozen;
  }
  void set_delay(std::chrono::milliseconds d) {
    std::lock_guard l(mutex_);
    delay_ = d;
  }
  void set_change_outcome(msg::ChangeOutcome o) {
    std::lock_guard l(mutex_);
    change_outcome_ = o;
  }
  /// The scenario its status names (the server's msg::ServerStatus::scenario).
  void set_scenario(std::string scenario) {
    std::lock_guard l(mutex_);
    scenario_ = std::move(scenario);
  }
  void set_has_status(bool s) {
    std::lock_guard l(mutex_);
    has_status_ = s;
  }

  // Records.
  std::vector<msg::HeadCommand> commands() const {
    std::lock_guard l(mutex_);
    return commands_;
  }
  std::vector<msg::EnvironmentChange> changes() const {
    std::lock_guard l(mutex_);
    return changes_;
  }
  int halts() const {
    std::lock_guard l(mutex_);
    return halts_;
  }
  msg::HeadPose pose() const {
    std::lock_guard l(mutex_);
    return pose_;
  }

 private:
  msg::CameraFrame MakeFrameLocked(std::uint64_t answers) {
    msg::CameraFrame f;
    f.seq = ++frame_seq_;
    f.width = 32;
    f.height = 24;
    f.step_bytes = 32 * 3;
    f.pose = pose_;
    f.answers_command_seq = answers;
    f.pixels.assign(static_cast<std::size_t>(f.step_bytes) * f.height, 40);
    for (int y = 8; y < 16; ++y) {
      for (int x = 0; x < 10; ++x) f.pixels[static_cast<std::size_t>(y * 96 + x * 3 + 2)] = 230;
    }
    return f;
  }

  msg::ServerStatus StatusLocked() const {
    msg::ServerStatus s;
    s.backend = "fake";
    s.capabilities = msg::kCapSimulatedClock | msg::kCapAppliesEnvironmentChanges |
                     (streaming_ ? msg::kCapStreaming : 0u);
    s.frames_published = frame_seq_;
    s.commands_received = seq_;
    s.scenario = scenario_;
    return s;
  }

  mutable std::mutex mutex_;
  bool fail_ = false;
  bool alive_ = true;
  bool has_status_ = true;
  bool streaming_ = false;
  bool frozen_ = false;
  std::chrono::milliseconds delay_{0};
  msg::ChangeOutcome change_outcome_ = msg::ChangeOutcome::kApplied;
  std::string scenario_;
  msg::HeadPose pose_;
  std::uint64_t seq_ = 0;
  std::uint64_t frame_seq_ = 0;
  std::optional<msg::CameraFrame> frame_;
  std::vector<msg::HeadCommand> commands_;
  std::vector<msg::EnvironmentChange> changes_;
  std::vector<std::string> said_;
  int halts_ = 0;
};

/// A scripted learner: every trial is three head steps to the left; the population grows by one
/// classifier per trial; save/load use a tiny versioned text format and refuse anything else.
class FakeLearner : public Learner {
 public:
  explicit FakeLearner(client::RobotLink& link) : link_(link) {}

  StepReport Step() override {
    if (!open_) {
      open_ = true;
      ++trial_;
      step_ = 0;
      payoff_ = 0.0;
      exploit_ = mode_ == RunMode::kExploit || (mode_ == RunMode::kAlternate && trial_ % 2 == 0);
    }
    msg::HeadCommand c;
    c.kind = msg::HeadCommandKind::kStep;
    c.direction = msg::Direction::kLeft;
    client::StepResult r;
    try {
      r = link_.Execute(c, std::chrono::milliseconds(1000));
    } catch (...) {
      open_ = false;
      ++abandoned_;
      throw;
    }
    ++step_;
    StepReport s;
    s.trial = trial_;
    s.exploit = exploit_;
    s.step_in_trial = step_;
    s.bits = step_ == 3 ? "000010000" : "100000000";
    s.next_bits = s.bits;
    s.action = msg::Direction::kLeft;
    s.reward = step_ == 3 ? 1000.0 : 100.0;
    payoff_ += s.reward;
    s.pose = r.state.pose;
    if (step_ == 3) {
      open_ = false;
      s.trial_ended = true;
      ClassifierRow row;
      row.id = trial_;
      row.condition = trial_ % 2 == 0 ? "1#00#0###" : "0##00#00#";
      row.action = static_cast<msg::Direction>(trial_ % 4);
      row.prediction = 100.0 * trial_;
      row.fitness = 1.0 / trial_;
      row.numerosity = 2;
      row.in_match_set = trial_ % 2 == 0;
      row.in_action_set = trial_ % 4 == 0;
      population_.push_back(row);
      msg::LearningProgress p;
      p.trial = trial_;
      p.exploit = exploit_;
      p.reached_goal = true;
      p.steps = 3;
      p.payoff = payoff_;
      p.macro_population = static_cast<std::uint32_t>(population_.size());
      p.micro_population = p.macro_population * 2;
      p.framework_state = "learning";
      s.trial_result = p;
    }
    return s;
  }

  void AbortTrial() override {
    if (open_) ++aborted_;
    open_ = false;
  }
  void SetMode(RunMode mode) override { mode_ = mode; }
  RunMode mode() const override { return mode_; }
  void SetStrategy(controller::ExploreStrategy s) override { strategy_ = s; }
  controller::ExploreStrategy strategy() const override { return strategy_; }
  void SetLearningRates(const controller::LearningRates& r) override {
    r.Validate();  // as the controller does: the Learner contract's std::invalid_argument
    rates_ = r;
  }
  controller::LearningRates learning_rates() const override { return rates_; }
  FrameworkView framework() const override {
    FrameworkView v;
    v.state = "learning";
    if (trial_ >= 2) v.goal_memory = controller::GoalMemory{true, "000010000", 3};
    v.change_request = change_request_;
    return v;
  }
  std::vector<ClassifierRow> Population() const override { return population_; }

  void SavePopulation(std::ostream& out) const override {
    out << "fake-population 1\n" << population_.size() << "\n";
    for (const auto& r : population_) out << r.id << " " << r.condition << "\n";
    if (!out) throw std::runtime_error("cannot write the fake population");
  }

  void LoadPopulation(const std::filesystem::path& path) override {
    std::ifstream in(path);
    std::string magic;
    int version = 0;
    std::size_t n = 0;
    in >> magic >> version >> n;
    if (!in || magic != "fake-population") throw std::runtime_error("not a population file");
    if (version != 1) throw std::runtime_error("unknown version " + std::to_string(version));
    std::vector<ClassifierRow> loaded;
    for (std::size_t i = 0; i < n; ++i) {
      ClassifierRow r;
      in >> r.id >> r.condition;
      if (!in) throw std::runtime_error("truncated at classifier " + std::to_string(i));
      loaded.push_back(r);
    }
    population_ = std::move(loaded);
  }

  void EnvironmentChanged() override {
    ++changes_seen_;
    change_request_.reset();
  }

  void set_change_request(std::string text) { change_request_ = std::move(text); }
  int aborted() const { return aborted_; }
  int abandoned() const { return abandoned_; }
  int changes_seen() const { return changes_seen_; }
  std::uint32_t trial() const { return trial_; }

 private:
  client::RobotLink& link_;
  RunMode mode_ = RunMode::kPaper;
  controller::ExploreStrategy strategy_ = controller::ExploreStrategy::kConsistent;
  controller::LearningRates rates_;
  bool open_ = false;
  bool exploit_ = false;
  std::uint32_t trial_ = 0;
  std::uint32_t step_ = 0;
  double payoff_ = 0.0;
  std::vector<ClassifierRow> population_;
  std::optional<std::string> change_request_;
  int aborted_ = 0;
  int abandoned_ = 0;
  int changes_seen_ = 0;
};

/// Waits at most `timeout` for `condition`, polling; true when it held.
template <typename Condition>
bool WaitFor(Condition condition, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

}  // namespace naoxcs::console::testing
