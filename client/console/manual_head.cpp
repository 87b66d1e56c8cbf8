#include "client/console/manual_head.hpp"

#include <sstream>

#include "client/console/api_json.hpp"
#include "client/console/command_error.hpp"

namespace naoxcs::console {

ManualMove ManualMove::To(double yaw_rad, double pitch_rad, const SessionConfig& config) {
  ManualMove move;
  move.command.kind = msg::HeadCommandKind::kSetAngles;
  move.command.target.yaw_rad = yaw_rad;
  move.command.target.pitch_rad = pitch_rad;
  move.command.speed_rad_per_s = config.manual_speed_rad_per_s;
  move.target = move.command.target;
  return move;
}

ManualMove ManualMove::Step(msg::Direction direction, const msg::HeadPose& current,
                            const SessionConfig& config) {
  ManualMove move;
  move.command.kind = msg::HeadCommandKind::kStep;
  move.command.direction = direction;
  move.command.step_rad = config.manual_step_rad;
  move.command.speed_rad_per_s = config.manual_speed_rad_per_s;
  move.target = msg::StepPose(current, direction, move.command.step_rad);
  return move;
}

ManualMove ManualMove::Reset(const SessionConfig& config) {
  ManualMove move;
  move.command.kind = msg::HeadCommandKind::kReset;
  move.command.speed_rad_per_s = config.manual_speed_rad_per_s;
  return move;
}

void ManualMove::CheckLimits(const SessionConfig& config) const {
  if (config.manual_yaw.Contains(target.yaw_rad) &&
      config.manual_pitch.Contains(target.pitch_rad)) {
    return;
  }
  std::ostringstream text;
  text << "head target (yaw " << target.yaw_rad << ", pitch " << target.pitch_rad
       << ") is outside the manual limits: yaw " << config.manual_yaw.min_rad << ".."
       << config.manual_yaw.max_rad << ", pitch " << config.manual_pitch.min_rad << ".."
       << config.manual_pitch.max_rad << " rad";
  throw CommandError(400, text.str());
}

client::StepResult ManualMove::Send(client::RobotLink& link, const SessionConfig& config) const {
  try {
    return link.Execute(command, config.command_timeout);
  } catch (const client::LinkError& e) {
    throw CommandError(503, std::string("the robot did not answer: ") + e.what());
  }
}

nlohmann::json ManualMove::Answer(const client::StepResult& result) {
  if (result.state.status == msg::CommandStatus::kRejected) {
    throw CommandError(422, "the robot rejected the move: " + result.state.reason);
  }
  return {{"ok", true},
          {"pose", ToJson(result.state.pose)},
          {"status", msg::ToString(result.state.status)}};
}

}  // namespace naoxcs::console
