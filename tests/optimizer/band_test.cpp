// Bands of the minimum (band.hpp): the rule on hand-made logs, where the answer is by inspection, and the
// driver's band phase on analytic functions whose bands are known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_evaluator.hpp"
#include "seatpan/optimizer/band.hpp"
#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/sweep.hpp"

namespace seatpan::optimizer {
namespace {

using testing::stht_only;

std::vector<EvaluationRecord> log_of(const std::vector<std::pair<double, double>>& xj) {
  std::vector<EvaluationRecord> log;
  for (const auto& [x, j] : xj) {
    EvaluationRecord r;
    r.x = {x};
    r.objective = j;
    log.push_back(r);
  }
  return log;
}

TEST(Band, ThePlateauRuleReportsTheLowestAngleOfTheContiguousFlatRun) {
  // Evaluation order is not angle order; 30 deg is flat but separated from the run by 25 deg.
  const auto log = log_of({{20, 1.0}, {10, 1.5}, {18, 1.0}, {22, 1.0}, {25, 1.2}, {30, 1.0}, {15, 1.1}});
  const Band p = find_band(log, 1e-6);
  EXPECT_TRUE(is_plateau(p, 0.1));
  EXPECT_DOUBLE_EQ(p.lo[0], 18.0);
  EXPECT_DOUBLE_EQ(p.hi[0], 22.0);
  EXPECT_EQ(p.points, 3u);
  EXPECT_DOUBLE_EQ(log[reported_point(log, 1e-6, 0.1)].x[0], 18.0);
  ASSERT_TRUE(p.below && p.above);
  EXPECT_DOUBLE_EQ(log[*p.below].x[0], 15.0);
  EXPECT_DOUBLE_EQ(log[*p.above].x[0], 25.0);
  // The same log at 15 %: 1.1 and 1.15 join, 1.2 does not.
  const Band wide = find_band(log, 0.15);
  EXPECT_DOUBLE_EQ(wide.lo[0], 15.0);
  EXPECT_DOUBLE_EQ(wide.hi[0], 22.0);
}

TEST(Band, NarrowFlatSetIsASmoothMinimumAndTheBestPointIsReported) {
  const auto log = log_of({{10, 1.2}, {16.95, 1.0 + 1e-8}, {17.0, 1.0}, {20, 1.1}});
  const Band p = find_band(log, 1e-6);
  EXPECT_FALSE(is_plateau(p, 0.1));  // 0.05 deg wide < min_width
  EXPECT_DOUBLE_EQ(log[reported_point(log, 1e-6, 0.1)].x[0], 17.0);
  EXPECT_DOUBLE_EQ(p.lo[0], 16.95);
}

TEST(Band, ToleranceIsRelativeToTheMinimum) {
  const auto log = log_of({{10, 100.0}, {11, 100.005}, {12, 100.2}});
  EXPECT_TRUE(is_plateau(find_band(log, 1e-4), 0.1));   // tol = 0.01
  EXPECT_FALSE(is_plateau(find_band(log, 1e-6), 0.1));  // tol = 1e-4
  EXPECT_DOUBLE_EQ(find_band(log, 0.005).hi[0], 12.0);  // 100.2 <= 100.5
  EXPECT_THROW(find_band(log, -1.0), std::invalid_argument);
  EXPECT_THROW(find_band({}, 1e-6), std::logic_error);
}

TEST(Band, TwoDimensionsReportTheBoundingBoxAndTheBestPoint) {
  std::vector<EvaluationRecord> log(3);
  log[0].x = {1, 5};
  log[0].objective = 2.0;
  log[1].x = {3, 4};
  log[1].objective = 2.0;
  log[2].x = {2, 9};
  log[2].objective = 3.0;
  const Band p = find_band(log, 1e-6);
  EXPECT_EQ(p.lo, (std::vector<double>{1, 4}));
  EXPECT_EQ(p.hi, (std::vector<double>{3, 5}));
  EXPECT_EQ(reported_point(log, 1e-6, 0.1), 0u);  // tie → lexicographically smallest x
  EXPECT_FALSE(is_plateau(p, 0.1));
}

TEST(Band, EdgeProbeHalvesTheWiderGapAndTestsAnUnevaluatedBoundFirst) {
  // In the band: 18, 20, 22; outside: 10 (below), none above → the upper edge lies in [22, 40].
  const auto log = log_of({{20, 1.0}, {18, 1.001}, {22, 1.002}, {10, 1.5}});
  const Band b = find_band(log, 0.005);
  double gap = 0.0;
  EXPECT_DOUBLE_EQ(*next_edge_probe(b, log, 0.0, 40.0, 0.1, &gap), 40.0);  // gap 18 > 8: the bound
  EXPECT_DOUBLE_EQ(gap, 18.0);
  const auto more = log_of({{20, 1.0}, {18, 1.001}, {22, 1.002}, {10, 1.5}, {40, 2.0}});
  EXPECT_DOUBLE_EQ(*next_edge_probe(find_band(more, 0.005), more, 0.0, 40.0, 0.1), 31.0);  // midpoint
  // Edges within xtol on both sides: nothing left to do.
  const auto done = log_of({{20, 1.0}, {19.95, 1.5}, {20.05, 1.5}});
  EXPECT_FALSE(next_edge_probe(find_band(done, 0.005), done, 0.0, 40.0, 0.1).has_value());
}

// J = 1 + c·(θ - 20)²: the band at rtol is exactly 20 ± sqrt(rtol/c) (J_min = 1).
constexpr double kCurv = 2.2e-4;
double half_width(double rtol) { return std::sqrt(rtol / kCurv); }

TEST(BandPhase, BandsOfAParabolaAreItsExactIntervalsWithinXtol) {
  auto eval = stht_only("parabola",
                        [](const std::vector<double>& x) { return 1.0 + kCurv * std::pow(x[0] - 20, 2); });
  Objective j({1.0, 0.0});
  OptimizeOptions o;
  const OptimizeResult r = optimize(eval, j, o);
  ASSERT_EQ(r.bands.size(), 2u);
  for (const auto& b : r.bands) {
    SCOPED_TRACE(b.label());
    const double lo = 20.0 - half_width(b.rtol), hi = 20.0 + half_width(b.rtol);
    EXPECT_TRUE(b.located) << r.stop_reason;
    // The reported ends are evaluated points inside the band, within xtol of the exact edges.
    EXPECT_GE(b.lo[0], lo - 1e-9);
    EXPECT_LE(b.lo[0], lo + o.xtol);
    EXPECT_LE(b.hi[0], hi + 1e-9);
    EXPECT_GE(b.hi[0], hi - o.xtol);
    // And the true edge lies in the reported uncertainty interval.
    EXPECT_LE(b.lo_outer[0], lo);
    EXPECT_GE(b.hi_outer[0], hi);
  }
  EXPECT_EQ(r.bands[0].label(), "0.5%");
  EXPECT_EQ(r.bands[1].label(), "2%");
  EXPECT_LE(r.search_points, o.maxeval);
  EXPECT_LE(r.band_points, o.band_maxeval);
  EXPECT_EQ(eval.calls, r.search_points + r.band_points);
  EXPECT_FALSE(r.on_bound);
  EXPECT_NEAR(r.angle_deg(), 20.0, o.xtol);
}

TEST(BandPhase, AnExactlyFlatRegionIsThePlateauAndTheBandsSurroundIt) {
  // Flat on [16, 24]; J rises 1 % per degree outside: the 0.5 % band is [15.5, 24.5], the 2 % band [14, 26].
  auto eval = stht_only("flat-bottom", [](const std::vector<double>& x) {
    return 1.0 + 0.01 * std::max(0.0, std::fabs(x[0] - 20.0) - 4.0);
  });
  Objective j({1.0, 0.0});
  OptimizeOptions o;
  const OptimizeResult r = optimize(eval, j, o);
  EXPECT_TRUE(is_plateau(r.plateau, o.xtol));
  EXPECT_NEAR(r.plateau.lo[0], 16.0, o.xtol);
  EXPECT_NEAR(r.plateau.hi[0], 24.0, o.xtol);
  EXPECT_NEAR(r.angle_deg(), 16.0, o.xtol);  // the plateau rule: its lowest angle
  const double exact[2][2] = {{15.5, 24.5}, {14.0, 26.0}};
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE(r.bands[k].label());
    EXPECT_TRUE(r.bands[k].located);
    EXPECT_NEAR(r.bands[k].lo[0], exact[k][0], o.xtol);
    EXPECT_NEAR(r.bands[k].hi[0], exact[k][1], o.xtol);
  }
}

TEST(BandPhase, ABandReachingTheBoundEndsAtTheBound) {
  // Minimum at 38 deg, J within 0.5 % up to 40: the upper edge of every band is the bound itself.
  auto eval =
      stht_only("near-top", [](const std::vector<double>& x) { return 1.0 + 1e-4 * std::pow(x[0] - 38, 2); });
  Objective j({1.0, 0.0});
  const OptimizeResult r = optimize(eval, j, OptimizeOptions{});
  for (const auto& b : r.bands) {
    EXPECT_TRUE(b.located);
    EXPECT_DOUBLE_EQ(b.hi[0], 40.0);
    EXPECT_NEAR(b.lo[0], 38.0 - std::sqrt(b.rtol / 1e-4), 0.1);
  }
}

TEST(BandPhase, AnExhaustedBandBudgetSaysHowWellTheEdgesAreKnown) {
  auto eval = stht_only("parabola",
                        [](const std::vector<double>& x) { return 1.0 + kCurv * std::pow(x[0] - 20, 2); });
  Objective j({1.0, 0.0});
  OptimizeOptions o;
  o.band_maxeval = 0;  // bands from the search's points only
  const OptimizeResult r = optimize(eval, j, o);
  EXPECT_EQ(r.band_points, 0);
  bool any_unlocated = false;
  for (const auto& b : r.bands) {
    // Never overstated: the true edges lie inside the reported uncertainty intervals.
    EXPECT_LE(b.lo_outer[0], 20.0 - half_width(b.rtol));
    EXPECT_GE(b.lo[0], 20.0 - half_width(b.rtol) - 1e-9);
    EXPECT_GE(b.hi_outer[0], 20.0 + half_width(b.rtol));
    EXPECT_LE(b.hi[0], 20.0 + half_width(b.rtol) + 1e-9);
    any_unlocated = any_unlocated || !b.located;
  }
  ASSERT_TRUE(any_unlocated);  // the search alone does not locate 4 edges to 0.1 deg
  bool warned = false;
  for (const auto& w : r.warnings) warned = warned || w.find("band") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(OnBound, TrueWhenJFallsToTheBoundFalseInside) {
  auto falling = stht_only("falling", [](const std::vector<double>& x) { return 2.0 - x[0] / 100.0; });
  Objective j1({1.0, 0.0});
  const OptimizeResult top = optimize(falling, j1, OptimizeOptions{});
  EXPECT_TRUE(top.on_bound);
  ASSERT_EQ(top.at_bound.size(), 1u);
  EXPECT_TRUE(top.at_bound[0]);
  EXPECT_NEAR(top.angle_deg(), 40.0, 0.1);

  auto bowl =
      stht_only("bowl", [](const std::vector<double>& x) { return 1.0 + std::pow(x[0] - 14.8, 2) / 400; });
  Objective j2({1.0, 0.0});
  EXPECT_FALSE(optimize(bowl, j2, OptimizeOptions{}).on_bound);
  // The same bowl searched over [15, 40]: its minimum 14.8 is outside, the answer the lower bound.
  auto bowl2 =
      stht_only("bowl", [](const std::vector<double>& x) { return 1.0 + std::pow(x[0] - 14.8, 2) / 400; });
  Objective j3({1.0, 0.0});
  OptimizeOptions o;
  o.lower = {15.0};
  const OptimizeResult low = optimize(bowl2, j3, o);
  EXPECT_TRUE(low.on_bound);
  EXPECT_NEAR(low.angle_deg(), 15.0, 0.1);
}

TEST(SweepBands, TheGridGivesEachBandToOneStep) {
  auto eval = stht_only("parabola",
                        [](const std::vector<double>& x) { return 1.0 + kCurv * std::pow(x[0] - 20, 2); });
  Objective j({1.0, 0.0});
  SweepOptions so;
  so.step_deg = 0.5;
  const SweepResult s = sweep(eval, j, so);
  ASSERT_EQ(s.bands.size(), 2u);
  for (const auto& b : s.bands) {
    EXPECT_NEAR(b.lo[0], 20.0 - half_width(b.rtol), 0.5);
    EXPECT_GE(b.lo[0], 20.0 - half_width(b.rtol));
    EXPECT_NEAR(b.hi[0], 20.0 + half_width(b.rtol), 0.5);
    EXPECT_LE(b.hi[0], 20.0 + half_width(b.rtol));
  }
}

}  // namespace
}  // namespace seatpan::optimizer
