#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "client/console/frame_monitor.hpp"
#include "client/console/session_config.hpp"
#include "client/console/supervised_link.hpp"

namespace naoxcs::console {

/// The state's "connection": the server, the frames, the link's figures and the warnings the
/// page shows. `running` says the learner is stepping (frames are then expected even from a
/// lockstep robot); `last_error` is the session's newest error, empty for none. Never waits for
/// the robot.
nlohmann::json ConnectionReport(SupervisedLink& link, const FrameMonitor& frames,
                                const SessionConfig& config, bool running,
                                const std::string& last_error);

/// The state's "world", as the server's status names it: {scenario, photo, photo_file, label}.
/// "scenario" is the sim's current scenario (empty when the backend has none or no status came);
/// a photograph world is the scenario "world-image" (msg::kWorldImageScenario), optionally
/// followed by ":" and the photograph's file, and "photo" is then true. "label" is what the page
/// shows: the scenario's name, "photo" with its file when known, or "unknown".
nlohmann::json WorldReport(SupervisedLink& link);

/// The state's "head": the link's newest head state, else the newest frame's pose, else null.
nlohmann::json HeadReport(SupervisedLink& link, const FrameMonitor& frames);

}  // namespace naoxcs::console
