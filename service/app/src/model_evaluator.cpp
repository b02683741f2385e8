#include "seatpan/app/model_evaluator.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "seatpan/app/vibration.hpp"
#include "seatpan/optimizer/errors.hpp"
#include "seatpan/spine/anatomy.hpp"
#include "seatpan/spine/lumped_models.hpp"

namespace seatpan::app {

// The spine's own checks stay (it is a public API: tests and benches build models directly); a validated
// JobSpec never trips them.
spine::SpineModel build_model(const JobSpec& spec, double angle_deg) {
  if (spec.model != Model::fe)
    return spine::build_reference_model(std::string(name(spec.model)));  // 1-D: the angle has no effect
  spine::SpineModelSpec s;
  s.occupant = name(spec.occupant);
  s.body_mass_kg = spec.body_mass_kg;
  s.stature_m = spec.stature_m;
  s.seat_pan_angle_deg = angle_deg;
  s.mesh = name(spec.mesh);
  s.seat_contact = name(spec.seat_contact);
  s.calibration = name(spec.calibration);
  s.back_angle_deg = spec.back_angle_deg;
  s.lumbar_support_mm = spec.lumbar_support_mm;
  s.cushion_stiffness_n_per_mm3 = spec.cushion_stiffness_n_per_mm3;
  s.cushion_damping_n_s_per_mm3 = spec.cushion_damping_n_s_per_mm3;
  s.spine_share = spec.spine_share;
  return spine::build_spine_model(s);
}

spine::SpineModel build_model(const JobSpec& spec) { return build_model(spec, spec.angle_deg); }

spine::EvaluationOptions evaluation_options(const Excitation& e, const std::atomic<bool>* cancel) {
  spine::EvaluationOptions o;
  if (cancel) o.cancelled = [cancel] { return cancel->load(std::memory_order_relaxed); };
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

ModelEvaluator::ModelEvaluator(JobSpec spec, const std::atomic<bool>* cancel)
    : spec_(std::move(spec)), cancel_(cancel) {}

optimizer::Metrics ModelEvaluator::evaluate(const optimizer::DesignPoint& point) {
  const double angle = point.angle_deg();
  ++solves_;
  const auto options = evaluation_options(spec_.excitation, cancel_);
  try {
    fe::throw_if_cancelled(options.cancelled, "before the model build");
    const auto model = build_model(spec_, angle);
    fe::throw_if_cancelled(options.cancelled, "after the model build");
    const auto r = spine::evaluate(model, options);
    auto m = to_metrics(r);
    if (comfort_weighted(spec_)) {
      if (!vibration_) vibration_ = comfort_excitation(spec_);
      const auto c = assess_comfort(r, *vibration_);
      m.head_aw_ms2 = c.head.a_w_ms2;
      m.head_vdv_ms175 = c.head.vdv_ms175;
    }
    return m;
  } catch (const fe::Cancelled& e) {
    throw optimizer::Cancelled(e.what(), 0);  // the session counts the evaluations
  }
}

std::string ModelEvaluator::name() const {
  if (spec_.model != Model::fe) return std::string(app::name(spec_.model));
  return fmt::format(
      "fe/{}/{}{}{}{}", app::name(spec_.mesh),
      spec_.body_mass_kg > 0 ? fmt::format("{:g}kg", spec_.body_mass_kg)
                             : std::string(app::name(spec_.occupant)),
      spec_.seat_contact == SeatContact::rigid ? "" : "/" + std::string(app::name(spec_.seat_contact)),
      spec_.calibration == Calibration::none ? "" : "/" + std::string(app::name(spec_.calibration)),
      spec_.back_angle_deg ? fmt::format("/backrest{:g}", *spec_.back_angle_deg) : "");
}

}  // namespace seatpan::app
