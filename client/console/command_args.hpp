#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace naoxcs::console {

/// Checks that `args` is an object with no key outside `allowed`; throws CommandError(400)
/// naming the unknown argument and the expected ones.
void CheckKeys(const nlohmann::json& args, const std::vector<std::string>& allowed);
void CheckKeys(const nlohmann::json& args, std::initializer_list<const char*> allowed);

/// The finite number `args[key]`; throws CommandError(400) when it is missing or not one.
double GetNumber(const nlohmann::json& args, const char* key);

/// The text `args[key]`; throws CommandError(400) when it is missing or not text.
std::string GetString(const nlohmann::json& args, const char* key);

/// `args[key]` as true/false, or `fallback` when absent; throws CommandError(400) otherwise.
bool GetBool(const nlohmann::json& args, const char* key, bool fallback);

/// Runs `parse` and turns the std::invalid_argument it throws into CommandError(400).
template <typename Parse>
auto ParseArgument(Parse parse) -> decltype(parse());

}  // namespace naoxcs::console

#include "client/console/command_error.hpp"

namespace naoxcs::console {

template <typename Parse>
auto ParseArgument(Parse parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const std::invalid_argument& e) {
    throw CommandError(400, e.what());
  }
}

}  // namespace naoxcs::console
