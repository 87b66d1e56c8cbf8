#pragma once

#include <dds/dds.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/dds/dds_error.hpp"
#include "common/dds/entity.hpp"
#include "common/dds/match.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/partition.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/topic.hpp"

namespace naoxcs::dds {

/// What one Take() returned: the samples that converted, and how many did not.
template <typename Message>
struct TakeResult {
  std::vector<Message> samples;
  std::size_t malformed = 0;
};

/// A typed reader of domain messages. Take() borrows Cyclone's buffers (a loan), converts each
/// valid sample into a message, and always returns the loan.
template <typename Message>
class Reader {
 public:
  using Traits = TopicTraits<Message>;

  Reader(const Participant& participant, const Topic<Message>& topic)
      : Reader(participant.handle(), topic, Traits::DefaultQos()) {}
  Reader(const Participant& participant, const Topic<Message>& topic, const Qos& qos)
      : Reader(participant.handle(), topic, qos) {}
  /// In `partition`: matches only peers in the same partition.
  Reader(const Partition& partition, const Topic<Message>& topic)
      : Reader(partition.subscriber(), topic, Traits::DefaultQos()) {}
  Reader(const Partition& partition, const Topic<Message>& topic, const Qos& qos)
      : Reader(partition.subscriber(), topic, qos) {}

  /// Takes everything available, oldest first.
  TakeResult<Message> Take() {
    TakeResult<Message> result;
    for (;;) {
      std::array<void*, kBatch> samples{};
      std::array<dds_sample_info_t, kBatch> infos{};
      const dds_return_t n =
          Check(dds_take(entity_.handle(), samples.data(), infos.data(), kBatch, kBatch),
                "take from " + topic_name_);
      if (n == 0) break;
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        try {
          result.samples.push_back(
              FromWire(*static_cast<const typename Traits::Wire*>(samples[i])));
        } catch (const ConversionError&) {
          ++result.malformed;
        }
      }
      Check(dds_return_loan(entity_.handle(), samples.data(), n), "return loan to " + topic_name_);
      if (n < static_cast<dds_return_t>(kBatch)) break;
    }
    return result;
  }

  /// The newest sample of every instance that still has a live writer (for keyed topics such
  /// as naoxcs/lease; at most 16 of them), read, not taken; instances whose writers are gone or
  /// lost their liveliness are taken and dropped. Samples that do not convert are skipped.
  std::vector<Message> ReadAlive() {
    for (;;) {  // drop what no live writer stands behind any more
      std::array<void*, kBatch> samples{};
      std::array<dds_sample_info_t, kBatch> infos{};
      const dds_return_t n =
          Check(dds_take_mask(entity_.handle(), samples.data(), infos.data(), kBatch, kBatch,
                              DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE |
                                  DDS_NOT_ALIVE_DISPOSED_INSTANCE_STATE |
                                  DDS_NOT_ALIVE_NO_WRITERS_INSTANCE_STATE),
                "take gone instances from " + topic_name_);
      if (n > 0) Check(dds_return_loan(entity_.handle(), samples.data(), n), "return loan");
      if (n < static_cast<dds_return_t>(kBatch)) break;
    }
    std::vector<Message> alive;
    // Every call on a reader asks for kBatch: Cyclone hands a loan of the largest size any call
    // asked for, so a larger read here would overrun the arrays of a later smaller one.
    std::array<void*, kBatch> samples{};
    std::array<dds_sample_info_t, kBatch> infos{};
    const dds_return_t n =
        Check(dds_read_mask(entity_.handle(), samples.data(), infos.data(), kBatch, kBatch,
                            DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE),
              "read from " + topic_name_);
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      try {
        alive.push_back(FromWire(*static_cast<const typename Traits::Wire*>(samples[i])));
      } catch (const ConversionError&) {
      }
    }
    if (n > 0) Check(dds_return_loan(entity_.handle(), samples.data(), n), "return loan");
    return alive;
  }

  /// Cyclone's count of samples it refused for lack of resources (sample-rejected status).
  std::uint64_t samples_rejected() const {
    dds_sample_rejected_status_t status{};
    Check(dds_get_sample_rejected_status(entity_.handle(), &status),
          "sample rejected status of " + topic_name_);
    return status.total_count;
  }

  /// Cyclone's count of samples that never reached this reader (sample-lost status).
  std::uint64_t samples_lost() const {
    dds_sample_lost_status_t status{};
    Check(dds_get_sample_lost_status(entity_.handle(), &status),
          "sample lost status of " + topic_name_);
    return status.total_count;
  }

  /// Writers currently matched.
  std::uint32_t matched() const {
    dds_subscription_matched_status_t status{};
    Check(dds_get_subscription_matched_status(entity_.handle(), &status),
          "subscription matched status of " + topic_name_);
    return status.current_count;
  }

  /// Matched writers whose liveliness is asserted (for topics with a liveliness lease).
  std::uint32_t alive_writers() const {
    dds_liveliness_changed_status_t status{};
    Check(dds_get_liveliness_changed_status(entity_.handle(), &status),
          "liveliness status of " + topic_name_);
    return status.alive_count;
  }

  /// Waits until at least `count` writers are matched; false if `timeout` passed first.
  bool WaitForWriters(std::uint32_t count, std::chrono::milliseconds timeout) const {
    return WaitUntil([&] { return matched() >= count; }, timeout);
  }

  dds_entity_t handle() const { return entity_.handle(); }
  const std::string& topic_name() const { return topic_name_; }

 private:
  Reader(dds_entity_t parent, const Topic<Message>& topic, const Qos& qos)
      : topic_name_(topic.name()),
        entity_(Check(dds_create_reader(parent, topic.handle(), qos.get(), nullptr),
                      "create reader for " + topic.name())) {}

  static constexpr std::size_t kBatch = 16;
  std::string topic_name_;
  Entity entity_;
};

}  // namespace naoxcs::dds
