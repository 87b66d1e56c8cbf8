#pragma once

#include <string>
#include <string_view>

namespace naoxcs::server {

/// The discovery tag (Cyclone's `Discovery/Tag`) that the Cyclone configuration `uri` sets, after
/// expanding `${VAR}` and `${VAR:-default}` from the environment; empty when none is set. `uri`
/// has CYCLONEDDS_URI's form: a comma-separated list of `file://` URIs, file paths and inline XML
/// fragments. A file that cannot be read is skipped (Cyclone itself reports it).
std::string DiscoveryTag(std::string_view uri);

/// Throws std::runtime_error, saying why and what to use instead, when the configuration in
/// CYCLONEDDS_URI sets a discovery tag: a tagged participant never discovers an untagged ROS 2
/// node such as naoqi_driver, so the naoqi-ros2 backend would wait for a robot it cannot see.
void RequireUntaggedDiscovery();

}  // namespace naoxcs::server
