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
      : Reader(participant, topic, Traits::DefaultQos()) {}
  Reader(const Participant& participant, const Topic<Message>& topic, const Qos& qos)
      : topic_name_(topic.name()),
        entity_(Check(dds_create_reader(participant.handle(), topic.handle(), qos.get(), nullptr),
                      "create reader for " + topic.name())) {}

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
  static constexpr std::size_t kBatch = 16;
  std::string topic_name_;
  Entity entity_;
};

}  // namespace naoxcs::dds
