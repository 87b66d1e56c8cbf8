#pragma once

#include <dds/dds.h>

#include <cstdint>

#include "common/dds/entity.hpp"

namespace naoxcs::dds {

/// A domain participant. The network configuration comes from CYCLONEDDS_URI (naoxcs ships a
/// loopback-only one in config/cyclonedds-loopback.xml).
class Participant {
 public:
  explicit Participant(std::uint32_t domain_id = 0);

  dds_entity_t handle() const { return entity_.handle(); }
  std::uint32_t domain_id() const { return domain_id_; }

 private:
  std::uint32_t domain_id_;
  Entity entity_;
};

}  // namespace naoxcs::dds
