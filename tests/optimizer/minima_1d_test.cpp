// The default strategy on 1-D analytic functions with known minima, over the seat range 0–40°.
// Reference: the exact minimiser of each function; tolerance: xtol = 0.1 deg (the driver's contract).
// Budget: <= 25 evaluations, the figure the coarse-spine test will demand; and the answer must also be
// within 0.1 deg of the argmin of a dense 0.1 deg sweep (the spine test's comparison, rehearsed here).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic_evaluator.hpp"
#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/sweep.hpp"

namespace seatpan::optimizer {
namespace {

using testing::stht_only;

struct Case {
  const char* name;
  double minimiser;
  double (*f)(double);
};

const Case kCases[] = {
    {"smooth-quadratic", 14.8, [](double a) { return 1.0 + (a - 14.8) * (a - 14.8) / 400.0; }},
    {"abs-kink", 17.3, [](double a) { return 1.0 + std::fabs(a - 17.3) / 40.0; }},
    // A peak over frequency is a max of smooth curves: an asymmetric V.
    {"max-of-two", 12.1, [](double a) { return std::max(1.0 + 0.02 * (a - 12.1), 1.0 - 0.03 * (a - 12.1)); }},
    // Sharp-ish minimum (Gaussian well of half-width ~3 deg) on a flat background.
    {"gaussian-well", 23.456,
     [](double a) { return 1.5 - 0.5 * std::exp(-std::pow((a - 23.456) / 3.0, 2)); }},
    // Minimum at a kink between a smooth rise and a plateau-onset (weighted STHT + disc pressure).
    {"kink-at-knee", 18.7,
     [](double a) {
       return 0.1 * (1.0 + 0.3 * std::pow((a - 14.8) / 20.0, 2)) + 1.0 + 0.02 * std::max(18.7 - a, 0.0);
     }},
    {"near-lower-bound", 0.7, [](double a) { return 2.0 + (a - 0.7) * (a - 0.7) / 100.0; }},
    {"near-upper-bound", 39.6, [](double a) { return 2.0 + std::fabs(a - 39.6) / 10.0; }},
};

class Minima1D : public ::testing::TestWithParam<Case> {};

TEST_P(Minima1D, DefaultStrategyFindsMinimumWithinXtolIn25Evaluations) {
  const Case c = GetParam();
  auto eval = stht_only(c.name, [&](const std::vector<double>& x) { return c.f(x[0]); });
  Objective j({1.0, 0.0});
  OptimizeOptions o;  // 0–40 deg, default strategy, xtol 0.1, maxeval 25
  const OptimizeResult r = optimize(eval, j, o);
  EXPECT_NEAR(r.angle_deg(), c.minimiser, o.xtol) << r.stop_reason;
  EXPECT_LE(r.search_points, 25);  // the search; the band phase has its own budget
  EXPECT_LE(r.band_points, o.band_maxeval);
  EXPECT_EQ(eval.calls, r.evaluation_count);
  EXPECT_LE(r.bracket_lo[0], c.minimiser);
  EXPECT_GE(r.bracket_hi[0], c.minimiser);

  // Dense 0.1 deg sweep (401 points) with the same objective.
  auto dense_eval = stht_only(c.name, [&](const std::vector<double>& x) { return c.f(x[0]); });
  Objective jd({1.0, 0.0});
  SweepOptions so;
  so.step_deg = 0.1;  // 0–40 deg
  const SweepResult s = sweep(dense_eval, jd, so);
  ASSERT_EQ(s.rows.size(), 401u);
  EXPECT_NEAR(r.angle_deg(), s.rows[s.best].angle_deg(), 0.1);
}

INSTANTIATE_TEST_SUITE_P(AnalyticFunctions, Minima1D, ::testing::ValuesIn(kCases), [](const auto& info) {
  std::string n = info.param.name;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
});

TEST(Minima1DMultimodal, GlobalPhaseFindsTheDeeperOfTwoWells) {
  // Wells at 9 deg (depth 0.2) and 29 deg (depth 0.3), half-width 3 deg. DIRECT's first samples
  // (6.7, 20, 33.3 deg) favour the shallower well, so only global exploration finds the deeper one. (The
  // 10-evaluation global phase resolves wells down to ~3 deg: in a scan of 156 well placements at
  // half-width 2.5 deg it missed the deeper well 6 times, at 3 deg never.)
  auto eval = stht_only("two-wells", [](const std::vector<double>& x) {
    const double a = x[0];
    return 2.0 - 0.2 * std::exp(-std::pow((a - 9.0) / 3.0, 2)) -
           0.3 * std::exp(-std::pow((a - 29.0) / 3.0, 2));
  });
  Objective j({1.0, 0.0});
  const OptimizeResult r = optimize(eval, j, OptimizeOptions{});
  EXPECT_NEAR(r.angle_deg(), 29.0, 0.1);
}

}  // namespace
}  // namespace seatpan::optimizer
