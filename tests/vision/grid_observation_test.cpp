#include "client/vision/grid_observation.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace naoxcs::vision {
namespace {

TEST(GridObservationTest, StringRoundTripInThePapersOrder) {
  const auto o = GridObservation::FromString("100000001");
  EXPECT_TRUE(o.bits[0]);  // bit 1, top-left
  EXPECT_TRUE(o.bits[8]);  // bit 9, bottom-right
  EXPECT_FALSE(o.bits[4]);
  EXPECT_EQ(o.ToString(), "100000001");
  EXPECT_THROW(GridObservation::FromString("10000000"), std::invalid_argument);
  EXPECT_THROW(GridObservation::FromString("1000000002"), std::invalid_argument);
  EXPECT_THROW(GridObservation::FromString("10000000x"), std::invalid_argument);
}

}  // namespace
}  // namespace naoxcs::vision
