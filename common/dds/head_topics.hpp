#pragma once

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/messages.hpp"

namespace naoxcs::dds {

/// Every topic naoxcs-server and its clients meet on, created on one participant. HeadServer and
/// DdsRobotLink both build their readers and writers from it, so the list lives in one place.
struct HeadTopics {
  explicit HeadTopics(const Participant& participant)
      : camera(participant),
        state(participant),
        status(participant),
        command(participant),
        speech(participant),
        change(participant) {}

  Topic<msg::CameraFrame> camera;
  Topic<msg::HeadState> state;
  Topic<msg::ServerStatus> status;
  Topic<msg::HeadCommand> command;
  Topic<msg::Speech> speech;
  Topic<msg::EnvironmentChange> change;
};

}  // namespace naoxcs::dds
