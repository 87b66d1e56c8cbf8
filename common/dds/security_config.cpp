#include "common/dds/security_config.hpp"

#include <algorithm>
#include <array>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace naoxcs::dds {
namespace {

// The plugins Debian's libddsc0debian ships; Cyclone finds them by these names.
struct Plugin {
  const char* prefix;  // the property prefix, "dds.sec.auth" ...
  const char* library;
  const char* init;
  const char* finalize;
};
constexpr std::array<Plugin, 3> kPlugins{{
    {"dds.sec.auth", "dds_security_auth", "init_authentication", "finalize_authentication"},
    {"dds.sec.crypto", "dds_security_crypto", "init_crypto", "finalize_crypto"},
    {"dds.sec.access", "dds_security_ac", "init_access_control", "finalize_access_control"},
}};

std::string FileUri(const std::filesystem::path& path) {
  return "file:" + std::filesystem::absolute(path).lexically_normal().string();
}

bool IsIdentityName(const std::string& name) {
  return !name.empty() && name.size() <= 32 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

// The documents, as (property name, file).
std::array<std::pair<std::string, std::filesystem::path>, 6> Documents(const SecurityConfig& c) {
  return {{{"dds.sec.auth.identity_ca", c.ca_file()},
           {"dds.sec.auth.identity_certificate", c.certificate_file()},
           {"dds.sec.auth.private_key", c.private_key_file()},
           {"dds.sec.access.permissions_ca", c.ca_file()},
           {"dds.sec.access.governance", c.governance_file()},
           {"dds.sec.access.permissions", c.permissions_file()}}};
}

std::mutex default_mutex;
std::optional<SecurityConfig> default_security;

}  // namespace

void SecurityConfig::Validate() const {
  std::ostringstream errors;
  if (!IsIdentityName(identity)) {
    errors << " identity='" << identity << "' (must be 1..32 characters of a-z, 0-9 and -);";
  }
  std::error_code error;
  if (!std::filesystem::is_directory(keystore, error)) {
    errors << " keystore='" << keystore.string()
           << "' (must be a folder made by scripts/make-keystore.sh);";
  } else if (IsIdentityName(identity)) {
    for (const auto& file : {ca_file(), governance_file(), certificate_file(), private_key_file(),
                             permissions_file()}) {
      if (!std::filesystem::is_regular_file(file, error)) {
        errors << " " << file.string() << " (missing: is '" << identity
               << "' an identity of this keystore?);";
      }
    }
  }
  const std::string text = errors.str();
  if (!text.empty()) {
    throw std::invalid_argument("invalid SecurityConfig:" + text.substr(0, text.size() - 1));
  }
}

void AddSecurityProperties(const SecurityConfig& config, dds_qos_t* qos) {
  config.Validate();
  for (const auto& plugin : kPlugins) {
    const std::string prefix = std::string(plugin.prefix) + ".library.";
    dds_qset_prop(qos, (prefix + "path").c_str(), plugin.library);
    dds_qset_prop(qos, (prefix + "init").c_str(), plugin.init);
    dds_qset_prop(qos, (prefix + "finalize").c_str(), plugin.finalize);
  }
  for (const auto& [name, file] : Documents(config)) {
    dds_qset_prop(qos, name.c_str(), FileUri(file).c_str());
  }
}

std::string SecurityConfigXml(const SecurityConfig& config) {
  config.Validate();
  std::ostringstream xml;
  const auto library = [&](const Plugin& plugin) {
    xml << "      <Library path=\"" << plugin.library << "\" initFunction=\"" << plugin.init
        << "\" finalizeFunction=\"" << plugin.finalize << "\"/>\n";
  };
  // Paths go into element text: keep them out of XML's special characters.
  const auto uri = [](const std::filesystem::path& file) {
    const std::string text = FileUri(file);
    if (text.find_first_of("<>&") != std::string::npos) {
      throw std::invalid_argument("keystore path " + text + " contains one of < > &");
    }
    return text;
  };
  xml << "<Domain id=\"any\">\n  <Security>\n    <Authentication>\n";
  library(kPlugins[0]);
  xml << "      <IdentityCA>" << uri(config.ca_file()) << "</IdentityCA>\n"
      << "      <IdentityCertificate>" << uri(config.certificate_file())
      << "</IdentityCertificate>\n"
      << "      <PrivateKey>" << uri(config.private_key_file()) << "</PrivateKey>\n"
      << "    </Authentication>\n    <Cryptographic>\n";
  library(kPlugins[1]);
  xml << "    </Cryptographic>\n    <AccessControl>\n";
  library(kPlugins[2]);
  xml << "      <PermissionsCA>" << uri(config.ca_file()) << "</PermissionsCA>\n"
      << "      <Governance>" << uri(config.governance_file()) << "</Governance>\n"
      << "      <Permissions>" << uri(config.permissions_file()) << "</Permissions>\n"
      << "    </AccessControl>\n  </Security>\n</Domain>\n";
  return xml.str();
}

void SetDefaultSecurity(std::optional<SecurityConfig> config) {
  if (config) config->Validate();
  std::lock_guard lock(default_mutex);
  default_security = std::move(config);
}

std::optional<SecurityConfig> DefaultSecurity() {
  std::lock_guard lock(default_mutex);
  return default_security;
}

}  // namespace naoxcs::dds
