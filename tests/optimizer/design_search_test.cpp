// The n-variable design search (design_driver.hpp) on analytic functions with known minima: 2 and 4
// varied variables of different units and scales, fixed variables passed through, an active inequality
// constraint whose KKT point is known, a bound on a term; and the 1-D path equal, bit for bit, to the
// 1-D driver. Tolerance: each variable's xtol at the unconstrained minima; 2·xtol where a constraint is
// active (COBYLA approaches the constraint surface along it; its step test is on the step, not the error).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>

#include "analytic_evaluator.hpp"
#include "seatpan/optimizer/design_driver.hpp"
#include "seatpan/optimizer/errors.hpp"

namespace seatpan::optimizer {
namespace {

using testing::AnalyticEvaluator;
using testing::stht_only;

DesignVariable varied(std::string name, double lo, double hi, double xtol, std::string unit = "deg") {
  return {std::move(name), std::move(unit), 0.5 * (lo + hi), true, lo, hi, xtol};
}
DesignVariable fixed(std::string name, double value, std::string unit = "") {
  return {std::move(name), std::move(unit), value, false, 0.0, 0.0, 0.0};
}

TEST(DesignSpace, MapsUnitCoordinatesToTheFullVector) {
  DesignSpace s;
  s.add(varied("angle", 0.0, 40.0, 0.1));
  s.add(fixed("lumbar", 20.0, "mm"));
  s.add(varied("cushion-k", 1.5e-4, 1.2e-3, 1e-5, "N/mm3"));
  EXPECT_EQ(s.varied_count(), 2u);
  const auto x = s.full({0.25, 1.0});
  ASSERT_EQ(x.size(), 3u);
  EXPECT_DOUBLE_EQ(x[0], 10.0);
  EXPECT_DOUBLE_EQ(x[1], 20.0);
  EXPECT_EQ(x[2], 1.2e-3);  // exactly the bound
  const auto u = s.unit(x);
  EXPECT_DOUBLE_EQ(u[0], 0.25);
  EXPECT_DOUBLE_EQ(u[1], 1.0);
  EXPECT_DOUBLE_EQ(s.full({-0.1, 0.5})[0], 0.0);  // clamped
  EXPECT_EQ(s.index("lumbar"), 1u);
  EXPECT_THROW(s.index("back"), std::invalid_argument);
}

TEST(DesignSpace, RefusesBadVariables) {
  DesignSpace s;
  s.add(varied("angle", 0.0, 40.0, 0.1));
  EXPECT_THROW(s.add(varied("angle", 0.0, 1.0, 0.1)), std::invalid_argument);  // duplicate
  EXPECT_THROW(s.add(varied("b", 1.0, 1.0, 0.1)), std::invalid_argument);      // empty range
  EXPECT_THROW(s.add(varied("b", 0.0, 1.0, 0.0)), std::invalid_argument);      // xtol
  EXPECT_THROW(s.add(varied("b", 0.0, 1.0, 2.0)), std::invalid_argument);      // xtol over the range
  auto v = varied("b", 0.0, 1.0, 0.1);
  v.value = 2.0;
  EXPECT_THROW(s.add(v), std::invalid_argument);  // start outside
  EXPECT_THROW(s.add(fixed("", 1.0)), std::invalid_argument);
  EXPECT_THROW(s.add(fixed("c", NAN)), std::invalid_argument);
}

TEST(DesignSearch, OneVariableIsTheOneDimensionalDriverBitForBit) {
  // The synthetic seat (STHT bell, pressure plateau from 18.7 deg) with both weights: bracket, plateau and
  // band phases all run. A fixed second variable must not change anything.
  auto e1 = testing::SyntheticSeat::evaluator();
  auto e2 = AnalyticEvaluator("synthetic-seat+fixed", [](const std::vector<double>& x) {
    EXPECT_EQ(x.size(), 2u);
    EXPECT_EQ(x[1], 7.0);
    Metrics m;
    m.stht_peak = testing::SyntheticSeat::stht(x[0]);
    m.discs = testing::one_lumbar_disc(testing::SyntheticSeat::pressure(x[0]));
    return m;
  });
  Objective j1({1.0, 1.0}), j2({1.0, 1.0});
  OptimizeOptions o;  // the 1-D defaults: [0, 40] deg, xtol 0.1, maxeval 25
  const OptimizeResult line = optimize(e1, j1, o);
  DesignSpace s;
  s.add(varied("angle", 0.0, 40.0, 0.1));
  s.add(fixed("back", 7.0));
  const DesignResult design = optimize_design(e2, j2, s, DesignOptions{});
  EXPECT_TRUE(design.one_dimensional);
  EXPECT_EQ(design.x[0], line.x[0]);
  EXPECT_EQ(design.optimum.record.objective, line.optimum.objective);
  ASSERT_EQ(design.evaluations.size(), line.evaluations.size());
  for (std::size_t i = 0; i < line.evaluations.size(); ++i) {
    EXPECT_EQ(design.evaluations[i].x()[0], line.evaluations[i].x[0]) << i;
    EXPECT_EQ(design.evaluations[i].record.objective, line.evaluations[i].objective) << i;
    EXPECT_EQ(design.evaluations[i].record.phase, line.evaluations[i].phase) << i;
  }
  ASSERT_EQ(design.phases.size(), line.phases.size());
  for (std::size_t i = 0; i < line.phases.size(); ++i)
    EXPECT_EQ(design.phases[i].phase, line.phases[i].phase);
  ASSERT_EQ(design.bands.size(), line.bands.size());
  for (std::size_t i = 0; i < line.bands.size(); ++i) {
    EXPECT_EQ(design.bands[i].lo[0], line.bands[i].lo[0]);
    EXPECT_EQ(design.bands[i].hi[0], line.bands[i].hi[0]);
    EXPECT_EQ(design.bands[i].located, line.bands[i].located);
  }
  EXPECT_EQ(design.evaluation_count, line.evaluation_count);
  EXPECT_EQ(design.stop_reason, line.stop_reason);
}

TEST(DesignSearch, TwoVariablesOfDifferentScalesWithAFixedOne) {
  // Minimum (12.3 deg, 6.5e-4 N/mm3); the fixed variable sits between them in the full vector.
  int wrong_fixed = 0;
  auto eval = stht_only("separable", [&](const std::vector<double>& x) {
    if (x.size() != 3 || x[1] != 20.0) ++wrong_fixed;
    const double u = (x[0] - 12.3) / 10.0, v = (x[2] - 6.5e-4) / 2e-4;
    return 1.0 + u * u + 0.5 * v * v + 0.3 * u * v;
  });
  Objective j({1.0, 0.0});
  DesignSpace s;
  s.add(varied("angle", 0.0, 40.0, 0.1));
  s.add(fixed("lumbar", 20.0, "mm"));
  s.add(varied("cushion-k", 1.5e-4, 1.2e-3, 1e-5, "N/mm3"));
  const DesignResult r = optimize_design(eval, j, s, DesignOptions{});
  EXPECT_FALSE(r.one_dimensional);
  EXPECT_EQ(wrong_fixed, 0);
  EXPECT_NEAR(r.x[0], 12.3, 0.1) << r.stop_reason;
  EXPECT_NEAR(r.x[2], 6.5e-4, 1e-5) << r.stop_reason;
  EXPECT_EQ(r.x[1], 20.0);
  EXPECT_LE(r.evaluation_count, 50);  // 25 per varied variable
  EXPECT_FALSE(r.on_bound);
  EXPECT_EQ(r.strategy, "default");
  EXPECT_EQ(r.global_algorithm, "GN_DIRECT_L");
  EXPECT_EQ(r.local_algorithm, "LN_BOBYQA");
  std::cout << "2-D: " << r.evaluation_count << " evaluations, " << r.stop_reason << "\n";
}

// A 4-variable coupled quadratic (positive definite: diagonally dominant) with the minimum inside the box.
double quad4(const std::vector<double>& x) {
  const double c[4] = {17.0, 31.0, 12.0, 0.62};
  const double s[4] = {10.0, 10.0, 10.0, 0.3};
  double u[4];
  for (int i = 0; i < 4; ++i) u[i] = (x[i] - c[i]) / s[i];
  return 1.0 + u[0] * u[0] + 0.8 * u[1] * u[1] + 1.2 * u[2] * u[2] + 0.6 * u[3] * u[3] + 0.3 * u[0] * u[1] +
         0.2 * u[1] * u[2] - 0.25 * u[2] * u[3] + 0.1 * u[0] * u[3];
}

DesignSpace space4() {
  DesignSpace s;
  s.add(varied("angle", 0.0, 40.0, 0.1));
  s.add(varied("back", 10.0, 50.0, 0.1));
  s.add(varied("lumbar", 0.0, 40.0, 0.1, "mm"));
  s.add(varied("cushion-c", 0.0, 2.0, 0.005, "scale"));
  return s;
}

TEST(DesignSearch, FourVariablesWithin120Evaluations) {
  // Exact minimiser: solve the gradient = 0 system in the scaled coordinates: centre c.
  auto eval = stht_only("quad4", quad4);
  Objective j({1.0, 0.0});
  DesignOptions o;
  o.maxeval_per_variable = 30;  // 120 in all: the bound for 4 variables
  const DesignResult r = optimize_design(eval, j, space4(), o);
  const double c[4] = {17.0, 31.0, 12.0, 0.62}, tol[4] = {0.1, 0.1, 0.1, 0.005};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], c[i], tol[i]) << i << ": " << r.stop_reason;
  EXPECT_LE(r.evaluation_count, 120);
  std::cout << "4-D: " << r.evaluation_count << " evaluations, " << r.stop_reason << "\n";
}

