#include "common/dds/qos.hpp"

#include <gtest/gtest.h>

#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::dds {
namespace {

struct Policy {
  dds_reliability_kind_t reliability;
  dds_history_kind_t history;
  int32_t depth;
  dds_durability_kind_t durability;
  dds_liveliness_kind_t liveliness;
  dds_duration_t lease;
};

Policy PolicyOf(dds_entity_t entity) {
  Qos q;
  Check(dds_get_qos(entity, q.get()), "get qos");
  Policy p{};
  dds_duration_t blocking = 0;
  EXPECT_TRUE(dds_qget_reliability(q.get(), &p.reliability, &blocking));
  EXPECT_TRUE(dds_qget_history(q.get(), &p.history, &p.depth));
  EXPECT_TRUE(dds_qget_durability(q.get(), &p.durability));
  EXPECT_TRUE(dds_qget_liveliness(q.get(), &p.liveliness, &p.lease));
  return p;
}

class QosTest : public ::testing::Test {
 protected:
  QosTest() { naoxcs::testing::IsolateDds(); }
  Participant participant_{0};
};

TEST_F(QosTest, StateTopicsKeepTheNewestValueForLateJoiners) {
  Topic<msg::CameraFrame> topic(participant_);
  Writer<msg::CameraFrame> writer(participant_, topic);
  const Policy p = PolicyOf(writer.handle());
  EXPECT_EQ(p.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(p.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(p.depth, 1);
  EXPECT_EQ(p.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
}

TEST_F(QosTest, RequestsAreReliableKeepAllVolatile) {
  Topic<msg::HeadCommand> topic(participant_);
  Reader<msg::HeadCommand> reader(participant_, topic);
  const Policy p = PolicyOf(reader.handle());
  EXPECT_EQ(p.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(p.history, DDS_HISTORY_KEEP_ALL);
  EXPECT_EQ(p.durability, DDS_DURABILITY_VOLATILE);
}

TEST_F(QosTest, ServerStatusHasALivelinessLease) {
  Topic<msg::ServerStatus> topic(participant_);
  Writer<msg::ServerStatus> writer(participant_, topic);
  const Policy p = PolicyOf(writer.handle());
  EXPECT_EQ(p.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  EXPECT_EQ(p.liveliness, DDS_LIVELINESS_AUTOMATIC);
  EXPECT_EQ(p.lease, DDS_MSECS(qos::kStatusLease.count()));
}

TEST_F(QosTest, ProgressKeepsRecentTrials) {
  Topic<msg::LearningProgress> topic(participant_);
  Writer<msg::LearningProgress> writer(participant_, topic);
  const Policy p = PolicyOf(writer.handle());
  EXPECT_EQ(p.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(p.depth, 256);
  EXPECT_EQ(p.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
}

}  // namespace
}  // namespace naoxcs::dds
