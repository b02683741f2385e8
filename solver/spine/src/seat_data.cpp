// seat.json: the seat's own parameters (docs/model.md, Seat), parsed and checked once per process.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "data_files.hpp"
#include "seatpan/spine/seat.hpp"

namespace seatpan::spine {
namespace {

using nlohmann::json;

struct Reader {
  std::string file;
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(fmt::format("{}: field '{}' {}", file, field, what));
  }
  const json& at(const json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) fail(path + key, "is missing");
    return j.at(key);
  }
  double number(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(path + key, "is not a finite number");
    return v.get<double>();
  }
  double positive(const json& j, const std::string& key, const std::string& path) const {
    const double x = number(j, key, path);
    if (!(x > 0.0)) fail(path + key, fmt::format("must be > 0, got {}", x));
    return x;
  }
  double fraction(const json& j, const std::string& key, const std::string& path) const {
    const double x = positive(j, key, path);
    if (!(x < 1.0)) fail(path + key, fmt::format("must be < 1, got {}", x));
    return x;
  }
  // A value and its stated range "<key>_range": [lo, hi] (into `range`); the value must lie inside.
  double ranged(const json& j, const std::string& key, const std::string& path, double (&range)[2]) const {
    const double v = positive(j, key, path);
    const json& r = at(j, key + "_range", path);
    if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number())
      fail(path + key + "_range", "must be [lo, hi]");
    range[0] = r[0].get<double>();
    range[1] = r[1].get<double>();
    if (!(v >= range[0] && v <= range[1]))
      fail(path + key, fmt::format("= {} lies outside its range [{}, {}]", v, range[0], range[1]));
    return v;
  }
};

SeatData parse(const json& j, const std::string& file) {
  const Reader r{file};
  SeatData d;
  const json& t = r.at(j, "thigh", "");
  d.thigh.mass_fraction = r.fraction(t, "mass_fraction", "thigh.");
  d.thigh.length_to_stature = r.fraction(t, "length_to_stature", "thigh.");
  d.thigh.com_fraction = r.fraction(t, "com_fraction", "thigh.");
  d.thigh.sagittal_gyration = r.fraction(t, "sagittal_gyration", "thigh.");
  d.thigh.longitudinal_gyration = r.fraction(t, "longitudinal_gyration", "thigh.");
  d.thigh.hip_stiffness_n_per_mm = r.positive(t, "hip_stiffness_n_per_mm", "thigh.");
  d.thigh.hip_rotational_stiffness_n_m_per_rad =
      r.positive(t, "hip_rotational_stiffness_n_m_per_rad", "thigh.");
  d.thigh.hip_couple_arm_mm = r.positive(t, "hip_couple_arm_mm", "thigh.");

  const json& c = r.at(j, "cushion", "");
  d.cushion.area_stiffness_n_per_mm3 =
      r.ranged(c, "area_stiffness_n_per_mm3", "cushion.", d.cushion.area_stiffness_range_n_per_mm3);
  d.cushion.area_damping_n_s_per_mm3 =
      r.ranged(c, "area_damping_n_s_per_mm3", "cushion.", d.cushion.area_damping_range_n_s_per_mm3);
  d.cushion.shear_to_normal = r.positive(c, "shear_to_normal", "cushion.");
  d.cushion.ischial_area_mm2 = r.positive(c, "ischial_area_mm2", "cushion.");
  d.cushion.thigh_area_mm2 = r.positive(c, "thigh_area_mm2", "cushion.");
  d.cushion.thickness_mm = r.positive(c, "thickness_mm", "cushion.");
  const json& at = r.at(c, "thigh_contact_at", "cushion.");
  if (!at.is_array() || at.size() != 2 || !at[0].is_number() || !at[1].is_number() ||
      !(at[0].get<double>() > 0.0 && at[0].get<double>() < at[1].get<double>() && at[1].get<double>() <= 1.0))
    r.fail("cushion.thigh_contact_at", "must be [rear, front] with 0 < rear < front <= 1");
  d.cushion.thigh_contact_at[0] = at[0].get<double>();
  d.cushion.thigh_contact_at[1] = at[1].get<double>();

  const json& b = r.at(j, "backrest", "");
  const std::string bp = "backrest.";
  d.backrest.area_stiffness_n_per_mm3 = r.positive(b, "area_stiffness_n_per_mm3", bp);
  d.backrest.area_damping_n_s_per_mm3 = r.positive(b, "area_damping_n_s_per_mm3", bp);
  d.backrest.shear_to_normal = r.positive(b, "shear_to_normal", bp);
  d.backrest.contact_width_mm = r.positive(b, "contact_width_mm", bp);
  d.backrest.back_tissue_mm = r.positive(b, "back_tissue_mm", bp);
  d.backrest.conform_depth_mm = r.positive(b, "conform_depth_mm", bp);
  d.backrest.thickness_mm = r.positive(b, "thickness_mm", bp);
  d.backrest.max_back_angle_deg = r.positive(b, "max_back_angle_deg", bp);
  d.backrest.max_lumbar_support_mm = r.positive(b, "max_lumbar_support_mm", bp);
  for (const json& l : r.at(b, "levels", bp)) {
    if (!l.is_string()) r.fail(bp + "levels", "must be bone names such as \"L3\"");
    d.backrest.levels.push_back(l.get<std::string>());
  }
  if (d.backrest.levels.empty()) r.fail(bp + "levels", "is empty");
  for (const auto& [bone, w] : r.at(b, "lumbar_support_profile", bp).items()) {
    if (!w.is_number() || !(w.get<double>() >= 0.0 && w.get<double>() <= 1.0))
      r.fail(bp + "lumbar_support_profile." + bone, "must be a weight in [0, 1]");
    if (std::find(d.backrest.levels.begin(), d.backrest.levels.end(), bone) == d.backrest.levels.end())
      r.fail(bp + "lumbar_support_profile." + bone, "names a bone that is not one of backrest.levels");
    d.backrest.lumbar_support_profile[bone] = w.get<double>();
  }
  return d;
}

}  // namespace

SeatData load_seat_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("seat: cannot open '" + path + "'");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number such as 1e400
    throw std::runtime_error("seat: '" + path + "' is not valid JSON: " + e.what());
  }
  return parse(j, path);
}

const SeatData& default_seat_data() {
  static std::once_flag once;
  static SeatData data;
  std::call_once(once, [] { data = parse(detail::data_json("seat.json"), detail::data_file("seat.json")); });
  return data;
}

}  // namespace seatpan::spine
