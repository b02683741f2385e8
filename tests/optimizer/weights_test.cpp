// Weight limits on the synthetic seat (analytic_evaluator.hpp: STHT minimum 14.8°, disc pressure
// flat from 18.7°). Reference: the closed-form optimum SyntheticSeat::exact_optimum and the dense
// 0.1° sweep; tolerance xtol = 0.1°.
#include <gtest/gtest.h>

#include "analytic_evaluator.hpp"
#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/sweep.hpp"

namespace seatpan::optimizer {
namespace {

using testing::SyntheticSeat;

OptimizeResult run(double ws, double wp) {
  auto eval = SyntheticSeat::evaluator();
  Objective j({ws, wp});
  return optimize(eval, j, OptimizeOptions{});
}

TEST(Weights, SthtOnlyGivesTheSthtMinimum) {
  const OptimizeResult r = run(1.0, 0.0);
  EXPECT_NEAR(r.angle_deg(), SyntheticSeat::s_min_deg, 0.1) << r.stop_reason;
  EXPECT_FALSE(is_plateau(r.plateau, 0.1));
  EXPECT_LE(r.search_points, 25);
}

TEST(Weights, PressureOnlyGivesThePlateauOnsetAndThePlateau) {
  const OptimizeResult r = run(0.0, 1.0);
  EXPECT_TRUE(is_plateau(r.plateau, 0.1)) << r.stop_reason;
  // The rule (plateau.hpp): the lowest angle of the flat interval, located to xtol by bisection.
  EXPECT_NEAR(r.angle_deg(), SyntheticSeat::p_knee_deg, 0.1) << r.stop_reason;
  EXPECT_NEAR(r.plateau.lo[0], SyntheticSeat::p_knee_deg, 0.1);
  EXPECT_DOUBLE_EQ(r.plateau.hi[0], 40.0);  // flat up to the upper bound, which was evaluated
  EXPECT_LE(r.search_points, 25);

  // The dense sweep, under the same rule, agrees.
  auto eval = SyntheticSeat::evaluator();
  Objective j({0.0, 1.0});
  SweepOptions so;
  so.step_deg = 0.1;
  const SweepResult s = sweep(eval, j, so);
  EXPECT_TRUE(is_plateau(s.plateau, so.plateau_min_width));
  EXPECT_NEAR(r.angle_deg(), s.rows[s.best].angle_deg(), 0.1);
  EXPECT_NEAR(s.plateau.lo[0], SyntheticSeat::p_knee_deg, 0.1);
}

TEST(Weights, IntermediateWeightsMoveTheOptimumMonotonicallyBetweenTheLimits) {
  double previous = SyntheticSeat::s_min_deg - 0.1;
  for (double wp : {0.0, 0.02, 0.05, 0.1, 0.2, 0.35, 0.6, 1.0, 3.0}) {
    const OptimizeResult r = run(1.0, wp);
    const double exact = SyntheticSeat::exact_optimum(1.0, wp);
    EXPECT_NEAR(r.angle_deg(), exact, 0.1) << "wp = " << wp << ": " << r.stop_reason;
    // Monotone up to the xtol resolution of each answer.
    EXPECT_GE(r.angle_deg(), previous - 0.1) << "wp = " << wp;
    EXPECT_GE(r.angle_deg(), SyntheticSeat::s_min_deg - 0.1);
    EXPECT_LE(r.angle_deg(), SyntheticSeat::p_knee_deg + 0.1);
    previous = r.angle_deg();
  }
  // The exact optimum itself spans the whole interval over these weights (the test is not vacuous).
  EXPECT_NEAR(SyntheticSeat::exact_optimum(1.0, 0.0), SyntheticSeat::s_min_deg, 1e-12);
  EXPECT_DOUBLE_EQ(SyntheticSeat::exact_optimum(1.0, 3.0), SyntheticSeat::p_knee_deg);
  EXPECT_GT(SyntheticSeat::exact_optimum(1.0, 0.1), SyntheticSeat::s_min_deg + 0.5);
}

TEST(Weights, LumpedModelWithoutDiscsDropsThePressureTermWithAWarning) {
  auto eval = testing::AnalyticEvaluator("lumped-like", [](const std::vector<double>& x) {
    Metrics m;
    m.stht_peak = SyntheticSeat::stht(x[0]);
    // no discs: the lumped models do not model them
    return m;
  });
  Objective j({1.0, 1.0});
  const OptimizeResult r = optimize(eval, j, OptimizeOptions{});
  EXPECT_NEAR(r.angle_deg(), SyntheticSeat::s_min_deg, 0.1);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("pressure"), std::string::npos);
  EXPECT_FALSE(r.optimum.disc_pressure_max_mpa.has_value());

  Objective only_p({0.0, 1.0});
  EXPECT_THROW(optimize(eval, only_p, OptimizeOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace seatpan::optimizer
