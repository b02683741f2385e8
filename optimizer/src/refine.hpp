#pragma once
// The 1-D refinement after the NLopt phases (private to the driver): golden-section bracketing of the
// best point, bisection of a plateau's edges, and of the flat bands' edges. See driver.hpp for why.
#include <vector>

#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/session.hpp"

namespace seatpan::optimizer::detail {

// Appends a "bracket" and/or "plateau" report (only for phases that ran or had something to do).
void refine_1d(EvaluationSession& session, double lower, double upper, double xtol, double plateau_rtol,
               std::vector<PhaseReport>& reports);

// The "band" phase: bisects the edges of the bands at `rtols` (band.hpp), the least well known edge
// first, until each is within xtol or `budget` new points are spent. Appends one "band" report.
void locate_bands(EvaluationSession& session, double lower, double upper, double xtol,
                  const std::vector<double>& rtols, int budget, std::vector<PhaseReport>& reports);

// Nearest evaluated angles either side of x0 (the bounds when there are none).
void neighbours_1d(const std::vector<EvaluationRecord>& log, double x0, double lower, double upper,
                   double& below, double& above);

}  // namespace seatpan::optimizer::detail
