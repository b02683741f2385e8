// The sweep: grid construction and validation, rows, shared cache with the optimiser, progress.
#include <gtest/gtest.h>

#include <atomic>

#include "analytic_evaluator.hpp"
#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/errors.hpp"
#include "seatpan/optimizer/sweep.hpp"

namespace seatpan::optimizer {
namespace {

using testing::SyntheticSeat;

TEST(SweepGrid, InclusiveDecimalGridAndValidation) {
  const auto g = sweep_grid(0.0, 40.0, 0.1);
  ASSERT_EQ(g.size(), 401u);
  EXPECT_DOUBLE_EQ(g[173], 17.3);  // from + k·step, not an accumulated sum
  EXPECT_DOUBLE_EQ(g.back(), 40.0);
  EXPECT_EQ(sweep_grid(5.0, 5.0, 1.0).size(), 1u);
  EXPECT_THROW(sweep_grid(0.0, 40.0, 0.0), std::invalid_argument);
  EXPECT_THROW(sweep_grid(0.0, 40.0, -1.0), std::invalid_argument);
  EXPECT_THROW(sweep_grid(40.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(sweep_grid(0.0, 40.0, 3.0), std::invalid_argument);  // 40 is not a multiple of 3
  EXPECT_THROW(sweep_grid(0.0, std::numeric_limits<double>::quiet_NaN(), 1.0), std::invalid_argument);
}

TEST(Sweep, RowsCarryAngleSthtPressureAndObjective) {
  auto eval = SyntheticSeat::evaluator();
  Objective j({1.0, 1.0});
  SweepOptions o;
  o.step_deg = 5.0;
  int reports = 0;
  o.progress = [&](const Progress& p) {
    ++reports;
    EXPECT_EQ(p.budget, 9);  // the grid points: no reference point any more (fixed references)
  };
  const SweepResult s = sweep(eval, j, o);
  ASSERT_EQ(s.rows.size(), 9u);
  EXPECT_EQ(reports, 9);  // one report per row
  EXPECT_EQ(eval.calls, 9);
  for (const auto& row : s.rows) {
    EXPECT_DOUBLE_EQ(*row.stht_peak, SyntheticSeat::stht(row.angle_deg()));
    EXPECT_DOUBLE_EQ(*row.disc_pressure_max_mpa, SyntheticSeat::pressure(row.angle_deg()));
    EXPECT_EQ(row.disc_pressure_level, "L4-L5");
    EXPECT_DOUBLE_EQ(row.objective, SyntheticSeat::stht(row.angle_deg()) / kSthtReference +
                                        SyntheticSeat::pressure(row.angle_deg()) / kDiscPressureReferenceMpa);
  }
}

TEST(Sweep, SharedCacheServesTheOptimiser) {
  auto eval = SyntheticSeat::evaluator();
  EvaluationCache cache;
  Objective j({1.0, 1.0});
  SweepOptions so;
  so.step_deg = 0.5;
  const SweepResult s = sweep(eval, j, so, &cache);
  const int after_sweep = eval.calls;
  const OptimizeResult r = optimize(eval, j, OptimizeOptions{}, &cache);  // same objective
  EXPECT_EQ(eval.calls - after_sweep, r.evaluation_count);
  EXPECT_LT(r.evaluation_count, static_cast<int>(r.evaluations.size()));  // some points came from the sweep
  // A cached point has the same J in both runs.
  int shared = 0;
  for (const auto& e : r.evaluations)
    for (const auto& row : s.rows)
      if (e.from_cache && row.x == e.x) {
        EXPECT_EQ(row.objective, e.objective);
        ++shared;
      }
  EXPECT_GT(shared, 0);
}

TEST(Sweep, CancelStopsBetweenRows) {
  auto eval = SyntheticSeat::evaluator();
  Objective j({1.0, 1.0});
  std::atomic<bool> cancel{false};
  SweepOptions o;
  o.step_deg = 1.0;
  o.cancel = &cancel;
  o.progress = [&](const Progress& p) { cancel = p.evaluations >= 3; };
  EXPECT_THROW(sweep(eval, j, o), Cancelled);
  EXPECT_EQ(eval.calls, 3);
}

}  // namespace
}  // namespace seatpan::optimizer
