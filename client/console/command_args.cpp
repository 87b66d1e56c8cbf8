#include "client/console/command_args.hpp"

#include <algorithm>
#include <cmath>

namespace naoxcs::console {

using nlohmann::json;

void CheckKeys(const json& args, const std::vector<std::string>& allowed) {
  if (!args.is_object()) throw CommandError(400, "arguments must be a JSON object");
  for (const auto& [key, value] : args.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
    throw CommandError(
        400,
        "unknown argument '" + key + "'" +
            (list.empty() ? " (this command takes none)" : " (expected " + list + ")"),
        key);
  }
}

void CheckKeys(const json& args, std::initializer_list<const char*> allowed) {
  CheckKeys(args, std::vector<std::string>(allowed.begin(), allowed.end()));
}

double GetNumber(const json& args, const char* key) {
  if (!args.contains(key)) {
    throw CommandError(400, std::string("missing argument '") + key + "'", key);
  }
  const json& v = args.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw CommandError(400, std::string("argument '") + key + "' must be a finite number", key);
  }
  return v.get<double>();
}

std::string GetString(const json& args, const char* key) {
  if (!args.contains(key)) {
    throw CommandError(400, std::string("missing argument '") + key + "'", key);
  }
  const json& v = args.at(key);
  if (!v.is_string()) {
    throw CommandError(400, std::string("argument '") + key + "' must be a string", key);
  }
  return v.get<std::string>();
}

bool GetBool(const json& args, const char* key, bool fallback) {
  if (!args.contains(key)) return fallback;
  if (!args.at(key).is_boolean()) {
    throw CommandError(400, std::string("'") + key + "' must be true or false", key);
  }
  return args.at(key).get<bool>();
}

}  // namespace naoxcs::console
