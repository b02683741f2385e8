#include "seatpan/optimizer/calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <stdexcept>

#include "seatpan/optimizer/algorithm.hpp"

namespace seatpan::optimizer {

namespace {

void validate(const std::vector<CalibrationParameter>& parameters, const CalibrationOptions& o) {
  if (parameters.empty()) throw std::invalid_argument("calibration: parameters: none given");
  for (const auto& p : parameters) {
    if (!std::isfinite(p.lower) || !std::isfinite(p.upper) || !(p.lower < p.upper))
      throw std::invalid_argument(
          fmt::format("calibration: parameter '{}': range [{}, {}] is not finite and increasing", p.name,
                      p.lower, p.upper));
    if (!std::isfinite(p.start) || p.start < p.lower || p.start > p.upper)
      throw std::invalid_argument(fmt::format("calibration: parameter '{}': start {} is outside [{}, {}]",
                                              p.name, p.start, p.lower, p.upper));
  }
  const auto names = local_algorithm_names();
  if (std::find(names.begin(), names.end(), o.algorithm) == names.end())
    throw std::invalid_argument(
        fmt::format("calibration: algorithm '{}' is not one of {}", o.algorithm, fmt::join(names, ", ")));
  if (o.maxeval < 1) throw std::invalid_argument("calibration: maxeval must be at least 1");
  if (!(o.xtol_rel > 0.0)) throw std::invalid_argument("calibration: xtol_rel must be positive");
}

struct Context {
  const Misfit& misfit;
  const CalibrationOptions& options;
  const CalibrationLog& log;
  std::vector<CalibrationEvaluation> evaluations;
};

double nlopt_objective(const std::vector<double>& x, std::vector<double>& /*grad: derivative-free*/,
                       void* data) {
  auto& c = *static_cast<Context*>(data);
  CalibrationEvaluation e{x, 0.0, true, {}};
  try {
    e.misfit = c.misfit(x);
    if (!std::isfinite(e.misfit)) throw std::runtime_error("the misfit is not finite");
  } catch (const std::runtime_error& err) {
    e.feasible = false;
    e.why = err.what();
    e.misfit = c.options.infeasible_misfit;
  }
  c.evaluations.push_back(e);
  if (c.log) c.log(e);
  return e.misfit;
}

}  // namespace

CalibrationResult calibrate(const std::vector<CalibrationParameter>& parameters, const Misfit& misfit,
                            const CalibrationOptions& options, const CalibrationLog& log) {
  validate(parameters, options);
  const auto n = static_cast<unsigned>(parameters.size());
  nlopt::opt opt(options.algorithm.c_str(), n);
  std::vector<double> lb, ub, x;
  for (const auto& p : parameters) lb.push_back(p.lower), ub.push_back(p.upper), x.push_back(p.start);
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  Context context{misfit, options, log, {}};
  opt.set_min_objective(nlopt_objective, &context);
  opt.set_maxeval(options.maxeval);
  opt.set_xtol_rel(options.xtol_rel);
  double best = 0.0;
  nlopt::result code = nlopt::FAILURE;
  try {
    code = opt.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {
    code = nlopt::ROUNDOFF_LIMITED;  // the best point so far stands
  }
  // NLopt returns its best point; take it from the log so that misfit and x are one evaluation.
  const auto it = std::min_element(context.evaluations.begin(), context.evaluations.end(),
                                   [](const auto& a, const auto& b) { return a.misfit < b.misfit; });
  if (it == context.evaluations.end() || !it->feasible)
    throw std::runtime_error("calibration: no feasible parameter set among " +
                             std::to_string(context.evaluations.size()) + " evaluations" +
                             (it != context.evaluations.end() ? " (last: " + it->why + ")" : ""));
  CalibrationResult r;
  r.x = it->x;
  r.misfit = it->misfit;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const auto& p = parameters[i];
    const double near = 1e-9 * (p.upper - p.lower);
    r.at_bound.push_back(r.x[i] <= p.lower + near || r.x[i] >= p.upper - near);
  }
  r.stop_reason = nlopt_result_name(static_cast<int>(code));
  r.evaluations = std::move(context.evaluations);
  return r;
}

}  // namespace seatpan::optimizer
