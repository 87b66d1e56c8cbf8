#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "client/console/api_json.hpp"
#include "client/console/session_config.hpp"
#include "common/messages.hpp"

namespace naoxcs::console {

class FrameMonitor;
class SupervisedLink;

/// One kind of environment change the `change` command takes, with its arguments after `kind`.
struct ChangeKind {
  std::string_view name;
  std::vector<std::string> args;
};

/// Every kind: scenario, move-target, target-at-pixel, rotate-body, randomize.
const std::vector<ChangeKind>& ChangeKinds();

/// An environment change the operator asks for, read from the `change` command's arguments.
struct EnvironmentRequest {
  msg::EnvironmentChange change;
  std::string words;  ///< what was asked, in words
  /// target-at-pixel: the click, as fractions of the image; AimAt() turns it into a direction.
  std::optional<std::pair<double, double>> pixel;

  /// Throws CommandError(400) naming a missing, unknown or bad argument.
  static EnvironmentRequest Parse(const nlohmann::json& args);

  /// Points a target-at-pixel request at the clicked point of the image seen from `view` (image
  /// x grows to the right, negative yaw; image y grows down, positive pitch).
  void AimAt(const msg::HeadPose& view, const SessionConfig& config);

  /// Sends the change and returns the server's answer. A target-at-pixel request is first aimed
  /// from the pose of the image the viewers see (the newest frame's, else the head's); throws
  /// CommandError 409 when there is no image yet, 503 when the server does not answer in time.
  msg::ServerStatus Send(SupervisedLink& link, const FrameMonitor& frames,
                         const SessionConfig& config);

  /// Records `status`, the server's answer to this request, in the snapshot's environment part.
  void Record(const msg::ServerStatus& status, EnvironmentJson& environment) const;

  /// The `change` command's answer {ok, outcome, detail}; throws CommandError 422 for a rejected
  /// change and 503 when the server reported no outcome.
  static nlohmann::json Answer(const msg::ServerStatus& status);
};

/// "applied", "operator-must-act", "rejected" or "unanswered".
std::string_view OutcomeName(msg::ChangeOutcome outcome);

}  // namespace naoxcs::console
