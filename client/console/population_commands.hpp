#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace naoxcs::console {

class Session;

/// The `save` command: writes the learner's population to `name` in the population directory
/// (atomically; CommandError 409 when it exists and `overwrite` is false). Answers {ok, file,
/// classifiers}.
nlohmann::json SavePopulation(Session& session, const std::string& name, bool overwrite);

/// The `load` command (not while running): replaces the learner's population by the file `name`
/// of the population directory. A file that does not load is CommandError(422) and the current
/// population is kept. Answers {ok, file, classifiers}.
nlohmann::json LoadPopulation(Session& session, const std::string& name);

}  // namespace naoxcs::console
