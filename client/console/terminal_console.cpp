#include "client/console/terminal_console.hpp"

#include <charconv>
#include <sstream>
#include <vector>

#include "client/console/command_error.hpp"
#include "client/console/command_table.hpp"
#include "client/console/environment_request.hpp"
#include "client/console/line_editor.hpp"
#include "client/console/terminal_completion.hpp"
#include "client/console/terminal_table.hpp"
#include "client/console/trial_log.hpp"

namespace naoxcs::console {

using nlohmann::json;

namespace {

// The terminal's own queries (GET endpoints of the HTTP API) beside the command table: `trials N`
// is the last N.
const std::vector<std::string> kTrialsPositional = {"last"};

// The arguments a value without a key stands for, in order; `first` is the first such value
// (the kind of a `change`).
std::vector<std::string> Positional(const std::string& name, const std::string& first) {
  if (name == "trials") return kTrialsPositional;
  const ConsoleCommand* command = FindConsoleCommand(name);
  if (command == nullptr) return {};
  if (name == "change") {
    for (const ChangeKind& kind : ChangeKinds()) {
      if (kind.name != first) continue;
      std::vector<std::string> keys = {"kind"};
      keys.insert(keys.end(), kind.args.begin(), kind.args.end());
      return keys;
    }
  }
  return command->positional;
}

json ParseValue(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  std::uint64_t u = 0;
  auto [uptr, uec] = std::from_chars(text.data(), text.data() + text.size(), u);
  if (uec == std::errc() && uptr == text.data() + text.size()) return u;
  try {
    std::size_t used = 0;
    const double d = std::stod(text, &used);
    if (used == text.size()) return d;
  } catch (const std::exception&) {
  }
  return text;
}

std::string Help() {
  return "commands (same as POST /api/command/<name>):\n" + CommandHelp() +
         "queries: state | status | trials [N] [since=K] [--all] | population [sort=fitness]\n"
         "         [order=desc] [condition=1#] [action=up] [set=M|A] [limit=N] [--all] | files |\n"
         "         commands | help | quit\n"
         "--json after a query or command prints the HTTP API's JSON; TAB completes, up-arrow\n"
         "recalls (on a terminal)\n";
}

struct LineFlags {
  bool json = false;
  bool all = false;
};

// Takes the words starting with "--" out of `line`.
std::string TakeFlags(const std::string& line, LineFlags& flags) {
  std::istringstream words(line);
  std::string rest;
  for (std::string word; words >> word;) {
    if (word.rfind("--", 0) == 0) {
      if (word == "--json") {
        flags.json = true;
      } else if (word == "--all") {
        flags.all = true;
      } else {
        throw CommandError(400, "unknown option '" + word + "' (--json, --all)");
      }
      continue;
    }
    rest += (rest.empty() ? "" : " ") + word;
  }
  return rest;
}

std::uint32_t Count(const json& args, const char* key, const char* what) {
  if (!args[key].is_number_unsigned())
    throw CommandError(400, std::string(key) + " must be " + what);
  return args[key].get<std::uint32_t>();
}

}  // namespace

std::pair<std::string, json> TerminalConsole::Parse(const std::string& line) {
  std::istringstream words(line);
  std::string name;
  words >> name;
  json args = json::object();
  std::vector<std::string> positional = Positional(name, "");
  std::size_t next = 0;
  std::string word;
  while (words >> word) {
    const auto eq = word.find('=');
    if (eq != std::string::npos) {
      if (eq == 0) throw CommandError(400, "argument '" + word + "' has no name before '='");
      args[word.substr(0, eq)] = ParseValue(word.substr(eq + 1));
      continue;
    }
    if (name == "change" && next == 0) positional = Positional(name, word);
    if (next >= positional.size()) {
      throw CommandError(400, "unexpected value '" + word + "' (use key=value; 'help' lists them)");
    }
    const std::string& key = positional[next++];
    // A kind, name, scenario or direction stays text even when it looks like a number.
    const bool text_arg = key == "kind" || key == "name" || key == "scenario" ||
                          key == "direction" || key == "mode" || key == "strategy";
    args[key] = text_arg ? json(word) : ParseValue(word);
  }
  return {name, args};
}

std::string TerminalConsole::Answer(const std::string& name, json& args, bool as_json, bool all) {
  if (name == "state") return as_json ? session_.State().dump() : FormatState(session_.State());
  if (name == "status") {
    return as_json ? session_.State().dump() : FormatStatus(session_.State()) + "\n";
  }
  if (name == "trials") {
    for (const auto& [key, value] : args.items()) {
      if (key != "since" && key != "last")
        throw CommandError(400, "trials takes N, since=K and --all, not '" + key + "'");
    }
    const std::uint32_t since = args.contains("since") ? Count(args, "since", "a trial number") : 0;
    // --all: every trial of the session, from its log (the session holds only the newest).
    json trials = all ? TrialLog::ParseCsv(session_.TrialsCsv(), since) : session_.Trials(since);
    std::size_t last = as_json ? trials.size() : kDefaultTrials;
    if (args.contains("last")) last = Count(args, "last", "a number of trials");
    if (all) last = trials.size();
    const std::size_t hidden = trials.size() > last ? trials.size() - last : 0;
    trials.erase(trials.begin(), trials.begin() + static_cast<std::ptrdiff_t>(hidden));
    return as_json ? trials.dump() : FormatTrials(trials, hidden);
  }
  if (name == "population") {
    json query = json::object();
    for (const auto& [key, value] : args.items()) {
      query[key] = value.is_string() ? value.get<std::string>() : value.dump();
    }
    if (all) query.erase("limit");
    if (!as_json && !all && !query.contains("limit")) {
      query["limit"] = std::to_string(kDefaultClassifiers);
    }
    const json population = session_.Population(query);
    return as_json ? population.dump() : FormatPopulation(population);
  }
  if (name == "files") {
    return as_json ? session_.PopulationFiles().dump() : FormatFiles(session_.PopulationFiles());
  }
  if (name == "commands") return as_json ? Session::CommandList().dump() : CommandHelp();
  const json result = session_.Execute(name, args);
  return as_json ? result.dump() : FormatResult(result);
}

bool TerminalConsole::HandleLine(const std::string& line, std::ostream& out, bool* failed) {
  if (failed != nullptr) *failed = false;
  const auto first = line.find_first_not_of(" \t\r");
  if (first == std::string::npos || line[first] == '#') return true;
  LineFlags flags;
  try {
    auto [name, args] = Parse(TakeFlags(line, flags));
    if (name == "quit" || name == "exit") return false;
    if (name == "help") {
      out << Help();
    } else {
      std::string answer = Answer(name, args, json_ || flags.json, flags.all);
      if (answer.empty() || answer.back() != '\n') answer += "\n";
      out << answer;
    }
  } catch (const std::exception& e) {
    const CommandError* command = dynamic_cast<const CommandError*>(&e);
    if (json_ || flags.json) {
      out << json{{"error", e.what()}, {"status", command != nullptr ? command->status() : 500}}
                 .dump()
          << "\n";
    } else {
      out << "error: " << e.what() << "\n";
    }
    if (failed != nullptr) *failed = true;
  }
  out.flush();
  return true;
}

int TerminalConsole::Run(std::istream& in, std::ostream& out) {
  int failures = 0;
  std::string line;
  while (std::getline(in, line)) {
    bool failed = false;
    const bool go_on = HandleLine(line, out, &failed);
    if (failed) ++failures;
    if (!go_on) break;
  }
  return failures;
}

int TerminalConsole::RunEditor(std::ostream& out) {
  LineEditor::Hooks hooks;
  hooks.complete = [this](const std::string& before) {
    CompletionWords words;
    words.scenarios = session_.config().scenarios;
    try {
      for (const json& file : session_.PopulationFiles().value("files", json::array())) {
        words.files.push_back(file.value("name", std::string()));
      }
    } catch (const std::exception&) {
      // No directory yet: nothing to load.
    }
    return Complete(before, words);
  };
  hooks.status = [this] { return FormatStatus(session_.State()); };
  hooks.stopped = [this] { return stop_.load(); };
  LineEditor editor("naoxcs> ", LineEditor::DefaultHistoryFile(), std::move(hooks));
  int failures = 0;
  while (const std::optional<std::string> line = editor.ReadLine()) {
    bool failed = false;
    const bool go_on = HandleLine(*line, out, &failed);
    if (failed) ++failures;
    if (!go_on) break;
  }
  return failures;
}

}  // namespace naoxcs::console
