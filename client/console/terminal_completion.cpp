#include "client/console/terminal_completion.hpp"

#include <algorithm>
#include <sstream>

#include "client/console/command_table.hpp"
#include "client/console/environment_request.hpp"

namespace naoxcs::console {

namespace {

using Words = std::vector<std::string>;

const Words kModes = {"explore", "exploit", "alternate", "paper"};
const Words kStrategies = {"uniform", "semi-uniform", "consistent"};
const Words kDirections = {"up", "right", "down", "left"};
const Words kSorts = {"id",    "condition", "action",     "prediction",
                      "error", "fitness",   "experience", "numerosity"};

// The values a key takes, where they are a known few.
Words ValuesOf(const std::string& command, const std::string& key, const CompletionWords& words) {
  if (key == "mode") return kModes;
  if (key == "strategy") return kStrategies;
  if (key == "direction" || (command == "population" && key == "action")) return kDirections;
  if (key == "scenario") return words.scenarios;
  if (command == "load" && key == "name") return words.files;
  if (key == "overwrite") return {"true", "false"};
  if (command == "population") {
    if (key == "sort") return kSorts;
    if (key == "order") return {"asc", "desc"};
    if (key == "set") return {"M", "A", "all"};
  }
  if (command == "change" && key == "kind") {
    Words kinds;
    for (const ChangeKind& kind : ChangeKinds()) kinds.emplace_back(kind.name);
    return kinds;
  }
  return {};
}

// What the words after `command` may be, given the complete words typed so far.
Words ArgumentWords(const std::string& command, const Words& typed, const CompletionWords& words) {
  Words out;
  const auto flags = [&](const Words& f) { out.insert(out.end(), f.begin(), f.end()); };
  if (command == "state" || command == "files" || command == "commands") flags({"--json"});
  if (command == "trials") flags({"--all", "--json", "since="});
  if (command == "population") {
    flags({"--all", "--json", "sort=", "order=", "condition=", "action=", "set=", "limit="});
  }
  const ConsoleCommand* found = FindConsoleCommand(command);
  if (found == nullptr) return out;
  std::size_t position = 0;
  for (const std::string& word : typed) {
    if (word.find('=') == std::string::npos && word.rfind("--", 0) != 0) ++position;
  }
  Words positional = found->positional;
  Words keys = found->keys.value_or(Words{});
  if (command == "change" && !typed.empty()) {
    for (const ChangeKind& kind : ChangeKinds()) {
      if (kind.name != typed.front()) continue;
      positional = {"kind"};
      positional.insert(positional.end(), kind.args.begin(), kind.args.end());
      keys = kind.args;
    }
  }
  // A key given already, by name or by position, is not offered again.
  Words given(positional.begin(), positional.begin() + static_cast<std::ptrdiff_t>(
                                                           std::min(position, positional.size())));
  for (const std::string& word : typed) {
    if (const auto eq = word.find('='); eq != std::string::npos)
      given.push_back(word.substr(0, eq));
  }
  for (const std::string& key : keys) {
    if (std::find(given.begin(), given.end(), key) == given.end()) out.push_back(key + "=");
  }
  if (position < positional.size()) {
    const Words values = ValuesOf(command, positional[position], words);
    out.insert(out.end(), values.begin(), values.end());
  }
  return out;
}

std::string CommonPrefix(const Words& words) {
  std::string prefix = words.front();
  for (const std::string& w : words) {
    std::size_t n = 0;
    while (n < prefix.size() && n < w.size() && prefix[n] == w[n]) ++n;
    prefix.resize(n);
  }
  return prefix;
}

}  // namespace

const std::vector<std::string>& TerminalQueries() {
  static const Words kQueries = {"state",    "trials", "population", "files",
                                 "commands", "status", "help",       "quit"};
  return kQueries;
}

std::vector<std::string> CompletionCandidates(const std::string& before,
                                              const CompletionWords& words) {
  Words typed;
  std::istringstream split(before);
  for (std::string w; split >> w;) typed.push_back(w);
  const bool in_word = !before.empty() && before.back() != ' ' && before.back() != '\t';
  const std::string partial = in_word ? typed.back() : std::string();
  if (in_word) typed.pop_back();

  Words pool;
  std::string lead;  // what the candidates keep in front of the value (`key=`)
  if (typed.empty()) {
    for (const ConsoleCommand& c : ConsoleCommands()) pool.emplace_back(c.name);
    pool.insert(pool.end(), TerminalQueries().begin(), TerminalQueries().end());
  } else if (const auto eq = partial.find('='); eq != std::string::npos) {
    lead = partial.substr(0, eq + 1);
    pool = ValuesOf(typed.front(), partial.substr(0, eq), words);
  } else {
    pool = ArgumentWords(typed.front(), Words(typed.begin() + 1, typed.end()), words);
  }
  Words out;
  for (const std::string& candidate : pool) {
    const std::string whole = lead + candidate;
    if (whole.rfind(partial, 0) == 0) out.push_back(whole);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Completion Complete(const std::string& before, const CompletionWords& words) {
  const Words candidates = CompletionCandidates(before, words);
  if (candidates.empty()) return {};
  const bool in_word = !before.empty() && before.back() != ' ' && before.back() != '\t';
  std::size_t typed = 0;
  if (in_word) {
    const auto start = before.find_last_of(" \t");
    typed = before.size() - (start == std::string::npos ? 0 : start + 1);
  }
  if (candidates.size() == 1) {
    const std::string& only = candidates.front();
    return {only.substr(typed) + (only.back() == '=' ? "" : " "), {}};
  }
  const std::string common = CommonPrefix(candidates);
  if (common.size() > typed) return {common.substr(typed), {}};
  return {"", candidates};
}

}  // namespace naoxcs::console
