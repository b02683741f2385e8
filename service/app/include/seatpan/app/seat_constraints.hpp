#pragma once
// The constraints a seat design keeps in the n-variable search (optimizer/design_driver.hpp), as
// g(x) <= 0 on the design vector: the trunk-thigh angle (the backrest-to-pan angle 90 + back - pan)
// within the comfortable range of solver/spine/data/design.json (Rebiffe 1969: 95-120 deg). The
// optimizer knows only "g(x) <= 0"; the seat's meaning of it lives here.
#include <string>
#include <vector>

#include "seatpan/optimizer/design_space.hpp"

namespace seatpan::app {

struct TrunkThighRange {
  double min_deg = 95.0, max_deg = 120.0;
  std::string source;  // one line for reports
};

// The range in design.json. Throws std::runtime_error naming the file for a missing or bad entry.
TrunkThighRange comfortable_trunk_thigh_range();

// 90 + back - pan, degrees (back from the vertical, pan front edge up).
double trunk_thigh_angle_deg(double pan_angle_deg, double back_angle_deg);

// Two constraints, "trunk-thigh angle >= MIN deg" and "<= MAX deg", reading the space's variables named
// `pan` and `back` (varied or fixed). Throws std::invalid_argument if the space lacks either or the range
// is empty.
std::vector<optimizer::DesignConstraint> trunk_thigh_constraints(const optimizer::DesignSpace& space,
                                                                 const TrunkThighRange& range,
                                                                 const std::string& pan = "angle",
                                                                 const std::string& back = "back");

}  // namespace seatpan::app
