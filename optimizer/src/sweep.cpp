#include "seatpan/optimizer/sweep.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace seatpan::optimizer {

std::vector<double> sweep_grid(double from, double to, double step) {
  if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step))
    throw std::invalid_argument(
        fmt::format("sweep: from ({}), to ({}) and step ({}) must be finite", from, to, step));
  if (step <= 0.0) throw std::invalid_argument(fmt::format("sweep: step must be > 0, got {}", step));
  if (to < from) throw std::invalid_argument(fmt::format("sweep: to ({}) must be >= from ({})", to, from));
  const double intervals = (to - from) / step;
  const double k = std::round(intervals);
  // 1e-6 of a step absorbs decimal step sizes (0.1 is not exact in binary) but not a real mismatch.
  if (std::fabs(intervals - k) > 1e-6)
    throw std::invalid_argument(
        fmt::format("sweep: the range to - from = {} is not a multiple of step = {} ({} steps)", to - from,
                    step, intervals));
  if (k > 1e6) throw std::invalid_argument(fmt::format("sweep: {} points is too many (limit 1e6)", k + 1));
  const auto n = static_cast<std::size_t>(k);
  std::vector<double> grid(n + 1);
  // from + i·step, not accumulated, so the angles are the decimal ones a user expects; last = to.
  for (std::size_t i = 0; i < n; ++i) grid[i] = from + static_cast<double>(i) * step;
  grid[n] = to;
  return grid;
}

SweepResult sweep(Evaluator& evaluator, Objective& objective, const SweepOptions& options,
                  EvaluationCache* cache) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<double> grid = sweep_grid(options.from_deg, options.to_deg, options.step_deg);
  if (!(std::isfinite(options.plateau_min_width) && options.plateau_min_width >= 0.0))
    throw std::invalid_argument("sweep: plateau_min_width must be finite and >= 0");

  for (double r : options.band_rtol)
    if (!(std::isfinite(r) && r >= 0.0 && r < 1.0))
      throw std::invalid_argument(fmt::format("sweep: band_rtol values must be within [0, 1), got {}", r));
  EvaluationSession session(evaluator, objective, cache, static_cast<int>(grid.size()), options.progress,
                            options.cancel);
  session.set_phase("sweep");

  SweepResult out;
  out.rows.reserve(grid.size());
  for (double a : grid) out.rows.push_back(session.evaluate({a}));
  out.plateau = find_band(out.rows, options.plateau_rtol);
  out.best = reported_point(out.rows, options.plateau_rtol, options.plateau_min_width);
  for (double r : options.band_rtol) out.bands.push_back(find_band(out.rows, r));
  out.warnings = objective.warnings();
  out.evaluation_count = session.new_evaluations();
  out.cache_hits = session.cache_hits();
  out.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace seatpan::optimizer