TEST(DesignSearch, ActiveConstraintAtItsKktPoint) {
  // min (x-30)² + (y-20)² s.t. x + y <= 36 on [0,40]², unit weights: KKT point x = 23, y = 13, λ = 14
  // (the gradient 2(x-30, y-20) = -λ(1, 1)).
  auto eval = stht_only("kkt", [](const std::vector<double>& x) {
    return 1.0 + (std::pow(x[0] - 30.0, 2) + std::pow(x[1] - 20.0, 2)) / 100.0;
  });
  Objective j({1.0, 0.0});
  DesignSpace s;
  s.add(varied("angle", 0.0, 40.0, 0.1));
  s.add(varied("back", 0.0, 40.0, 0.1));
  DesignOptions o;
  o.constraints.push_back(
      {"angle + back <= 36 deg", [](const std::vector<double>& x) { return x[0] + x[1] - 36.0; }});
  const DesignResult r = optimize_design(eval, j, s, o);
  EXPECT_EQ(r.global_algorithm, "GN_ORIG_DIRECT_L");
  EXPECT_EQ(r.local_algorithm, "LN_COBYLA");
  EXPECT_NEAR(r.x[0], 23.0, 0.2) << r.stop_reason;
  EXPECT_NEAR(r.x[1], 13.0, 0.2) << r.stop_reason;
  ASSERT_EQ(r.optimum.constraints.size(), 1u);
  EXPECT_TRUE(r.optimum.feasible);
  EXPECT_LE(r.optimum.constraints[0].value, 0.0);   // feasible
  EXPECT_GT(r.optimum.constraints[0].value, -0.2);  // and active
  EXPECT_LE(r.evaluation_count, 50);
  for (const auto& e : r.evaluations) EXPECT_EQ(e.feasible, e.x()[0] + e.x()[1] <= 36.0);
  std::cout << "KKT 2-D: " << r.evaluation_count << " evaluations, " << r.stop_reason << "\n";
}

