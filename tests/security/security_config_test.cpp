#include "common/dds/security_config.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "common/dds/dds_error.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/qos.hpp"
#include "tests/dds/dds_test_environment.hpp"
#include "tests/security/test_keystore.hpp"

namespace naoxcs::testing {
namespace {

std::string Message(const dds::SecurityConfig& config) {
  try {
    config.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SecurityConfigTest, ValidateNamesEveryProblem) {
  const TestKeystore keystore;
  EXPECT_EQ(Message({keystore.dir(), "controller"}), "");
  const std::string bad_name = Message({keystore.dir() / "nowhere", "../ca"});
  EXPECT_NE(bad_name.find("identity='../ca'"), std::string::npos) << bad_name;
  EXPECT_NE(bad_name.find("keystore="), std::string::npos) << bad_name;
  const std::string unknown = Message({keystore.dir(), "nobody"});
  EXPECT_NE(unknown.find("nobody.cert.pem"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("nobody.key.pem"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("nobody.permissions.p7s"), std::string::npos) << unknown;
  EXPECT_THROW(dds::SetDefaultSecurity(dds::SecurityConfig{keystore.dir(), "nobody"}),
               std::invalid_argument);
  EXPECT_FALSE(dds::DefaultSecurity().has_value());
}

TEST(SecurityConfigTest, PropertiesNameTheIdentitysFiles) {
  const TestKeystore keystore;
  const dds::SecurityConfig config{keystore.dir(), "watcher"};
  dds::Qos qos;
  dds::AddSecurityProperties(config, qos.get());
  char* value = nullptr;
  ASSERT_TRUE(dds_qget_prop(qos.get(), "dds.sec.access.permissions", &value));
  EXPECT_EQ(std::string(value), "file:" + config.permissions_file().string());
  dds_free(value);
  ASSERT_TRUE(dds_qget_prop(qos.get(), "dds.sec.auth.library.path", &value));
  EXPECT_EQ(std::string(value), "dds_security_auth");
  dds_free(value);
}

// The documented route for programs that only read CYCLONEDDS_URI: the same settings as a
// configuration fragment, which Cyclone loads (good keystore) or refuses (tampered one).
TEST(SecurityConfigTest, ConfigurationFragmentSecuresADomain) {
  IsolateDds();
  const TestKeystore keystore;
  const char* uri = std::getenv("CYCLONEDDS_URI");
  ASSERT_NE(uri, nullptr);
  const auto domain_with = [&](dds_domainid_t id, const dds::SecurityConfig& config) {
    const std::string xml =
        std::string(uri) + ",<CycloneDDS>" + dds::SecurityConfigXml(config) + "</CycloneDDS>";
    return dds_create_domain(id, xml.c_str());
  };
  const dds_entity_t good = domain_with(7, {keystore.dir(), "server"});
  ASSERT_GT(good, 0) << dds_strretcode(good);
  const dds_entity_t participant = dds_create_participant(7, nullptr, nullptr);
  EXPECT_GT(participant, 0) << dds_strretcode(participant);
  dds_delete(good);

  const auto tampered = keystore.Copy("tampered");
  std::filesystem::copy_file(tampered / "controller.permissions.p7s",
                             tampered / "server.permissions.p7s",
                             std::filesystem::copy_options::overwrite_existing);
  const dds_entity_t bad = domain_with(8, {tampered, "server"});
  ASSERT_GT(bad, 0) << dds_strretcode(bad);
  // Cyclone 0.10 reports refused credentials as DDS_RETCODE_ERROR.
  EXPECT_LT(dds_create_participant(8, nullptr, nullptr), 0);
  dds_delete(bad);
}

}  // namespace
}  // namespace naoxcs::testing
