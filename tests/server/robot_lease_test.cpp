#include "server/robot_lease.hpp"

#include <gtest/gtest.h>

namespace naoxcs::server {
namespace {

msg::Lease Claim(std::uint64_t session, const std::string& who) {
  return msg::Lease{session, who};
}

TEST(RobotLeaseTest, FirstClaimHoldsUntilItEnds) {
  RobotLease lease;
  EXPECT_FALSE(lease.busy());
  EXPECT_TRUE(lease.Update({Claim(7, "a")}));
  EXPECT_EQ(lease.holder_session(), 7u);
  EXPECT_EQ(lease.holder(), "a");
  // A second claim arrives: the holder keeps it, whatever order the claims are read in.
  EXPECT_FALSE(lease.Update({Claim(9, "b"), Claim(7, "a")}));
  EXPECT_EQ(lease.holder_session(), 7u);
  // The holder's writer is gone: the waiting claim gets it.
  EXPECT_TRUE(lease.Update({Claim(9, "b")}));
  EXPECT_EQ(lease.holder(), "b");
  EXPECT_TRUE(lease.Update({}));
  EXPECT_FALSE(lease.busy());
  EXPECT_EQ(lease.holder(), "");
}

TEST(RobotLeaseTest, FreeLeaseGoesToTheClaimSeenFirst) {
  RobotLease lease;
  lease.Update({Claim(1, "holder")});
  lease.Update({Claim(1, "holder"), Claim(5, "early")});
  lease.Update({Claim(1, "holder"), Claim(3, "late"), Claim(5, "early")});
  lease.Update({Claim(3, "late"), Claim(5, "early")});
  EXPECT_EQ(lease.holder(), "early");
}

TEST(RobotLeaseTest, SessionZeroNeverHolds) {
  RobotLease lease;
  EXPECT_FALSE(lease.Update({Claim(0, "nobody")}));
  EXPECT_FALSE(lease.busy());
}

}  // namespace
}  // namespace naoxcs::server
