// The seat's design constraint (seat_constraints.hpp): the trunk-thigh angle 90 + back - pan within the
// range of design.json, as two g(x) <= 0 functions on the design vector.
#include <gtest/gtest.h>

#include <stdexcept>

#include "seatpan/app/seat_constraints.hpp"

namespace seatpan::app {
namespace {

optimizer::DesignSpace pan_back() {
  optimizer::DesignSpace s;
  s.add({"angle", "deg", 10.0, true, 0.0, 40.0, 0.1});
  s.add({"lumbar", "mm", 0.0, false, 0.0, 0.0, 0.0});
  s.add({"back", "deg", 25.0, true, 20.0, 60.0, 0.1});
  return s;
}

TEST(SeatConstraints, RangeComesFromTheDataFile) {
  const TrunkThighRange r = comfortable_trunk_thigh_range();
  EXPECT_EQ(r.min_deg, 95.0);  // Rebiffe 1969, design.json
  EXPECT_EQ(r.max_deg, 120.0);
  EXPECT_FALSE(r.source.empty());
}

TEST(SeatConstraints, TrunkThighAngleOfTheSeat) {
  EXPECT_DOUBLE_EQ(trunk_thigh_angle_deg(0.0, 0.0), 90.0);     // level pan, vertical backrest
  EXPECT_DOUBLE_EQ(trunk_thigh_angle_deg(10.0, 25.0), 105.0);  // a pan raised 10 deg closes it by 10
}

TEST(SeatConstraints, TwoInequalitiesOnTheNamedVariables) {
  const auto s = pan_back();
  const auto c = trunk_thigh_constraints(s, {95.0, 120.0, ""});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].name, "trunk-thigh angle >= 95 deg");
  EXPECT_EQ(c[1].name, "trunk-thigh angle <= 120 deg");
  // x = (angle, lumbar, back): 90 + 25 - 10 = 105 deg: both satisfied, by 10 and 15 deg.
  EXPECT_DOUBLE_EQ(c[0].g({10.0, 0.0, 25.0}), -10.0);
  EXPECT_DOUBLE_EQ(c[1].g({10.0, 0.0, 25.0}), -15.0);
  EXPECT_GT(c[0].g({30.0, 0.0, 20.0}), 0.0);  // 80 deg: too closed
  EXPECT_GT(c[1].g({0.0, 0.0, 40.0}), 0.0);   // 130 deg: too open
  optimizer::DesignSpace no_back;
  no_back.add({"angle", "deg", 10.0, true, 0.0, 40.0, 0.1});
  EXPECT_THROW(trunk_thigh_constraints(no_back, {95.0, 120.0, ""}), std::invalid_argument);
  EXPECT_THROW(trunk_thigh_constraints(s, {120.0, 95.0, ""}), std::invalid_argument);
}

}  // namespace
}  // namespace seatpan::app
