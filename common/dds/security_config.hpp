#pragma once

#include <dds/dds.h>

#include <filesystem>
#include <optional>
#include <string>

namespace naoxcs::dds {

/// The DDS Security identity a participant presents, found in a keystore laid out by
/// scripts/make-keystore.sh: `ca.pem` (the identity CA, which is also the permissions CA),
/// `governance.p7s`, and per identity `<identity>.cert.pem`, `<identity>.key.pem` and
/// `<identity>.permissions.p7s`. Cyclone's built-in plugins (authentication, access control,
/// cryptography) do the work; this only says where the documents are.
struct SecurityConfig {
  std::filesystem::path keystore;  ///< the keystore folder
  std::string identity;            ///< e.g. "server", "controller", "watcher"

  /// Throws std::invalid_argument naming every problem: identity not a name ([a-z0-9-], 1..32
  /// characters), keystore not a folder, any of the five files missing or not a regular file.
  /// Signatures and validity are checked by Cyclone when the participant is created.
  void Validate() const;

  std::filesystem::path ca_file() const { return keystore / "ca.pem"; }
  std::filesystem::path governance_file() const { return keystore / "governance.p7s"; }
  std::filesystem::path certificate_file() const { return keystore / (identity + ".cert.pem"); }
  std::filesystem::path private_key_file() const { return keystore / (identity + ".key.pem"); }
  std::filesystem::path permissions_file() const {
    return keystore / (identity + ".permissions.p7s");
  }
};

/// Adds the DDS Security properties (the `dds.sec.*` names of the OMG DDS Security spec, with
/// Cyclone's built-in plugin libraries) for `config` to a participant QoS. Validates first.
void AddSecurityProperties(const SecurityConfig& config, dds_qos_t* qos);

/// The same settings as a Cyclone configuration fragment (`<Domain id="any"><Security>...`),
/// for securing a program that takes its settings from CYCLONEDDS_URI only (e.g. Cyclone's own
/// tools). Validates first.
std::string SecurityConfigXml(const SecurityConfig& config);

/// The security every Participant created without an explicit one uses: set once from the
/// command line (--security, --identity) before the first participant exists. std::nullopt (the
/// default) means unsecured participants. Validates a config before storing it.
void SetDefaultSecurity(std::optional<SecurityConfig> config);

/// What SetDefaultSecurity stored.
std::optional<SecurityConfig> DefaultSecurity();

}  // namespace naoxcs::dds
