#include "seatpan/app/model_evaluator.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "seatpan/spine/anatomy.hpp"
#include "seatpan/spine/lumped_models.hpp"

namespace seatpan::app {

spine::SpineModel build_model(const JobSpec& spec, double angle_deg) {
  if (!std::isfinite(angle_deg) || angle_deg < 0.0 || angle_deg > 40.0)
    throw std::invalid_argument(
        fmt::format("invalid field 'angle': {:g} deg is outside the model's 0..40 deg", angle_deg));
  if (spec.model != "fe") return spine::build_reference_model(spec.model);  // 1-D: the angle has no effect
  spine::SpineModelSpec s;
  s.occupant = spec.occupant;
  s.body_mass_kg = spec.body_mass_kg;
  s.stature_m = spec.stature_m;
  s.seat_pan_angle_deg = angle_deg;
  s.mesh = spec.mesh;
  s.seat_contact = spec.seat_contact;
  s.calibration = spec.calibration;
  return spine::build_spine_model(s);
}

spine::EvaluationOptions evaluation_options(const Excitation& e) {
  spine::EvaluationOptions o;
  o.rms_g = e.rms_g;
  o.fmin_hz = e.fmin_hz;
  o.fmax_hz = e.fmax_hz;
  o.points = e.points;
  return o;
}

optimizer::Metrics to_metrics(const spine::EvaluationResult& r) {
  optimizer::Metrics m;
  m.stht_peak = r.stht_peak;
  m.stht_peak_frequency_hz = r.stht_peak_frequency_hz;
  // Every disc with its region from the anatomy data (the objective selects among them; no discs = the
  // lumped models, which do not model them).
  for (const auto& d : r.discs)
    m.discs.push_back({d.level, spine::default_anatomy().joint(d.level).region, d.max_mpa});
  for (const auto& mode : r.modes) m.frequencies_hz.push_back(mode.frequency_hz);
  m.stht_frequency_hz = r.frequency_hz;
  m.stht = r.stht;
  m.stht_phase_deg = r.phase_deg;
  return m;
}

ModelEvaluator::ModelEvaluator(JobSpec spec) : spec_(std::move(spec)) {}

optimizer::Metrics ModelEvaluator::evaluate(const optimizer::DesignPoint& point) {
  const double angle = point.angle_deg();
  ++solves_;
  const auto model = build_model(spec_, angle);
  return to_metrics(spine::evaluate(model, evaluation_options(spec_.excitation)));
}

std::string ModelEvaluator::name() const {
  if (spec_.model != "fe") return spec_.model;
  return "fe/" + spec_.mesh + "/" +
         (spec_.body_mass_kg > 0 ? fmt::format("{:g}kg", spec_.body_mass_kg) : spec_.occupant) +
         (spec_.seat_contact == "rigid" ? "" : "/" + spec_.seat_contact) +
         (spec_.calibration == "none" ? "" : "/" + spec_.calibration);
}

}  // namespace seatpan::app
