#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <optional>

#include "common/dds/entity.hpp"
#include "common/dds/security_config.hpp"

namespace naoxcs::dds {

/// A domain participant. The network configuration comes from CYCLONEDDS_URI (naoxcs ships a
/// loopback-only one in config/cyclonedds-loopback.xml); DDS Security from a SecurityConfig.
class Participant {
 public:
  /// Secured with DefaultSecurity() when one is set (--security on the command line).
  explicit Participant(std::uint32_t domain_id = 0);

  /// Secured with `security`, or unsecured when it is std::nullopt, whatever the default. Throws
  /// DdsError naming the identity and keystore when Cyclone refuses the credentials.
  Participant(std::uint32_t domain_id, const std::optional<SecurityConfig>& security);

  dds_entity_t handle() const { return entity_.handle(); }
  std::uint32_t domain_id() const { return domain_id_; }
  bool secured() const { return secured_; }

 private:
  std::uint32_t domain_id_;
  bool secured_;
  Entity entity_;
};

}  // namespace naoxcs::dds
