#include "client/console/terminal_console.hpp"

#include <charconv>
#include <sstream>
#include <vector>

#include "client/console/command_error.hpp"
#include "client/console/command_table.hpp"
#include "client/console/environment_request.hpp"

namespace naoxcs::console {

using nlohmann::json;

namespace {

// The terminal's own queries (GET endpoints of the HTTP API) beside the command table.
const std::vector<std::string> kTrialsPositional = {"since"};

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
         "queries: state | trials [SINCE] | population [sort=fitness] [order=desc] [condition=1#]\n"
         "         [action=up] [set=M|A] [limit=N] | files | commands | help | quit\n";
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

bool TerminalConsole::HandleLine(const std::string& line, std::ostream& out, bool* failed) {
  if (failed != nullptr) *failed = false;
  const auto first = line.find_first_not_of(" \t\r");
  if (first == std::string::npos || line[first] == '#') return true;
  try {
    auto [name, args] = Parse(line);
    if (name == "quit" || name == "exit") return false;
    if (name == "help") {
      out << Help();
    } else if (name == "state") {
      out << session_.State().dump() << "\n";
    } else if (name == "trials") {
      std::uint32_t since = 0;
      if (args.contains("since")) {
        if (!args["since"].is_number_unsigned())
          throw CommandError(400, "since must be a trial number");
        since = args["since"].get<std::uint32_t>();
      }
      out << session_.Trials(since).dump() << "\n";
    } else if (name == "population") {
      json query = json::object();
      for (const auto& [key, value] : args.items()) {
        query[key] = value.is_string() ? value.get<std::string>() : value.dump();
      }
      out << session_.Population(query).dump() << "\n";
    } else if (name == "files") {
      out << session_.PopulationFiles().dump() << "\n";
    } else if (name == "commands") {
      out << Session::CommandList().dump() << "\n";
    } else {
      out << session_.Execute(name, args).dump() << "\n";
    }
  } catch (const CommandError& e) {
    out << "error " << e.status() << ": " << e.what() << "\n";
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

}  // namespace naoxcs::console