TEST(DesignSearch, FourVariablesWithAnActiveConstraint) {
  // min Σ (x_i - 25)² s.t. Σ x_i <= 60 on [0, 40]^4: KKT x_i = 15 (λ = 20), the optimum on the plane.
  auto eval = stht_only("kkt4", [](const std::vector<double>& x) {
    double f = 1.0;
    for (double v : x) f += std::pow(v - 25.0, 2) / 100.0;
    return f;
  });
  Objective j({1.0, 0.0});
  DesignSpace s;
  for (const char* n : {"a", "b", "c", "d"}) s.add(varied(n, 0.0, 40.0, 0.1));
  DesignOptions o;
  o.maxeval_per_variable = 30;
  o.constraints.push_back(
      {"sum <= 60", [](const std::vector<double>& x) { return x[0] + x[1] + x[2] + x[3] - 60.0; }});
  const DesignResult r = optimize_design(eval, j, s, o);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], 15.0, 0.2) << i << ": " << r.stop_reason;
  EXPECT_TRUE(r.optimum.feasible);
  EXPECT_LE(r.evaluation_count, 120);
  std::cout << "KKT 4-D: " << r.evaluation_count << " evaluations, " << r.stop_reason << "\n";
}

TEST(DesignSearch, TermBoundIsAConstraintOnTheResponse) {
  // min S = (x-30)²/100 + 1 s.t. P = 0.01·x + 0.1 <= 0.3 MPa → x <= 20: the optimum x = 20 on the bound.
  auto eval = AnalyticEvaluator("term-bound", [](const std::vector<double>& x) {
    Metrics m;
    m.stht_peak = 1.0 + std::pow(x[0] - 30.0, 2) / 100.0 + std::pow(x[1] - 5.0, 2) / 100.0;
    m.discs = testing::one_lumbar_disc(0.01 * x[0] + 0.1);
    return m;
  });
  Objective j({1.0, 0.0});
  DesignSpace s;
  s.add(varied("angle", 0.0, 40.0, 0.1));
  s.add(varied("back", 0.0, 40.0, 0.1));
  DesignOptions o;
  o.term_bounds.push_back({"pressure", 0.3});
  const DesignResult r = optimize_design(eval, j, s, o);
  EXPECT_NEAR(r.x[0], 20.0, 0.2) << r.stop_reason;
  EXPECT_NEAR(r.x[1], 5.0, 0.1) << r.stop_reason;
  EXPECT_TRUE(r.optimum.feasible);
  EXPECT_EQ(r.optimum.constraints.at(0).name, "pressure <= 0.3");
}

