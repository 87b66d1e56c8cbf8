#include "client/console/connection_report.hpp"

#include <optional>
#include <string>
#include <string_view>

#include "client/console/api_json.hpp"
#include "common/world_image_scenario.hpp"

namespace naoxcs::console {

using nlohmann::json;

json ConnectionReport(SupervisedLink& link, const FrameMonitor& frames, const SessionConfig& config,
                      bool running, const std::string& last_error) {
  const std::optional<msg::ServerStatus> status = link.LatestStatus();
  const bool alive = link.ServerAlive();
  const LinkFigures figures = link.figures();
  const FrameFigures seen = frames.figures();
  json c;
  c["backend"] = status ? status->backend : "";
  c["driver"] = status ? status->driver : "";
  c["server"] = !status ? "waiting" : (alive ? "connected" : "lost");
  c["fps"] = seen.frames_per_second;
  c["frames_seen"] = seen.frames_seen;
  c["frame_seq"] = seen.last_seq;
  c["frame_age_ms"] = seen.age_ms ? json(*seen.age_ms) : json(nullptr);
  c["latency_ms"] = figures.last_latency_ms;
  c["mean_latency_ms"] = figures.mean_latency_ms;
  c["commands"] = figures.commands;
  c["link_errors"] = figures.link_errors;
  c["last_link_error"] = figures.last_error;
  const bool streaming = status && (status->capabilities & msg::kCapStreaming) != 0;
  c["streaming"] = streaming;
  c["applies_changes"] = status && (status->capabilities & msg::kCapAppliesEnvironmentChanges) != 0;
  if (status) c["status"] = *status;
  // Frames are expected when the robot streams, or while the learner is stepping a lockstep one.
  const bool expecting = streaming || running;
  const double stall_ms = static_cast<double>(config.frame_stall.count());
  json warnings = json::array();
  if (status && !alive) warnings.push_back("the server disappeared: waiting for it to return");
  if (!status)
    warnings.push_back("waiting for the robot: no naoxcs-server has answered yet (is it running?)");
  if (expecting && (!seen.age_ms || *seen.age_ms > stall_ms)) {
    warnings.push_back(seen.age_ms ? "frames stopped: none for " +
                                         std::to_string(static_cast<long>(*seen.age_ms)) + " ms"
                                   : "no camera frame yet");
  }
  if (!last_error.empty()) warnings.push_back(last_error);
  c["warnings"] = warnings;
  return c;
}

json WorldReport(SupervisedLink& link) {
  const std::optional<msg::ServerStatus> status = link.LatestStatus();
  const std::string scenario = status ? status->scenario : "";
  const msg::WorldImageName world = msg::ParseWorldImageScenario(scenario);
  const bool photo = world.photo;
  const std::string& file = world.file;
  std::string label = "unknown";
  if (photo) {
    label = file.empty() ? "photo" : "photo " + file;
  } else if (!scenario.empty()) {
    label = scenario;
  }
  return {{"scenario", photo ? std::string(msg::kWorldImageScenario) : scenario},
          {"photo", photo},
          {"photo_file", file},
          {"label", label}};
}

json HeadReport(SupervisedLink& link, const FrameMonitor& frames) {
  if (const auto head = link.LatestHeadState()) {
    return HeadJson{head->pose, head->moving, std::string(msg::ToString(head->status)),
                    head->reason};
  }
  if (const auto frame = frames.latest()) return HeadJson{frame->pose, false, "ok", ""};
  return nullptr;
}

}  // namespace naoxcs::console
