#pragma once

#include <dds/dds.h>

#include "common/dds/conversion.hpp"
#include "common/dds/qos.hpp"
#include "common/messages.hpp"
#include "naoxcs_topics.h"

namespace naoxcs::dds {

/// What the typed wrappers need to know about each topic: its generated C type and descriptor,
/// its name (naoxcs/<topic>) and its QoS profile. One specialization per domain message.
template <typename Message>
struct TopicTraits;

#define NAOXCS_DDS_TOPIC(Message, CType, topic_name, profile)                   \
  template <>                                                                   \
  struct TopicTraits<msg::Message> {                                            \
    using Wire = CType;                                                         \
    static constexpr const char* kName = topic_name;                            \
    static const dds_topic_descriptor_t* descriptor() { return &CType##_desc; } \
    static Qos DefaultQos() { return profile; }                                 \
  };

NAOXCS_DDS_TOPIC(CameraFrame, naoxcs_CameraFrame, "naoxcs/camera", qos::State())
NAOXCS_DDS_TOPIC(HeadState, naoxcs_HeadState, "naoxcs/head_state", qos::State())
NAOXCS_DDS_TOPIC(HeadCommand, naoxcs_HeadCommand, "naoxcs/head_command", qos::Request())
NAOXCS_DDS_TOPIC(Speech, naoxcs_Speech, "naoxcs/speech", qos::Request())
NAOXCS_DDS_TOPIC(EnvironmentChange, naoxcs_EnvironmentChange, "naoxcs/environment_change",
                 qos::Request())
NAOXCS_DDS_TOPIC(ServerStatus, naoxcs_ServerStatus, "naoxcs/server_status", qos::Status())
NAOXCS_DDS_TOPIC(LearningProgress, naoxcs_LearningProgress, "naoxcs/learning_progress",
                 qos::Progress())
NAOXCS_DDS_TOPIC(Lease, naoxcs_Lease, "naoxcs/lease", qos::Status())

#undef NAOXCS_DDS_TOPIC

}  // namespace naoxcs::dds
