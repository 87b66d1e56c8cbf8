#include "client/link/session_identity.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace naoxcs::client {
namespace {

TEST(SessionIdentityTest, FirstSeqCountsOnAboveWhatTheServerAnswered) {
  EXPECT_EQ(FirstCommandSeq(0, 0), 1u);
  EXPECT_EQ(FirstCommandSeq(20, 7), 21u);
  EXPECT_EQ(FirstCommandSeq(7, 20), 21u);
}

TEST(SessionIdentityTest, FirstSeqNeverWrapsToZero) {
  // A session that sent 2^64-1 made the next client's first command 0 (invalid) before.
  EXPECT_EQ(FirstCommandSeq(std::numeric_limits<std::uint64_t>::max(), 0), 1u);
  EXPECT_EQ(FirstCommandSeq(0, std::numeric_limits<std::uint64_t>::max()), 1u);
}

TEST(SessionIdentityTest, SessionsAreNonZeroAndDistinct) {
  const std::uint64_t a = NewSessionId();
  const std::uint64_t b = NewSessionId();
  EXPECT_NE(a, 0u);
  EXPECT_NE(a, b);
  EXPECT_NE(SessionHolder("probe", a).find("probe on "), std::string::npos);
}

}  // namespace
}  // namespace naoxcs::client
