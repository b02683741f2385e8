#include "seatpan/app/job.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "seatpan/app/design_job.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/schema.hpp"
#include "seatpan/app/vibration.hpp"
#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/errors.hpp"
#include "seatpan/optimizer/sweep.hpp"

namespace seatpan::app {

namespace {

double value_or_nan(const std::optional<double>& v) {
  return v ? *v : std::numeric_limits<double>::quiet_NaN();
}

Evaluation evaluation(const optimizer::EvaluationRecord& e) {
  return {e.angle_deg(),
          e.objective,
          value_or_nan(e.stht_peak),
          value_or_nan(e.disc_pressure_max_mpa),
          e.disc_pressure_level,
          value_or_nan(e.value.term(optimizer::StandardTerm::head_aw).value),
          value_or_nan(e.value.term(optimizer::StandardTerm::head_vdv).value)};
}

optimizer::Objective objective_of(const JobSpec& spec) {
  return optimizer::Objective(
      optimizer::Weights{spec.weight_stht, spec.weight_pressure, spec.weight_head_aw, spec.weight_head_vdv},
      optimizer::DiscSelection{spec.disc});
}

// A vibration other than the sine enters only the comfort terms: say so when none is weighted.
std::vector<std::string> vibration_warnings(const JobSpec& spec) {
  if (spec.vibration.form == "sine" || comfort_weighted(spec)) return {};
  return {
      fmt::format("excitation '{}' enters only the comfort terms, and weight_head_aw and "
                  "weight_head_vdv are 0: J is of the STHT and disc pressure alone (--weight-head-aw, "
                  "--weight-head-vdv)",
                  spec.vibration.form)};
}

optimizer::ProgressFn progress_of(const ProgressFn& progress) {
  if (!progress) return {};
  return [&progress](const optimizer::Progress& p) {
    progress(Progress{p.evaluations, p.budget, p.best_angle_deg(), p.best_objective, p.phase});
  };
}

}  // namespace

SweepResult run_sweep(const JobSpec& spec, double step_deg, const ProgressFn& progress,
                      const std::atomic<bool>* cancel) {
  validate(spec);
  ModelEvaluator evaluator(spec, cancel);
  optimizer::Objective objective = objective_of(spec);
  optimizer::SweepOptions options;
  options.from_deg = spec.angle_min_deg;
  options.to_deg = spec.angle_max_deg;
  options.step_deg = step_deg;
  options.progress = progress_of(progress);
  options.cancel = cancel;
  optimizer::SweepResult r;
  try {
    r = optimizer::sweep(evaluator, objective, options);
  } catch (const optimizer::Cancelled& e) {
    throw JobCancelled(e.what());
  } catch (const optimizer::EvaluationError& e) {
    throw std::runtime_error(e.what());
  }
  SweepResult out;
  for (const auto& row : r.rows) out.rows.push_back(evaluation(row));
  out.best = r.best;
  // A grid knows each edge to one step (the sweep's own resolution), so it is reported as located.
  for (const auto& b : r.bands)
    out.flat_bands.push_back({fmt::format("{:g}%", 100.0 * b.rtol), b.lo.front(), b.hi.front(), true});
  out.warnings = vibration_warnings(spec);
  out.warnings.insert(out.warnings.end(), r.warnings.begin(), r.warnings.end());
  out.evaluation_count = r.evaluation_count;
  out.elapsed_s = r.elapsed_s;
  return out;
}

JobResult run_job(const JobSpec& spec, const ProgressFn& progress, const std::atomic<bool>* cancel) {
  validate(spec);
  // Design variables named: the n-variable search (design_job.hpp); otherwise the 1-D search below.
  if (!spec.vary.empty()) return run_design_job(spec, progress, cancel);
  const auto t0 = std::chrono::steady_clock::now();

  ModelEvaluator evaluator(spec, cancel);
  optimizer::Objective objective = objective_of(spec);
  optimizer::OptimizeOptions options;
  options.lower = {spec.angle_min_deg};
  options.upper = {spec.angle_max_deg};
  options.algorithm = spec.algorithm;
  options.xtol = spec.xtol_deg;
  options.maxeval = spec.maxeval;
  options.cancel = cancel;
  options.progress = progress_of(progress);

  optimizer::OptimizeResult r;
  try {
    r = optimizer::optimize(evaluator, objective, options);
  } catch (const optimizer::Cancelled& e) {
    throw JobCancelled(e.what());
  } catch (const optimizer::EvaluationError& e) {
    throw std::runtime_error(e.what());
  }

  JobResult out;
  out.optimal_angle_deg = r.angle_deg();
  out.objective = r.optimum.objective;
  out.stht_term = r.optimum.value.term(optimizer::StandardTerm::stht).contribution;
  out.pressure_term = r.optimum.value.term(optimizer::StandardTerm::pressure).contribution;
  out.head_aw_term = r.optimum.value.term(optimizer::StandardTerm::head_aw).contribution;
  out.head_vdv_term = r.optimum.value.term(optimizer::StandardTerm::head_vdv).contribution;
  out.head_aw_ms2 = r.metrics.head_aw_ms2;
  out.head_vdv_ms175 = r.metrics.head_vdv_ms175;
  out.stht_peak = r.metrics.stht_peak;
  out.stht_peak_frequency_hz = r.metrics.stht_peak_frequency_hz;
  out.disc_pressure_max_mpa = value_or_nan(r.optimum.disc_pressure_max_mpa);
  out.disc_pressure_level = r.optimum.disc_pressure_level;
  out.disc_selection = spec.disc;
  out.frequencies_hz = r.metrics.frequencies_hz;
  out.stht_frequency_hz = r.metrics.stht_frequency_hz;
  out.stht = r.metrics.stht;
  for (const auto& e : r.evaluations) out.evaluations.push_back(evaluation(e));
  for (const auto& b : r.bands) out.flat_bands.push_back({b.label(), b.lo.front(), b.hi.front(), b.located});
  out.on_bound = r.on_bound;
  if (r.on_bound)
    out.warnings.push_back(fmt::format(
        "the optimum {:.3f} deg lies on a bound of the range [{:g}, {:g}] deg: J still falls towards it, so "
        "the best angle may lie beyond the range",
        out.optimal_angle_deg, spec.angle_min_deg, spec.angle_max_deg));
  for (const auto& b : out.flat_bands)
    if (b.label == "0.5%" && b.hi_deg - b.lo_deg > kWideBandDeg)
      out.warnings.push_back(
          fmt::format("J is within 0.5 % of its minimum over [{:.2f}, {:.2f}] deg ({:.1f} deg wide): any "
                      "angle in this band "
                      "is as good as the optimum",
                      b.lo_deg, b.hi_deg, b.hi_deg - b.lo_deg));
  out.warnings.insert(out.warnings.end(), r.warnings.begin(), r.warnings.end());
  const auto vw = vibration_warnings(spec);
  out.warnings.insert(out.warnings.end(), vw.begin(), vw.end());
  out.nlopt_result = r.nlopt_result;
  // Warnings first: the DDS result bounds the message and truncates its end.
  for (const auto& w : out.warnings) out.message += "warning: " + w + "; ";
  out.message += r.stop_reason;
  out.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace seatpan::app
