#include "seatpan/app/job_json.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

namespace seatpan::app {

using nlohmann::json;

json to_json(const JobResult& r) {
  json evals = json::array();
  for (const auto& e : r.evaluations)
    evals.push_back({{"angle_deg", e.angle_deg},
                     {"objective", e.objective},
                     {"stht_peak", e.stht_peak},
                     {"disc_pressure_max_mpa", e.disc_pressure_max_mpa}});
  auto nan_to_null = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json bands = json::object();
  for (const auto& b : r.flat_bands) bands[b.label] = {b.lo_deg, b.hi_deg};
  return {{"optimal_angle_deg", r.optimal_angle_deg},
          {"objective", r.objective},
          {"stht_term", r.stht_term},
          {"pressure_term", r.pressure_term},
          {"stht_peak", r.stht_peak},
          {"stht_peak_frequency_hz", r.stht_peak_frequency_hz},
          {"disc_pressure_max_mpa", nan_to_null(r.disc_pressure_max_mpa)},
          {"disc_pressure_level", r.disc_pressure_level},
          {"disc_selection", r.disc_selection},
          {"frequencies_hz", r.frequencies_hz},
          {"evaluations", evals},
          {"stht_curve", {{"frequency_hz", r.stht_frequency_hz}, {"stht", r.stht}}},
          {"flat_band_deg", bands},
          {"on_bound", r.on_bound},
          {"warnings", r.warnings},
          {"nlopt_result", r.nlopt_result},
          {"message", r.message},
          {"elapsed_s", r.elapsed_s}};
}

json to_json(const JobSpec& s) {
  return {{"model", s.model},
          {"mesh", s.mesh},
          {"occupant", s.occupant},
          {"body_mass_kg", s.body_mass_kg},
          {"stature_m", s.stature_m},
          {"seat_contact", s.seat_contact},
          {"calibration", s.calibration},
          {"range_deg", {s.angle_min_deg, s.angle_max_deg}},
          {"weights", {s.weight_stht, s.weight_pressure}},
          {"disc", s.disc},
          {"excitation",
           {{"rms_g", s.excitation.rms_g},
            {"fmin_hz", s.excitation.fmin_hz},
            {"fmax_hz", s.excitation.fmax_hz},
            {"points", s.excitation.points}}},
          {"algorithm", s.algorithm},
          {"xtol_deg", s.xtol_deg},
          {"maxeval", s.maxeval}};
}

namespace {

double number(const json& j, const std::string& key) {
  if (!j.is_number()) throw std::invalid_argument("field '" + key + "' must be a number");
  return j.get<double>();
}
std::string text(const json& j, const std::string& key) {
  if (!j.is_string()) throw std::invalid_argument("field '" + key + "' must be a string");
  return j.get<std::string>();
}
std::pair<double, double> pair(const json& j, const std::string& key) {
  if (!j.is_array() || j.size() != 2) throw std::invalid_argument("field '" + key + "' must be [a, b]");
  return {number(j[0], key), number(j[1], key)};
}

}  // namespace

JobSpec spec_from_json(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("request must be a JSON object");
  static const std::set<std::string> known = {
      "model",     "mesh",    "occupant", "body_mass_kg", "stature_m", "seat_contact", "calibration",
      "range_deg", "weights", "disc",     "excitation",   "algorithm", "xtol_deg",     "maxeval"};
  for (const auto& [k, v] : j.items())
    if (!known.contains(k)) throw std::invalid_argument("unknown field '" + k + "'");
  JobSpec s;
  if (j.contains("model")) s.model = text(j["model"], "model");
  if (j.contains("mesh")) s.mesh = text(j["mesh"], "mesh");
  if (j.contains("occupant")) s.occupant = text(j["occupant"], "occupant");
  if (j.contains("body_mass_kg")) s.body_mass_kg = number(j["body_mass_kg"], "body_mass_kg");
  if (j.contains("stature_m")) s.stature_m = number(j["stature_m"], "stature_m");
  if (j.contains("seat_contact")) s.seat_contact = text(j["seat_contact"], "seat_contact");
  if (j.contains("calibration")) s.calibration = text(j["calibration"], "calibration");
  if (j.contains("range_deg")) std::tie(s.angle_min_deg, s.angle_max_deg) = pair(j["range_deg"], "range_deg");
  if (j.contains("weights")) std::tie(s.weight_stht, s.weight_pressure) = pair(j["weights"], "weights");
  if (j.contains("disc")) s.disc = text(j["disc"], "disc");
  if (j.contains("excitation")) {
    const auto& e = j["excitation"];
    if (!e.is_object()) throw std::invalid_argument("field 'excitation' must be an object");
    for (const auto& [k, v] : e.items()) {
      if (k == "rms_g")
        s.excitation.rms_g = number(v, "excitation.rms_g");
      else if (k == "fmin_hz")
        s.excitation.fmin_hz = number(v, "excitation.fmin_hz");
      else if (k == "fmax_hz")
        s.excitation.fmax_hz = number(v, "excitation.fmax_hz");
      else if (k == "points") {
        if (!v.is_number_integer())
          throw std::invalid_argument("field 'excitation.points' must be an integer");
        s.excitation.points = v.get<int>();
      } else
        throw std::invalid_argument("unknown field 'excitation." + k + "'");
    }
  }
  if (j.contains("algorithm")) s.algorithm = text(j["algorithm"], "algorithm");
  if (j.contains("xtol_deg")) s.xtol_deg = number(j["xtol_deg"], "xtol_deg");
  if (j.contains("maxeval")) {
    if (!j["maxeval"].is_number_integer()) throw std::invalid_argument("field 'maxeval' must be an integer");
    s.maxeval = j["maxeval"].get<int>();
  }
  validate(s);
  return s;
}

}  // namespace seatpan::app
