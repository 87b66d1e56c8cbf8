#include "common/cli_checks.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string_view>

namespace naoxcs::cli {

std::string FiniteNumberProblem(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return {};
  if (!std::isfinite(value)) return "'" + text + "' is not a finite number";
  return {};
}

std::string NotNegativeProblem(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first != std::string::npos && text[first] == '-') {
    return "'" + text + "' is negative; this flag takes 0 or more";
  }
  return {};
}

void AddTypeChecks(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    if (type.rfind("FLOAT", 0) == 0) {
      option->check(CLI::Validator([](std::string& v) { return FiniteNumberProblem(v); }, ""));
    } else if (type.rfind("UINT", 0) == 0) {
      option->check(CLI::Validator([](std::string& v) { return NotNegativeProblem(v); }, ""));
    }
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) AddTypeChecks(*sub);
}

CLI::Validator NonEmpty() {
  return CLI::Validator(
      [](std::string& v) { return v.empty() ? std::string("must not be empty") : std::string(); },
      "");
}

CLI::Validator RegularFile() {
  return CLI::Validator(
      [](std::string& path) {
        struct stat info {};
        if (::stat(path.c_str(), &info) != 0) return "no such file: " + path;
        if (!S_ISREG(info.st_mode)) return "not a regular file: " + path;
        return std::string();
      },
      "FILE");
}

namespace {

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The name of `names` nearest to `word`, empty when none is close: a third of the word's length
// in edits (at least one), so "consol" finds "console" but "x" finds nothing.
std::string Closest(const std::string& word, const std::vector<std::string>& names) {
  const std::size_t allowed = std::max<std::size_t>(1, word.size() / 3);
  std::string best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& name : names) {
    const std::size_t d = EditDistance(word, name);
    if (d < best_distance) {
      best = name;
      best_distance = d;
    }
  }
  return best;
}

std::vector<std::string> SubcommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (!sub->get_name().empty()) names.push_back(sub->get_name());
  }
  return names;
}

const CLI::App* Subcommand(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == name) return sub;
  }
  return nullptr;
}

// The flag `name` ("--seed", "-h") as the subcommands in `chain` (outermost first) know it;
// options of outer commands are valid further in (naoxcs programs use fallthrough).
const CLI::Option* FindFlag(const std::vector<const CLI::App*>& chain, const std::string& name) {
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    if (const CLI::Option* option = (*it)->get_option_no_throw(name)) return option;
  }
  return nullptr;
}

std::vector<std::string> FlagNames(const std::vector<const CLI::App*>& chain) {
  std::vector<std::string> names;
  for (const CLI::App* app : chain) {
    for (const CLI::Option* option : app->get_options()) {
      for (const std::string& l : option->get_lnames()) names.push_back("--" + l);
    }
  }
  return names;
}

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::string SuggestionFor(const CLI::App& app, const std::vector<std::string>& args) {
  std::vector<const CLI::App*> chain{&app};
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (word == "--") break;
    const CLI::App& current = *chain.back();
    const std::string where =
        chain.size() > 1 ? " for " + current.get_name() : std::string(" for ") + app.get_name();
    if (word.size() > 1 && word[0] == '-' && !std::isdigit(static_cast<unsigned char>(word[1]))) {
      const std::string name = word.substr(0, word.find('='));
      const CLI::Option* option = FindFlag(chain, name);
      if (!option) {
        const std::string near = word.rfind("--", 0) == 0 ? Closest(name, FlagNames(chain)) : "";
        return "unknown flag '" + name + "'" + where +
               (near.empty() ? "" : "; did you mean '" + near + "'?");
      }
      // Its value is the next word, unless given with '='.
      if (option->get_expected_min() > 0 && word.find('=') == std::string::npos) ++i;
      continue;
    }
    if (const CLI::App* sub = Subcommand(current, word)) {
      chain.push_back(sub);
      continue;
    }
    const std::vector<std::string> commands = SubcommandNames(current);
    if (!commands.empty()) {
      const std::string near = Closest(word, commands);
      return "unknown command '" + word + "'" +
             (near.empty() ? "" : "; did you mean '" + near + "'?") +
             " (commands: " + Joined(commands) + ")";
    }
  }
  return {};
}

}  // namespace naoxcs::cli
