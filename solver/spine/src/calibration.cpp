#include "seatpan/spine/calibration.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "data_files.hpp"
#include "json_reader.hpp"
#include "seatpan/spine/anatomy.hpp"

namespace seatpan::spine {

namespace {

using nlohmann::json;

// The calibration `name` from a parsed calibrations file (`path` names it in errors).
Calibration calibration_from(const json& j, const std::string& name, const std::string& path) {
  if (name == "about" || !j.is_object() || !j.contains(name) || !j[name].is_object()) {
    std::string known;
    for (const auto& [k, v] : j.items())
      if (v.is_object()) known += (known.empty() ? "" : ", ") + k;
    throw std::invalid_argument(fmt::format("calibration: unknown '{}' (none, {})", name, known));
  }
  const json& c = j[name];
  const detail::JsonReader r{path + " [" + name + "]"};
  // A number inside the range the file states next to it.
  const auto ranged = [&](const std::string& key) {
    const double v = r.number(c, key, "");
    r.stated_range(c, key, "", v);
    return v;
  };
  Calibration out;
  out.name = name;
  out.fit = r.text(c, "fit", "");
  out.fitted_to = r.text(c, "fitted_to", "");
  out.held_out = r.text(c, "held_out", "");
  out.seat_contact = r.text(c, "seat_contact", "");
  out.rib_cage = r.text(c, "rib_cage", "");
  out.arms = r.text(c, "arms", "");
  out.contact_stiffness_scale = ranged("contact_stiffness_scale");
  out.rib_cage_stiffness_factor = ranged("rib_cage_stiffness_factor");
  out.arms_lap_share = ranged("arms_lap_share");
  out.modal_damping_ratio = ranged("modal_damping_ratio");
  const json& mk = r.at(c, "muscle_k_n_per_mm", "");
  if (!mk.is_object()) r.fail("muscle_k_n_per_mm", "must be an object");
  for (const auto& [region, v] : mk.items()) {
    const double k = r.number(mk, region, "muscle_k_n_per_mm.");
    r.stated_range(c, "muscle_k_n_per_mm", "", k);
    out.muscle_k[region] = k;
  }
  return out;
}

}  // namespace

// calibrations.json is read once per process (data_json); a calibration is looked up in it at every build.
Calibration load_calibration(const std::string& name) {
  return calibration_from(detail::data_json("calibrations.json"), name,
                          detail::data_file("calibrations.json"));
}

Calibration load_calibration(const std::string& name, const std::string& file) {
  return calibration_from(detail::read_json(file, "calibration"), name, file);
}

}  // namespace seatpan::spine
