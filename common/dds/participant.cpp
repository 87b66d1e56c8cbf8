#include "common/dds/participant.hpp"

#include <string>

#include "common/dds/dds_error.hpp"
#include "common/dds/qos.hpp"

namespace naoxcs::dds {
namespace {

dds_entity_t Create(std::uint32_t domain_id, const std::optional<SecurityConfig>& security) {
  const std::string where = "on domain " + std::to_string(domain_id);
  if (!security) {
    return Check(dds_create_participant(domain_id, nullptr, nullptr),
                 "create participant " + where);
  }
  Qos qos;
  AddSecurityProperties(*security, qos.get());
  const dds_entity_t handle = dds_create_participant(domain_id, qos.get(), nullptr);
  if (handle == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY || handle == DDS_RETCODE_ERROR) {
    // Cyclone 0.10 returns a bare DDS_RETCODE_ERROR for refused credentials and logs the
    // plugin's reason (bad signature, expired, subject mismatch) on stderr; say what was tried.
    Check(handle,
          "create participant " + where + " as identity '" + security->identity + "' of keystore " +
              security->keystore.string() +
              " (DDS Security refused the credentials: the certificate, governance or "
              "permissions document is not signed by the keystore's CA, has expired, or "
              "belongs to another identity; Cyclone's own message on stderr names the check)");
  }
  return Check(handle, "create secured participant " + where);
}

}  // namespace

Participant::Participant(std::uint32_t domain_id) : Participant(domain_id, DefaultSecurity()) {}

Participant::Participant(std::uint32_t domain_id, const std::optional<SecurityConfig>& security)
    : domain_id_(domain_id), secured_(security.has_value()), entity_(Create(domain_id, security)) {}

}  // namespace naoxcs::dds
