#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "seatpan/app/job.hpp"
#include "seatpan/spine/anatomy.hpp"

namespace seatpan::app {

namespace {

void require(bool ok, const std::string& field, const std::string& why) {
  if (!ok) throw std::invalid_argument("invalid field '" + field + "': " + why);
}
bool finite(double v) { return std::isfinite(v); }

}  // namespace

// Semantic limits of a job, shared by the CLI and the service. The DDS layer adds its own transport limits
// (string and sequence bounds) before calling this.
void validate(const JobSpec& s) {
  static const std::set<std::string> models = {"fe", "lumped7", "kim4"};
  static const std::set<std::string> meshes = {"coarse", "default", "fine"};
  static const std::set<std::string> occupants = {"f05", "m50", "m95"};
  require(models.contains(s.model), "model", "'" + s.model + "' is not one of fe, lumped7, kim4");
  require(meshes.contains(s.mesh), "mesh", "'" + s.mesh + "' is not one of coarse, default, fine");
  require(s.seat_contact == "rigid" || s.seat_contact == "tissue", "seat_contact",
          "'" + s.seat_contact + "' is not one of rigid, tissue");
  require(s.calibration == "none" || s.calibration == "seated", "calibration",
          "'" + s.calibration + "' is not one of none, seated");
  require(s.calibration == "none" || s.model == "fe", "calibration", "applies to model fe only");
  require(s.calibration == "none" || s.seat_contact == "rigid", "calibration",
          "'" + s.calibration + "' sets the seat contact itself: leave seat_contact at rigid");
  const bool custom = s.body_mass_kg != 0.0 || s.stature_m != 0.0;
  if (custom) {
    require(finite(s.body_mass_kg) && s.body_mass_kg >= 40.0 && s.body_mass_kg <= 150.0, "body_mass_kg",
            "must be within 40..150 kg (both body_mass_kg and stature_m, or neither)");
    require(finite(s.stature_m) && s.stature_m >= 1.40 && s.stature_m <= 2.10, "stature_m",
            "must be within 1.40..2.10 m (both body_mass_kg and stature_m, or neither)");
  } else {
    require(occupants.contains(s.occupant), "occupant", "'" + s.occupant + "' is not one of f05, m50, m95");
  }
  require(finite(s.angle_min_deg) && finite(s.angle_max_deg), "range_deg", "must be finite");
  require(s.angle_min_deg >= 0.0 && s.angle_max_deg <= 40.0, "range_deg", "must lie within 0..40 degrees");
  require(s.angle_min_deg < s.angle_max_deg, "range_deg", "lower bound must be below the upper bound");
  if (s.model == "fe") {
    // all | a region | a level of the anatomy's joints (the FE model has a disc at every joint but C1-C2,
    // which the objective refuses at the first evaluation, naming it).
    std::set<std::string> names = {"all"};
    for (const auto& j : spine::default_anatomy().joints) names.insert({j.level, j.region});
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    require(names.contains(s.disc), "disc", "'" + s.disc + "' is not one of " + list);
  } else {
    require(!s.disc.empty(), "disc", "must be all, a region or a level (unused by model " + s.model + ")");
  }
  require(finite(s.weight_stht) && finite(s.weight_pressure), "weights", "must be finite");
  require(s.weight_stht >= 0.0 && s.weight_pressure >= 0.0, "weights", "must be non-negative");
  require(s.weight_stht > 0.0 || s.weight_pressure > 0.0, "weights", "must not both be zero");
  const auto& e = s.excitation;
  require(finite(e.rms_g) && e.rms_g > 0.0 && e.rms_g <= 1.0, "excitation.rms_g", "must be within (0, 1] g");
  require(finite(e.fmin_hz) && e.fmin_hz >= 0.1 && e.fmin_hz <= 100.0, "excitation.fmin_hz",
          "must be within 0.1..100 Hz");
  require(finite(e.fmax_hz) && e.fmax_hz >= 0.1 && e.fmax_hz <= 100.0, "excitation.fmax_hz",
          "must be within 0.1..100 Hz");
  require(e.fmin_hz < e.fmax_hz, "excitation.fmax_hz", "must be above excitation.fmin_hz");
  require(e.points >= 2 && e.points <= 5000, "excitation.points", "must be within 2..5000");
  require(!s.algorithm.empty() && s.algorithm.size() <= 64, "algorithm", "must be a non-empty name");
  require(finite(s.xtol_deg) && s.xtol_deg > 0.0 && s.xtol_deg <= 10.0, "xtol_deg", "must be within (0, 10]");
  require(s.maxeval >= 1 && s.maxeval <= 1000, "maxeval", "must be within 1..1000");
}

}  // namespace seatpan::app
