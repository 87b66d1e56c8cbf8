#include "server/backends/naoqi_dds_config.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace naoxcs::server {
namespace {

const std::string kConfig = std::string(NAOXCS_SOURCE_DIR) + "/config/";

TEST(NaoqiDdsConfigTest, FindsTheLoopbackConfigsTagAndNoneInTheNetworkConfig) {
  ::unsetenv("NAOXCS_DDS_TAG");
  EXPECT_EQ(DiscoveryTag("file://" + kConfig + "cyclonedds-loopback.xml"), "naoxcs");
  ::setenv("NAOXCS_DDS_TAG", "run-7", 1);
  EXPECT_EQ(DiscoveryTag(kConfig + "cyclonedds-loopback.xml"), "run-7");
  ::unsetenv("NAOXCS_DDS_TAG");
  EXPECT_EQ(DiscoveryTag("file://" + kConfig + "cyclonedds-network.xml"), "");
}

TEST(NaoqiDdsConfigTest, ReadsInlineFragmentsAndIgnoresComments) {
  EXPECT_EQ(DiscoveryTag("<Discovery><Tag> lab </Tag></Discovery>"), "lab");
  EXPECT_EQ(DiscoveryTag("<!-- <Tag>old</Tag> --><Discovery/>"), "");
  EXPECT_EQ(DiscoveryTag("file://" + kConfig + "cyclonedds-network.xml,<Tag>x</Tag>"), "x");
  EXPECT_EQ(DiscoveryTag("<Tag>${NAOXCS_NO_SUCH_VARIABLE}</Tag>"), "");
  EXPECT_EQ(DiscoveryTag(""), "");
}

}  // namespace
}  // namespace naoxcs::server
