#pragma once

#include <dds/dds.h>

#include <string>

#include "common/dds/dds_error.hpp"
#include "common/dds/entity.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/topic_traits.hpp"

namespace naoxcs::dds {

/// The topic of domain message type `Message` on a participant, under its standard name (or
/// `name` when given, e.g. for tests that need a private topic).
template <typename Message>
class Topic {
 public:
  using Traits = TopicTraits<Message>;

  explicit Topic(const Participant& participant, std::string name = Traits::kName)
      : name_(std::move(name)),
        entity_(Check(dds_create_topic(participant.handle(), Traits::descriptor(), name_.c_str(),
                                       nullptr, nullptr),
                      "create topic " + name_)) {}

  dds_entity_t handle() const { return entity_.handle(); }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  Entity entity_;
};

}  // namespace naoxcs::dds
