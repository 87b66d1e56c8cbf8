#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace naoxcs::console {

class Session;

/// One console command: the one place its name, arguments, help and handler are written. The
/// table drives POST /api/command/<name> (Session::Execute), GET /api/commands and the
/// terminal's parsing and help.
struct ConsoleCommand {
  using Handler = std::function<nlohmann::json(Session&, const nlohmann::json&)>;

  std::string_view name;
  /// The argument names the command accepts; std::nullopt when they depend on another argument
  /// (`change`: on its kind), the handler then checks them.
  std::optional<std::vector<std::string>> keys;
  /// The arguments a terminal value without a key stands for, in order.
  std::vector<std::string> positional;
  std::string_view args;   ///< the arguments, as GET /api/commands describes them
  std::string_view does;   ///< one line
  std::string_view usage;  ///< the terminal form, e.g. "mode explore|exploit|alternate|paper"
  Handler handler;         ///< carries the command out; throws CommandError
};

/// Every console command, in the order the list and the help show them.
const std::vector<ConsoleCommand>& ConsoleCommands();

/// The command called `name`, or nullptr.
const ConsoleCommand* FindConsoleCommand(std::string_view name);

/// [{command, args, does}] for every command (GET /api/commands).
nlohmann::json CommandListJson();

/// The commands' part of the terminal help: one line a command, its usage and what it does.
std::string CommandHelp();

}  // namespace naoxcs::console
