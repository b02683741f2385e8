#pragma once
// Calibration: a bounded, derivative-free fit of model parameters to named data. The caller supplies the
// misfit (e.g. Σ ln(model/data)²); this piece knows nothing of the model, only "parameters → misfit".
// A misfit that throws std::runtime_error marks an infeasible parameter set (an unstable model, say): it
// scores `infeasible_misfit`, and the fit moves away from it. Every evaluation is kept, so the fit can be
// reported and reproduced.
#include <functional>
#include <string>
#include <vector>

namespace seatpan::optimizer {

struct CalibrationParameter {
  std::string name;
  double lower = 0.0, upper = 0.0;  // the physiological range; lower < upper, both finite
  double start = 0.0;               // the data-file value, inside [lower, upper]
};

struct CalibrationOptions {
  std::string algorithm = "LN_BOBYQA";  // one of local_algorithm_names() (derivative-free, deterministic)
  int maxeval = 60;
  double xtol_rel = 1e-3;
  double infeasible_misfit = 100.0;  // must exceed every feasible misfit
};

struct CalibrationEvaluation {
  std::vector<double> x;
  double misfit = 0.0;
  bool feasible = true;
  std::string why;  // the infeasible point's message
};

struct CalibrationResult {
  std::vector<double> x;  // best point
  double misfit = 0.0;
  std::vector<bool> at_bound;  // per parameter: within 1e-9 of a range end (the fit wanted to go further)
  std::string stop_reason;     // NLopt's result name
  std::vector<CalibrationEvaluation> evaluations;
};

using Misfit = std::function<double(const std::vector<double>& x)>;
using CalibrationLog = std::function<void(const CalibrationEvaluation&)>;

// Throws std::invalid_argument naming the field for an empty parameter list, a bad range or start, an
// unknown algorithm, maxeval < 1 or xtol_rel <= 0; std::runtime_error when no evaluated point was feasible.
CalibrationResult calibrate(const std::vector<CalibrationParameter>& parameters, const Misfit& misfit,
                            const CalibrationOptions& options = {}, const CalibrationLog& log = {});

}  // namespace seatpan::optimizer
