#include "seatpan/app/job.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/errors.hpp"

namespace seatpan::app {

namespace {

double value_or_nan(const std::optional<double>& v) {
  return v ? *v : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

JobResult run_job(const JobSpec& spec, const ProgressFn& progress, const std::atomic<bool>* cancel) {
  validate(spec);
  const auto t0 = std::chrono::steady_clock::now();

  ModelEvaluator evaluator(spec);
  optimizer::Objective objective(optimizer::Weights{spec.weight_stht, spec.weight_pressure},
                                 optimizer::DiscSelection{spec.disc});
  optimizer::OptimizeOptions options;
  options.lower = {spec.angle_min_deg};
  options.upper = {spec.angle_max_deg};
  options.algorithm = spec.algorithm;
  options.xtol = spec.xtol_deg;
  options.maxeval = spec.maxeval;
  options.cancel = cancel;
  if (progress) {
    options.progress = [&progress](const optimizer::Progress& p) {
      progress(Progress{p.evaluations, p.budget, p.best_angle_deg(), p.best_objective, p.phase});
    };
  }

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
  for (const auto& t : r.optimum.value.terms) {
    if (t.name == "stht") out.stht_term = t.contribution;
    if (t.name == "pressure") out.pressure_term = t.contribution;
  }
  out.stht_peak = r.metrics.stht_peak;
  out.stht_peak_frequency_hz = r.metrics.stht_peak_frequency_hz;
  out.disc_pressure_max_mpa = value_or_nan(r.optimum.disc_pressure_max_mpa);
  out.disc_pressure_level = r.optimum.disc_pressure_level;
  out.disc_selection = spec.disc;
  out.frequencies_hz = r.metrics.frequencies_hz;
  out.stht_frequency_hz = r.metrics.stht_frequency_hz;
  out.stht = r.metrics.stht;
  for (const auto& e : r.evaluations)
    out.evaluations.push_back(
        {e.angle_deg(), e.objective, value_or_nan(e.stht_peak), value_or_nan(e.disc_pressure_max_mpa)});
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
  out.nlopt_result = r.nlopt_result;
  // Warnings first: the DDS result bounds the message and truncates its end.
  for (const auto& w : out.warnings) out.message += "warning: " + w + "; ";
  out.message += r.stop_reason;
  out.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace seatpan::app
