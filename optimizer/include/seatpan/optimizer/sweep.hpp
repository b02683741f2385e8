#pragma once
// A dense grid of angles from → to (inclusive) with the same Objective, cache, progress and
// cancellation as the optimiser: the reference against which the optimiser is verified, and the data
// of the paper's Figs. 4 and 6 (`seatpan sweep`).
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "seatpan/optimizer/band.hpp"
#include "seatpan/optimizer/cache.hpp"
#include "seatpan/optimizer/evaluator.hpp"
#include "seatpan/optimizer/objective.hpp"
#include "seatpan/optimizer/progress.hpp"
#include "seatpan/optimizer/session.hpp"

namespace seatpan::optimizer {

struct SweepOptions {
  double from_deg = 0.0, to_deg = 40.0, step_deg = 1.0;  // to - from must be a multiple of step
  double plateau_rtol = 1e-6;                            // the same flatness rule as the optimiser (band.hpp)
  double plateau_min_width = 0.1;              // pass the optimiser's xtol to compare like with like
  std::vector<double> band_rtol{0.005, 0.02};  // the flat bands reported, from the grid alone
  ProgressFn progress;
  const std::atomic<bool>* cancel = nullptr;
};

struct SweepResult {
  std::vector<EvaluationRecord> rows;  // grid order: angle, S, P, J and the terms
  std::size_t best = 0;                // row of the optimum by the plateau rule (band.hpp)
  Band plateau;                        // indices in it refer to rows
  std::vector<Band> bands;             // one per SweepOptions::band_rtol; edges known to one step
  std::vector<std::string> warnings;
  int evaluation_count = 0;  // new model solves
  int cache_hits = 0;
  double elapsed_s = 0.0;
};

// The grid: from + k·step, k = 0..K, K = (to - from)/step (the last point is exactly `to`). Throws
// std::invalid_argument for non-finite values, step <= 0, to < from, or a range not a multiple of step.
std::vector<double> sweep_grid(double from_deg, double to_deg, double step_deg);

SweepResult sweep(Evaluator& evaluator, Objective& objective, const SweepOptions& options,
                  EvaluationCache* cache = nullptr);

}  // namespace seatpan::optimizer
