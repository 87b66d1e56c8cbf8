#include "server/backends/naoqi_doctor.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "server/backend_options.hpp"
#include "server/fake_naoqi/fake_naoqi_driver.hpp"
#include "tests/dds/dds_test_environment.hpp"
#include "tests/server/backends/small_fake_naoqi.hpp"

namespace naoxcs::server {
namespace {

using namespace std::chrono_literals;

NaoqiDoctorOptions Doctor() {
  NaoqiDoctorOptions options;
  options.domain = naoxcs::testing::IsolateDdsByDomain();
  options.cyclonedds_uri = std::getenv("CYCLONEDDS_URI");
  // A miss is only certain once discovery had time to finish; on loopback it takes milliseconds.
  options.discovery_time = 1500ms;
  options.sample_timeout = 2000ms;
  return options;
}

// The failed check whose name contains `name_part`, or a check with an empty name.
DoctorCheck Failed(const DoctorReport& report, const std::string& name_part) {
  for (const DoctorCheck& check : report.checks) {
    if (!check.ok && check.name.find(name_part) != std::string::npos) return check;
  }
  return {};
}

std::string Printed(const DoctorReport& report) {
  std::ostringstream out;
  report.Print(out);
  return out.str();
}

TEST(NaoqiDoctorTest, AllGreenAgainstTheStandIn) {
  FakeNaoqiDriver driver(SmallFakeNaoqi());
  const DoctorReport report = RunNaoqiDoctor(Doctor());
  EXPECT_TRUE(report.ok()) << Printed(report);
  EXPECT_EQ(report.checks.size(), 7u) << Printed(report);
  const std::string text = Printed(report);
  EXPECT_NE(text.find("[ ok ] one image on rt/camera/front/image_raw: 32x24 rgb8"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("publication rt/joint_states sensor_msgs::msg::dds_::JointState_"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("all checks passed"), std::string::npos) << text;
}

TEST(NaoqiDoctorTest, NamesAWrongTypeName) {
  FakeNaoqiOptions options = SmallFakeNaoqi();
  options.wrong_image_type = true;
  FakeNaoqiDriver driver(options);
  const DoctorReport report = RunNaoqiDoctor(Doctor());
  EXPECT_FALSE(report.ok());
  const DoctorCheck check = Failed(report, "publisher of rt/camera/front/image_raw");
  EXPECT_NE(check.detail.find("type std_msgs::msg::dds_::String_"), std::string::npos)
      << Printed(report);
  EXPECT_NE(check.fix.find("ros2 topic info"), std::string::npos) << check.fix;
}

TEST(NaoqiDoctorTest, NamesAMissingTopic) {
  FakeNaoqiOptions options = SmallFakeNaoqi();
  options.subscribe_joint_angles = false;
  FakeNaoqiDriver driver(options);
  const DoctorReport report = RunNaoqiDoctor(Doctor());
  EXPECT_FALSE(report.ok());
  const DoctorCheck check = Failed(report, "subscriber of rt/joint_angles");
  EXPECT_EQ(check.detail, "not found") << Printed(report);
  EXPECT_NE(check.fix.find("boot_config.json"), std::string::npos) << check.fix;
  EXPECT_EQ(Failed(report, "rt/joint_states").name, "") << "only the missing topic fails";
}

TEST(NaoqiDoctorTest, NamesABestEffortPublisherForAReliableReader) {
  FakeNaoqiOptions options = SmallFakeNaoqi();
  options.reliable_images = false;
  FakeNaoqiDriver driver(options);
  const DoctorReport report = RunNaoqiDoctor(Doctor());
  EXPECT_FALSE(report.ok());
  const DoctorCheck check = Failed(report, "publisher of rt/camera/front/image_raw");
  EXPECT_NE(check.detail.find("best effort"), std::string::npos) << Printed(report);
  EXPECT_NE(check.fix.find("--best-effort-images"), std::string::npos) << check.fix;

  NaoqiDoctorOptions best_effort = Doctor();
  best_effort.reliable_images = false;
  EXPECT_TRUE(RunNaoqiDoctor(best_effort).ok()) << "a best-effort reader matches it";
}

TEST(NaoqiDoctorTest, NamesATaggedConfig) {
  FakeNaoqiDriver driver(SmallFakeNaoqi());
  NaoqiDoctorOptions options = Doctor();
  options.cyclonedds_uri =
      std::string("file://") + NAOXCS_SOURCE_DIR + "/config/cyclonedds-loopback.xml";
  const DoctorReport report = RunNaoqiDoctor(options);
  EXPECT_FALSE(report.ok());
  const DoctorCheck check = Failed(report, "discovery tag");
  EXPECT_NE(check.detail.find("tag '"), std::string::npos) << Printed(report);
  EXPECT_NE(check.fix.find("cyclonedds-network.xml"), std::string::npos) << check.fix;
}

TEST(NaoqiDoctorTest, NamesTheNamespaceOfANamespacedDriver) {
  FakeNaoqiOptions options = SmallFakeNaoqi();
  options.ros_namespace = "nao";
  FakeNaoqiDriver driver(options);
  const DoctorReport report = RunNaoqiDoctor(Doctor());
  EXPECT_FALSE(report.ok());
  const DoctorCheck check = Failed(report, "publisher of rt/camera/front/image_raw");
  EXPECT_NE(check.detail.find("rt/nao/camera/front/image_raw"), std::string::npos)
      << Printed(report);
  EXPECT_NE(check.fix.find("--naoqi-namespace nao"), std::string::npos) << check.fix;
}

TEST(NaoqiDoctorTest, WithoutADriverNamesEveryLikelyCause) {
  const DoctorReport report = RunNaoqiDoctor(Doctor());
  EXPECT_FALSE(report.ok());
  const DoctorCheck check = Failed(report, "publisher of rt/joint_states");
  EXPECT_NE(check.fix.find("RMW_IMPLEMENTATION=rmw_cyclonedds_cpp"), std::string::npos)
      << check.fix;
  EXPECT_NE(check.fix.find("ROS_DOMAIN_ID"), std::string::npos) << check.fix;
  EXPECT_NE(check.fix.find("multicast"), std::string::npos) << check.fix;
}

TEST(NaoqiDoctorTest, CheckExitsZeroOnlyWhenAllPass) {
  BackendOptions options;
  options.naoqi.domain = naoxcs::testing::IsolateDdsByDomain();
  std::ostringstream without;
  // (no driver) — the run waits out the default 3 s discovery time before concluding.
  EXPECT_EQ(RunBackendCheck("naoqi-ros2", options, without), 1) << without.str();
  EXPECT_THROW(RunBackendCheck("sim", options, without), std::invalid_argument);
  FakeNaoqiOptions small = SmallFakeNaoqi();
  small.width = 32;
  FakeNaoqiDriver driver(small);
  std::ostringstream with;
  EXPECT_EQ(RunBackendCheck("naoqi-ros2", options, with), 0) << with.str();
}

}  // namespace
}  // namespace naoxcs::server
