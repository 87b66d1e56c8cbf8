#include "common/cli_checks.hpp"

#include <sys/stat.h>

#include <cmath>
#include <cstdlib>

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

}  // namespace naoxcs::cli
