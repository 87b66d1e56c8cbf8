#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <string>

#include "common/dds/dds_error.hpp"
#include "common/dds/entity.hpp"
#include "common/dds/match.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/partition.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/ros2_conversion.hpp"
#include "common/dds/topic.hpp"

namespace naoxcs::dds {

/// A typed writer of domain messages (and of the ROS 2 mirrors, common/dds/ros2_topics.hpp):
/// Write() converts and publishes in one call without copying the payload (the C struct borrows
/// from the message, and from a scratch buffer for messages with string sequences).
template <typename Message>
class Writer {
 public:
  using Traits = TopicTraits<Message>;

  Writer(const Participant& participant, const Topic<Message>& topic)
      : Writer(participant.handle(), topic, Traits::DefaultQos()) {}
  Writer(const Participant& participant, const Topic<Message>& topic, const Qos& qos)
      : Writer(participant.handle(), topic, qos) {}
  /// In `partition`: matches only peers in the same partition.
  Writer(const Partition& partition, const Topic<Message>& topic)
      : Writer(partition.publisher(), topic, Traits::DefaultQos()) {}
  Writer(const Partition& partition, const Topic<Message>& topic, const Qos& qos)
      : Writer(partition.publisher(), topic, qos) {}

  void Write(const Message& message) {
    typename Traits::Wire wire{};
    WireScratch scratch;
    if constexpr (requires { ToWire(message, wire, scratch); }) {
      ToWire(message, wire, scratch);
    } else {
      ToWire(message, wire);
    }
    Check(dds_write(entity_.handle(), &wire), "write " + topic_name_);
  }

  /// Readers currently matched.
  std::uint32_t matched() const {
    dds_publication_matched_status_t status{};
    Check(dds_get_publication_matched_status(entity_.handle(), &status),
          "publication matched status of " + topic_name_);
    return status.current_count;
  }

  /// Waits until at least `count` readers are matched; false if `timeout` passed first.
  bool WaitForReaders(std::uint32_t count, std::chrono::milliseconds timeout) const {
    return WaitUntil([&] { return matched() >= count; }, timeout);
  }

  dds_entity_t handle() const { return entity_.handle(); }
  const std::string& topic_name() const { return topic_name_; }

 private:
  Writer(dds_entity_t parent, const Topic<Message>& topic, const Qos& qos)
      : topic_name_(topic.name()),
        entity_(Check(dds_create_writer(parent, topic.handle(), qos.get(), nullptr),
                      "create writer for " + topic.name())) {}

  std::string topic_name_;
  Entity entity_;
};

}  // namespace naoxcs::dds