TEST(DesignSearch, BudgetPerVariableIsStrict) {
  for (int m : {1, 3, 10}) {
    auto eval = stht_only("quad4", quad4);
    Objective j({1.0, 0.0});
    DesignOptions o;
    o.maxeval_per_variable = m;
    const DesignResult r = optimize_design(eval, j, space4(), o);
    EXPECT_LE(r.evaluation_count, 4 * m);
    EXPECT_EQ(eval.calls, r.evaluation_count);
    EXPECT_EQ(r.budget, 4 * m);
  }
}

TEST(DesignSearch, ProgressCarriesTheFullDesignAndCancelStops) {
  auto eval = stht_only("quad4", quad4);
  Objective j({1.0, 0.0});
  std::atomic<bool> cancel{false};
  DesignOptions o;
  int reports = 0;
  o.progress = [&](const Progress& p) {
    ++reports;
    EXPECT_EQ(p.best_x.size(), 4u);
    EXPECT_EQ(p.budget, 100);
    if (p.evaluations >= 7) cancel = true;
  };
  o.cancel = &cancel;
  EXPECT_THROW(optimize_design(eval, j, space4(), o), Cancelled);
  EXPECT_EQ(eval.calls, 7);
  EXPECT_GE(reports, 7);
}

TEST(DesignSearch, ErrorsNameTheDesign) {
  auto eval = AnalyticEvaluator("failing", [](const std::vector<double>& x) -> Metrics {
    if (x[1] > 30.0) throw std::runtime_error("posture out of range");
    Metrics m;
    m.stht_peak = 1.0 + x[0] / 100.0;
    m.discs = testing::one_lumbar_disc(0.5);
    return m;
  });
  Objective j({1.0, 0.0});
  DesignSpace s;
  s.add(varied("angle", 0.0, 40.0, 0.1));
  s.add(varied("back", 0.0, 40.0, 0.1));
  try {
    optimize_design(eval, j, s, DesignOptions{});
    FAIL() << "no error";
  } catch (const EvaluationError& e) {
    EXPECT_NE(std::string(e.what()).find("back = "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("posture out of range"), std::string::npos) << e.what();
    ASSERT_EQ(e.point.size(), 2u);
    EXPECT_GT(e.point[1], 30.0);
  }
}

TEST(DesignSearch, RefusesAlgorithmsThatIgnoreConstraints) {
  auto eval = stht_only("q", quad4);
  Objective j({1.0, 0.0});
  DesignOptions o;
  o.constraints.push_back({"c", [](const std::vector<double>& x) { return x[0] - 30.0; }});
  for (const char* alg : {"GN_DIRECT_L+LN_BOBYQA", "LN_SBPLX", "GN_DIRECT"}) {
    o.algorithm = alg;
    EXPECT_THROW(optimize_design(eval, j, space4(), o), std::invalid_argument) << alg;
  }
  o.algorithm = "LN_COBYLA";
  EXPECT_NO_THROW(optimize_design(eval, j, space4(), o));
  DesignOptions bad;
  bad.term_bounds.push_back({"nonsense", 1.0});
  EXPECT_THROW(optimize_design(eval, j, space4(), bad), std::invalid_argument);
  DesignSpace none;
  none.add(fixed("angle", 10.0));
  EXPECT_THROW(optimize_design(eval, j, none, DesignOptions{}), std::invalid_argument);
}

TEST(DesignSearch, NothingFeasibleIsAnError) {
  auto eval = stht_only("q", quad4);
  Objective j({1.0, 0.0});
  DesignOptions o;
  o.constraints.push_back({"impossible", [](const std::vector<double>&) { return 1.0; }});
  EXPECT_THROW(optimize_design(eval, j, space4(), o), std::runtime_error);
}

}  // namespace
}  // namespace seatpan::optimizer
