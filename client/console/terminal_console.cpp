#include "client/console/terminal_console.hpp"

#include <charconv>
#include <map>
#include <sstream>
#include <vector>

#include "client/console/command_error.hpp"

namespace naoxcs::console {

using nlohmann::json;

namespace {

// The arguments a value without a key stands for, in order.
const std::map<std::string, std::vector<std::string>>& Positional() {
  static const std::map<std::string, std::vector<std::string>> kPositional = {
      {"mode", {"mode"}},           {"strategy", {"strategy"}}, {"head", {"yaw_rad", "pitch_rad"}},
      {"head-step", {"direction"}}, {"save", {"name"}},         {"load", {"name"}},
      {"trials", {"since"}},
  };
  return kPositional;
}

// The positional arguments of `change` depend on its kind.
std::vector<std::string> ChangePositional(const std::string& kind) {
  if (kind == "scenario") return {"kind", "scenario"};
  if (kind == "move-target") return {"kind", "yaw_rad", "pitch_rad"};
  if (kind == "target-at-pixel") return {"kind", "x", "y"};
  if (kind == "rotate-body") return {"kind", "yaw_rad"};
  if (kind == "randomize") return {"kind", "seed"};
  return {"kind"};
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

const char* kHelp =
    "commands (same as POST /api/command/<name>):\n"
    "  start | pause | step | stop\n"
    "  mode explore|exploit|alternate|paper      strategy uniform|semi-uniform|consistent\n"
    "  rates beta_p=0.8 [beta_eps=0.2] [beta_f=0.2]\n"
    "  head YAW PITCH | head-step up|right|down|left | head-reset\n"
    "  emergency-stop | release\n"
    "  change scenario NAME | change move-target YAW PITCH | change target-at-pixel X Y\n"
    "  change rotate-body YAW | change randomize [SEED] | confirm-change\n"
    "  save NAME [overwrite=true] | load NAME\n"
    "queries: state | trials [SINCE] | population [sort=fitness] [order=desc] [condition=1#]\n"
    "         [action=up] [set=M|A] [limit=N] | files | commands | help | quit\n";

}  // namespace

std::pair<std::string, json> TerminalConsole::Parse(const std::string& line) {
  std::istringstream words(line);
  std::string name;
  words >> name;
  json args = json::object();
  std::vector<std::string> positional;
  if (auto it = Positional().find(name); it != Positional().end()) positional = it->second;
  std::size_t next = 0;
  std::string word;
  while (words >> word) {
    const auto eq = word.find('=');
    if (eq != std::string::npos) {
      if (eq == 0) throw CommandError(400, "argument '" + word + "' has no name before '='");
      args[word.substr(0, eq)] = ParseValue(word.substr(eq + 1));
      continue;
    }
    if (name == "change" && next == 0) positional = ChangePositional(word);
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
      out << kHelp;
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
