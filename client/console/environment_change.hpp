#pragma once

#include <nlohmann/json.hpp>

#include "client/console/environment_request.hpp"

namespace naoxcs::console {

class Session;

/// The `change` command: sends `request` to the server and, when the server applied it, tells
/// the learner. Answers as EnvironmentRequest::Answer() does (and throws what it throws).
nlohmann::json ChangeEnvironment(Session& session, EnvironmentRequest request);

/// The `confirm-change` command: the operator made a change the robot asked for, or one the
/// server could not make itself; the learner is told. Throws CommandError(409) when no change
/// is waiting.
nlohmann::json ConfirmChange(Session& session);

}  // namespace naoxcs::console
