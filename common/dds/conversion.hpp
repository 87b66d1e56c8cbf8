#pragma once

#include "common/messages.hpp"
#include "naoxcs_topics.h"

/// Conversion between the domain messages (common/messages.hpp) and the generated C structs.
///
/// ToWire() fills a C struct that *borrows* from the message (strings and pixel buffers point into
/// it, sequences are marked not-released): it allocates nothing, is valid only while the message
/// lives unchanged, and must never be passed to a *_free function. FromWire() copies everything
/// into a new message and throws ConversionError for values the domain type cannot hold (an enum
/// out of range, an image whose size disagrees with its header). A HeadCommand's kind and direction
/// are passed through as their raw values instead, so the server can reject and answer a command
/// of unknown kind rather than drop it.
namespace naoxcs::dds {

void ToWire(const msg::CameraFrame& in, naoxcs_CameraFrame& out);
void ToWire(const msg::HeadState& in, naoxcs_HeadState& out);
void ToWire(const msg::HeadCommand& in, naoxcs_HeadCommand& out);
void ToWire(const msg::Speech& in, naoxcs_Speech& out);
void ToWire(const msg::EnvironmentChange& in, naoxcs_EnvironmentChange& out);
void ToWire(const msg::ServerStatus& in, naoxcs_ServerStatus& out);
void ToWire(const msg::LearningProgress& in, naoxcs_LearningProgress& out);
void ToWire(const msg::Lease& in, naoxcs_Lease& out);

msg::CameraFrame FromWire(const naoxcs_CameraFrame& in);
msg::HeadState FromWire(const naoxcs_HeadState& in);
msg::HeadCommand FromWire(const naoxcs_HeadCommand& in);
msg::Speech FromWire(const naoxcs_Speech& in);
msg::EnvironmentChange FromWire(const naoxcs_EnvironmentChange& in);
msg::ServerStatus FromWire(const naoxcs_ServerStatus& in);
msg::LearningProgress FromWire(const naoxcs_LearningProgress& in);
msg::Lease FromWire(const naoxcs_Lease& in);

}  // namespace naoxcs::dds

// The ROS 2 mirrors convert in the same way; declared here so the typed readers find them.
#include "common/dds/ros2_conversion.hpp"
