#include "client/console/command_table.hpp"

#include <algorithm>
#include <sstream>

#include "client/console/command_args.hpp"
#include "client/console/environment_change.hpp"
#include "client/console/learner_settings.hpp"
#include "client/console/population_commands.hpp"
#include "client/console/session.hpp"

namespace naoxcs::console {

using nlohmann::json;

namespace {

using Keys = std::vector<std::string>;

std::vector<ConsoleCommand> MakeTable() {
  return {
      {"start",
       Keys{},
       {},
       "{}",
       "run steps continuously",
       "start",
       [](Session& s, const json&) { return s.Start(); }},
      {"pause",
       Keys{},
       {},
       "{}",
       "stop between two steps",
       "pause",
       [](Session& s, const json&) { return s.Pause(); }},
      {"step",
       Keys{},
       {},
       "{}",
       "one step, then pause",
       "step",
       [](Session& s, const json&) { return s.SingleStep(); }},
      {"stop",
       Keys{},
       {},
       "{}",
       "pause and close the open trial",
       "stop",
       [](Session& s, const json&) { return s.Stop(); }},
      {"mode",
       Keys{"mode"},
       {"mode"},
       "{mode: explore|exploit|alternate|paper}",
       "which trials run",
       "mode explore|exploit|alternate|paper",
       [](Session& s, const json& a) {
         return SetMode(s, ParseArgument([&] { return ParseRunMode(GetString(a, "mode")); }));
       }},
      {"strategy",
       Keys{"strategy"},
       {"strategy"},
       "{strategy: uniform|semi-uniform|consistent}",
       "the explore strategy",
       "strategy uniform|semi-uniform|consistent",
       [](Session& s, const json& a) {
         return SetStrategy(s, ParseArgument([&] {
                              return controller::ParseExploreStrategy(GetString(a, "strategy"));
                            }));
       }},
      {"rates",
       Keys{"beta_p", "beta_eps", "beta_f"},
       {},
       "{beta_p?, beta_eps?, beta_f?: (0, 1]}",
       "the learning rates, live",
       "rates beta_p=0.8 [beta_eps=0.2] [beta_f=0.2]",
       [](Session& s, const json& a) { return SetRates(s, RatesUpdate::Parse(a)); }},
      {"head",
       Keys{"yaw_rad", "pitch_rad"},
       {"yaw_rad", "pitch_rad"},
       "{yaw_rad, pitch_rad}",
       "move the head there (not while running)",
       "head YAW PITCH",
       [](Session& s, const json& a) {
         return s.MoveHead(
             ManualMove::To(GetNumber(a, "yaw_rad"), GetNumber(a, "pitch_rad"), s.config()));
       }},
      {"head-step",
       Keys{"direction"},
       {"direction"},
       "{direction: up|right|down|left}",
       "one manual head step (not while running)",
       "head-step up|right|down|left",
       [](Session& s, const json& a) {
         const msg::Direction direction =
             ParseArgument([&] { return ParseDirection(GetString(a, "direction")); });
         return s.MoveHead(
             ManualMove::Step(direction, CurrentPose(s.link(), s.frames()), s.config()));
       }},
      {"head-reset",
       Keys{},
       {},
       "{}",
       "head to (0, 0) (not while running)",
       "head-reset",
       [](Session& s, const json&) { return s.MoveHead(ManualMove::Reset(s.config())); }},
      {"emergency-stop",
       Keys{},
       {},
       "{}",
       "halt the head at once",
       "emergency-stop",
       [](Session& s, const json&) { return s.EmergencyStop(); }},
      {"release",
       Keys{},
       {},
       "{}",
       "release the emergency stop",
       "release",
       [](Session& s, const json&) { return s.Release(); }},
      {"change",
       std::nullopt,
       {"kind"},
       "{kind: scenario {scenario} | move-target {yaw_rad, pitch_rad} | target-at-pixel {x, y "
       "in [0, 1]} | rotate-body {yaw_rad} | randomize {seed?}}",
       "change the environment",
       "change scenario NAME | move-target YAW PITCH | target-at-pixel X Y | rotate-body YAW | "
       "randomize [SEED]",
       [](Session& s, const json& a) {
         return ChangeEnvironment(s, EnvironmentRequest::Parse(a));
       }},
      {"confirm-change",
       Keys{},
       {},
       "{}",
       "the operator made the change",
       "confirm-change",
       [](Session& s, const json&) { return ConfirmChange(s); }},
      {"save",
       Keys{"name", "overwrite"},
       {"name"},
       "{name, overwrite?: bool}",
       "save the population in the population directory",
       "save NAME [overwrite=true]",
       [](Session& s, const json& a) {
         return SavePopulation(s, GetString(a, "name"), GetBool(a, "overwrite", false));
       }},
      {"load",
       Keys{"name"},
       {"name"},
       "{name}",
       "load a population (not while running)",
       "load NAME",
       [](Session& s, const json& a) { return LoadPopulation(s, GetString(a, "name")); }},
  };
}

}  // namespace

const std::vector<ConsoleCommand>& ConsoleCommands() {
  static const std::vector<ConsoleCommand> kCommands = MakeTable();
  return kCommands;
}

const ConsoleCommand* FindConsoleCommand(std::string_view name) {
  const auto& table = ConsoleCommands();
  const auto it = std::find_if(table.begin(), table.end(),
                               [&](const ConsoleCommand& c) { return c.name == name; });
  return it == table.end() ? nullptr : &*it;
}

json CommandListJson() {
  json list = json::array();
  for (const ConsoleCommand& c : ConsoleCommands()) {
    list.push_back({{"command", c.name}, {"args", c.args}, {"does", c.does}});
  }
  return list;
}

std::string CommandHelp() {
  constexpr std::size_t kColumn = 46;
  std::ostringstream out;
  for (const ConsoleCommand& c : ConsoleCommands()) {
    const std::size_t pad = c.usage.size() < kColumn ? kColumn - c.usage.size() : 2;
    out << "  " << c.usage << std::string(pad, ' ') << c.does << "\n";
  }
  return out.str();
}

}  // namespace naoxcs::console
