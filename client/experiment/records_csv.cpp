#include "client/experiment/records_csv.hpp"

#include <charconv>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace naoxcs::experiment {
namespace {

using controller::FrameworkState;
using controller::TrialKind;
using controller::TrialOutcome;

// Files written before reset_seconds was recorded have the first 16 columns only.
constexpr const char* kTrialsHeader16 =
    "trial,kind,state,outcome,steps,payoff,goal_input,macro_population,micro_population,"
    "robot_seconds,environment_changed,scenario,trials_since_change,beta_p,beta_eps,beta_f";
const std::string kTrialsHeader = std::string(kTrialsHeader16) + ",reset_seconds";

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

template <typename T>
T ParseNumber(const std::string& text, const std::string& where) {
  T value{};
  if constexpr (std::is_floating_point_v<T>) {
    try {
      std::size_t used = 0;
      value = static_cast<T>(std::stod(text, &used));
      if (used == text.size()) return value;
    } catch (const std::exception&) {
    }
  } else {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc() && end == text.data() + text.size()) return value;
  }
  throw std::runtime_error(where + ": '" + text + "' is not a number");
}

template <typename E>
E ParseEnum(const std::string& text, std::initializer_list<E> values, const std::string& where) {
  for (E v : values) {
    if (controller::ToString(v) == text) return v;
  }
  throw std::runtime_error(where + ": unknown value '" + text + "'");
}

}  // namespace

std::string TrialsCsv(const std::vector<TrialRow>& rows) {
  std::ostringstream out;
  out << kTrialsHeader << "\n" << std::setprecision(10);
  for (const TrialRow& row : rows) {
    const controller::TrialRecord& r = row.record;
    out << r.trial << ',' << controller::ToString(r.kind) << ',' << controller::ToString(r.state)
        << ',' << controller::ToString(r.outcome) << ',' << r.steps << ',' << r.payoff << ','
        << r.goal_input << ',' << r.macro_population << ',' << r.micro_population << ','
        << r.robot_seconds << ',' << (r.environment_changed ? 1 : 0) << ',' << r.scenario << ','
        << row.trials_since_change << ',' << r.rates.prediction << ',' << r.rates.error << ','
        << r.rates.fitness << ',' << r.reset_seconds << "\n";
  }
  return out.str();
}

std::string StepsCsv(const std::vector<controller::StepRecord>& steps) {
  std::ostringstream out;
  out << "trial,step,kind,input,action,choice,predicted,next_input,reward,yaw_rad,pitch_rad,"
         "robot_seconds,learned,goal,boundary\n"
      << std::setprecision(10);
  for (const controller::StepRecord& s : steps) {
    out << s.trial << ',' << s.step << ',' << controller::ToString(s.kind) << ',' << s.input << ','
        << s.action << ',' << s.choice << ',' << s.predicted << ',' << s.next_input << ','
        << s.reward << ',' << s.yaw_rad << ',' << s.pitch_rad << ','
        << static_cast<double>(s.robot_time_ns) * 1e-9 << ',' << (s.learned ? 1 : 0) << ','
        << (s.goal ? 1 : 0) << ',' << (s.boundary ? 1 : 0) << "\n";
  }
  return out.str();
}

std::vector<TrialRow> ParseTrialsCsv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || (line != kTrialsHeader && line != kTrialsHeader16)) {
    throw std::runtime_error(source + ":1: not a naoxcs trials.csv (unexpected header)");
  }
  const std::size_t columns = line == kTrialsHeader ? 17 : 16;
  std::vector<TrialRow> rows;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(number);
    const std::vector<std::string> f = Split(line);
    if (f.size() != columns) {
      throw std::runtime_error(where + ": expected " + std::to_string(columns) + " fields, found " +
                               std::to_string(f.size()));
    }
    TrialRow row;
    controller::TrialRecord& r = row.record;
    r.trial = ParseNumber<std::uint32_t>(f[0], where);
    r.kind = ParseEnum(f[1], {TrialKind::kExplore, TrialKind::kExploit, TrialKind::kTest}, where);
    r.state = ParseEnum(
        f[2],
        {FrameworkState::kLearning, FrameworkState::kLearned, FrameworkState::kWaitingForChange,
         FrameworkState::kVerifying, FrameworkState::kRelearning},
        where);
    r.outcome = ParseEnum(
        f[3], {TrialOutcome::kGoal, TrialOutcome::kBoundary, TrialOutcome::kStepLimit}, where);
    r.steps = ParseNumber<std::uint32_t>(f[4], where);
    r.payoff = ParseNumber<double>(f[5], where);
    r.goal_input = f[6];
    r.macro_population = ParseNumber<std::uint32_t>(f[7], where);
    r.micro_population = ParseNumber<std::uint32_t>(f[8], where);
    r.robot_seconds = ParseNumber<double>(f[9], where);
    r.environment_changed = ParseNumber<int>(f[10], where) != 0;
    r.scenario = f[11];
    row.trials_since_change = ParseNumber<std::uint32_t>(f[12], where);
    r.rates = {ParseNumber<double>(f[13], where), ParseNumber<double>(f[14], where),
               ParseNumber<double>(f[15], where)};
    r.reset_seconds = columns == 17 ? ParseNumber<double>(f[16], where) : 0.0;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace naoxcs::experiment
