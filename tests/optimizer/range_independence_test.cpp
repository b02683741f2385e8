// The objective means the same over any range (issue 18, item 5): with fixed references J at a design
// does not depend on the search range or on where a sweep starts, so neither does the optimum. Model:
// the synthetic seat (analytic_evaluator.hpp) with weights (1, 0.1), whose exact optimum 16.25° lies
// inside every range used here (SyntheticSeat::exact_optimum). Tolerance: xtol = 0.1°.
#include <gtest/gtest.h>

#include "analytic_evaluator.hpp"
#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/sweep.hpp"

namespace seatpan::optimizer {
namespace {

using testing::SyntheticSeat;

constexpr Weights kWeights{1.0, 0.1};

OptimizeResult optimum_over(double lo, double hi) {
  auto eval = SyntheticSeat::evaluator();
  Objective j(kWeights);
  OptimizeOptions o;
  o.lower = {lo};
  o.upper = {hi};
  return optimize(eval, j, o);
}

TEST(RangeIndependence, WideningTheRangeAroundAnInteriorOptimumMovesItByLessThanXtol) {
  const double exact = SyntheticSeat::exact_optimum(kWeights.stht, kWeights.pressure);
  ASSERT_GT(exact, 14.0);
  ASSERT_LT(exact, 18.0);
  const OptimizeResult narrow = optimum_over(12.0, 20.0);
  EXPECT_NEAR(narrow.angle_deg(), exact, 0.1);
  EXPECT_FALSE(narrow.on_bound);
  for (const auto& [lo, hi] : {std::pair{8.0, 25.0}, std::pair{0.0, 40.0}, std::pair{10.0, 40.0}}) {
    SCOPED_TRACE(::testing::Message() << "range [" << lo << ", " << hi << "]");
    const OptimizeResult wide = optimum_over(lo, hi);
    EXPECT_LT(std::fabs(wide.angle_deg() - narrow.angle_deg()), 0.1);
    EXPECT_NEAR(wide.angle_deg(), exact, 0.1);
    EXPECT_FALSE(wide.on_bound);
  }
}

TEST(RangeIndependence, TheSweepOptimumDoesNotDependOnWhereTheSweepStarts) {
  // The case: sweeps over 8–20° and 13–25° (the old normalisation at the first angle reported
  // different optima). Both grids contain the same 0.25° points around the optimum.
  auto run = [](double from, double to) {
    auto eval = SyntheticSeat::evaluator();
    Objective j(kWeights);
    SweepOptions so;
    so.from_deg = from;
    so.to_deg = to;
    so.step_deg = 0.25;
    return sweep(eval, j, so);
  };
  const SweepResult a = run(8.0, 20.0), b = run(13.0, 25.0);
  EXPECT_DOUBLE_EQ(a.rows[a.best].angle_deg(), b.rows[b.best].angle_deg());
  EXPECT_NEAR(a.rows[a.best].angle_deg(), SyntheticSeat::exact_optimum(kWeights.stht, kWeights.pressure),
              0.125);
  // The 0.5 % band (about [14, 19]°) lies inside both grids: both starts give the same one. (The 2 % band
  // reaches below 13°, where the second grid does not go.)
  EXPECT_DOUBLE_EQ(a.bands[0].lo[0], b.bands[0].lo[0]);
  EXPECT_DOUBLE_EQ(a.bands[0].hi[0], b.bands[0].hi[0]);
  EXPECT_GT(a.bands[0].lo[0], 13.0);
  EXPECT_LT(a.bands[0].hi[0], 20.0);
}

TEST(RangeIndependence, JAtAPointIsTheSameWhateverTheRange) {
  auto eval1 = SyntheticSeat::evaluator(), eval2 = SyntheticSeat::evaluator();
  Objective j1(kWeights), j2(kWeights);
  SweepOptions s1, s2;
  s1.from_deg = 0.0;
  s1.to_deg = 20.0;
  s2.from_deg = 15.0;
  s2.to_deg = 40.0;
  const SweepResult a = sweep(eval1, j1, s1), b = sweep(eval2, j2, s2);
  for (double angle : {15.0, 17.0, 20.0}) {
    const auto& ra = a.rows.at(static_cast<std::size_t>(angle - 0.0));
    const auto& rb = b.rows.at(static_cast<std::size_t>(angle - 15.0));
    ASSERT_DOUBLE_EQ(ra.angle_deg(), angle);
    ASSERT_DOUBLE_EQ(rb.angle_deg(), angle);
    EXPECT_EQ(ra.objective, rb.objective);
    // And it is the closed form w_s·S/1.0 + w_p·P/0.46.
    EXPECT_DOUBLE_EQ(ra.objective,
                     kWeights.stht * SyntheticSeat::stht(angle) / kSthtReference +
                         kWeights.pressure * SyntheticSeat::pressure(angle) / kDiscPressureReferenceMpa);
  }
}

}  // namespace
}  // namespace seatpan::optimizer
