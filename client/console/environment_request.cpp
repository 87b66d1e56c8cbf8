#include "client/console/environment_request.hpp"

#include <sstream>

#include "client/console/command_args.hpp"
#include "client/console/command_error.hpp"
#include "client/console/frame_monitor.hpp"
#include "client/console/supervised_link.hpp"

namespace naoxcs::console {

using nlohmann::json;

namespace {

const char* kKindsText = "scenario, move-target, target-at-pixel, rotate-body or randomize";

}  // namespace

const std::vector<ChangeKind>& ChangeKinds() {
  static const std::vector<ChangeKind> kKinds = {
      {"scenario", {"scenario"}},      {"move-target", {"yaw_rad", "pitch_rad"}},
      {"target-at-pixel", {"x", "y"}}, {"rotate-body", {"yaw_rad"}},
      {"randomize", {"seed"}},
  };
  return kKinds;
}

EnvironmentRequest EnvironmentRequest::Parse(const json& args) {
  if (!args.is_object() || !args.contains("kind")) {
    throw CommandError(400, std::string("missing argument 'kind' (") + kKindsText + ")");
  }
  const std::string kind = GetString(args, "kind");
  const ChangeKind* known = nullptr;
  for (const ChangeKind& k : ChangeKinds()) {
    if (k.name == kind) known = &k;
  }
  if (known == nullptr) {
    throw CommandError(400, "unknown change kind '" + kind + "' (expected " + kKindsText + ")");
  }
  std::vector<std::string> allowed = {"kind"};
  allowed.insert(allowed.end(), known->args.begin(), known->args.end());
  CheckKeys(args, allowed);

  EnvironmentRequest r;
  msg::EnvironmentChange& change = r.change;
  std::ostringstream words;
  if (kind == "scenario") {
    change.kind = msg::EnvironmentChangeKind::kScenario;
    change.scenario = GetString(args, "scenario");
    if (change.scenario.empty())
      throw CommandError(400, "argument 'scenario' must not be empty", "scenario");
    words << "scenario " << change.scenario;
  } else if (kind == "move-target") {
    change.kind = msg::EnvironmentChangeKind::kMoveTarget;
    change.yaw_rad = GetNumber(args, "yaw_rad");
    change.pitch_rad = GetNumber(args, "pitch_rad");
    words << "move the target to yaw " << change.yaw_rad << ", pitch " << change.pitch_rad;
  } else if (kind == "target-at-pixel") {
    const double x = GetNumber(args, "x");
    const double y = GetNumber(args, "y");
    if (x < 0.0 || x > 1.0 || y < 0.0 || y > 1.0) {
      throw CommandError(400, "x and y are fractions of the image and must be in [0, 1]");
    }
    change.kind = msg::EnvironmentChangeKind::kMoveTarget;
    r.pixel = {x, y};
  } else if (kind == "rotate-body") {
    change.kind = msg::EnvironmentChangeKind::kRotateBody;
    change.yaw_rad = GetNumber(args, "yaw_rad");
    words << "rotate the body by " << change.yaw_rad << " rad";
  } else {
    change.kind = msg::EnvironmentChangeKind::kRandomize;
    if (args.contains("seed")) {
      if (!args["seed"].is_number_unsigned()) {
        throw CommandError(400, "argument 'seed' must be a non-negative integer");
      }
      change.seed = args["seed"].get<std::uint64_t>();
    }
    words << "move the target to a random place (seed " << change.seed << ")";
  }
  r.words = words.str();
  return r;
}

void EnvironmentRequest::AimAt(const msg::HeadPose& view, const SessionConfig& config) {
  if (!pixel) return;
  const auto [x, y] = *pixel;
  change.yaw_rad = view.yaw_rad - (x - 0.5) * config.horizontal_fov_rad;
  change.pitch_rad = view.pitch_rad + (y - 0.5) * config.vertical_fov_rad;
  std::ostringstream text;
  text << "move the target to the clicked point (yaw " << change.yaw_rad << ", pitch "
       << change.pitch_rad << ")";
  words = text.str();
}

std::string_view OutcomeName(msg::ChangeOutcome outcome) {
  switch (outcome) {
    case msg::ChangeOutcome::kApplied:
      return "applied";
    case msg::ChangeOutcome::kOperatorMustAct:
      return "operator-must-act";
    case msg::ChangeOutcome::kRejected:
      return "rejected";
    case msg::ChangeOutcome::kNone:
      return "unanswered";
  }
  return "unanswered";
}

msg::ServerStatus EnvironmentRequest::Send(SupervisedLink& link, const FrameMonitor& frames,
                                           const SessionConfig& config) {
  if (pixel) {
    // The click is on the image the viewers see; its pose is where the head looked.
    std::optional<msg::HeadPose> pose;
    if (auto frame = frames.latest()) {
      pose = frame->pose;
    } else if (auto head = link.LatestHeadState()) {
      pose = head->pose;
    }
    if (!pose) throw CommandError(409, "no camera frame yet to click on");
    AimAt(*pose, config);
  }
  try {
    return link.RequestEnvironmentChange(change, config.change_timeout);
  } catch (const client::LinkError& e) {
    throw CommandError(503, std::string("the server did not answer the change: ") + e.what());
  }
}

void EnvironmentRequest::Record(const msg::ServerStatus& status,
                                EnvironmentJson& environment) const {
  ++environment.requests;
  environment.last_request = words;
  environment.outcome = std::string(OutcomeName(status.last_change_outcome));
  environment.detail = status.last_change_detail;
  environment.awaiting_confirmation =
      status.last_change_outcome == msg::ChangeOutcome::kOperatorMustAct;
}

json EnvironmentRequest::Answer(const msg::ServerStatus& status) {
  if (status.last_change_outcome == msg::ChangeOutcome::kRejected) {
    throw CommandError(422, "the server rejected the change: " + status.last_change_detail);
  }
  if (status.last_change_outcome == msg::ChangeOutcome::kNone) {
    throw CommandError(503, "the server did not report an outcome for the change");
  }
  return {{"ok", true},
          {"outcome", OutcomeName(status.last_change_outcome)},
          {"detail", status.last_change_detail}};
}

}  // namespace naoxcs::console
