#include "seatpan/app/seat_constraints.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "seatpan/spine/anatomy.hpp"

namespace seatpan::app {

TrunkThighRange comfortable_trunk_thigh_range() {
  const auto path = std::filesystem::path(spine::data_directory()) / "design.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("design data: cannot open {}", path.string()));
  try {
    const auto j = nlohmann::json::parse(in).at("trunk_thigh_angle_deg");
    TrunkThighRange r;
    r.min_deg = j.at("min").get<double>();
    r.max_deg = j.at("max").get<double>();
    if (!(std::isfinite(r.min_deg) && std::isfinite(r.max_deg) && r.min_deg < r.max_deg))
      throw std::runtime_error(
          fmt::format("trunk_thigh_angle_deg needs min < max, got [{}, {}]", r.min_deg, r.max_deg));
    r.source = "Rebiffe 1969 (comfortable driving posture), via Schmidt et al. 2014; design.json";
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("design data: {}: {}", path.string(), e.what()));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("design data: {}: {}", path.string(), e.what()));
  }
}

double trunk_thigh_angle_deg(double pan_angle_deg, double back_angle_deg) {
  return 90.0 + back_angle_deg - pan_angle_deg;
}

std::vector<optimizer::DesignConstraint> trunk_thigh_constraints(const optimizer::DesignSpace& space,
                                                                 const TrunkThighRange& range,
                                                                 const std::string& pan,
                                                                 const std::string& back) {
  if (!(range.min_deg < range.max_deg))
    throw std::invalid_argument(
        fmt::format("trunk-thigh range must have min < max, got [{}, {}] deg", range.min_deg, range.max_deg));
  const std::size_t ip = space.index(pan), ib = space.index(back);
  // Tolerance: a thousandth of a degree, far below any posture difference, so that a design on the
  // boundary (the usual answer when the constraint is active) is not refused for round-off.
  constexpr double tol = 1e-3;
  return {
      {fmt::format("trunk-thigh angle >= {:g} deg", range.min_deg),
       [ip, ib, lo = range.min_deg](const std::vector<double>& x) {
         return lo - trunk_thigh_angle_deg(x[ip], x[ib]);
       },
       tol},
      {fmt::format("trunk-thigh angle <= {:g} deg", range.max_deg),
       [ip, ib, hi = range.max_deg](const std::vector<double>& x) {
         return trunk_thigh_angle_deg(x[ip], x[ib]) - hi;
       },
       tol},
  };
}

}  // namespace seatpan::app
