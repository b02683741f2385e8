// seat.json: the seat's own parameters (docs/model.md, Seat), parsed and checked once per process.
#include <algorithm>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <tuple>

#include "data_files.hpp"
#include "json_reader.hpp"
#include "seatpan/spine/seat.hpp"

namespace seatpan::spine {
namespace {

using nlohmann::json;

SeatData parse(const json& j, const std::string& file) {
  const detail::JsonReader r{file};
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
  // Each with the range the file states for seat foam (the job schema's limits for the two).
  d.cushion.area_stiffness_n_per_mm3 = r.positive(c, "area_stiffness_n_per_mm3", "cushion.");
  std::tie(d.cushion.area_stiffness_range_n_per_mm3[0], d.cushion.area_stiffness_range_n_per_mm3[1]) =
      r.stated_range(c, "area_stiffness_n_per_mm3", "cushion.", d.cushion.area_stiffness_n_per_mm3);
  d.cushion.area_damping_n_s_per_mm3 = r.positive(c, "area_damping_n_s_per_mm3", "cushion.");
  std::tie(d.cushion.area_damping_range_n_s_per_mm3[0], d.cushion.area_damping_range_n_s_per_mm3[1]) =
      r.stated_range(c, "area_damping_n_s_per_mm3", "cushion.", d.cushion.area_damping_n_s_per_mm3);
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

SeatData load_seat_data(const std::string& path) { return parse(detail::read_json(path, "seat"), path); }

const SeatData& default_seat_data() {
  static std::once_flag once;
  static SeatData data;
  std::call_once(once, [] { data = parse(detail::data_json("seat.json"), detail::data_file("seat.json")); });
  return data;
}

}  // namespace seatpan::spine
