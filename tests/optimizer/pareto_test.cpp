// The Pareto front (pareto.hpp) against two-objective problems whose front is known in closed form:
//   f1 = x², f2 = (x-2)² on x ∈ [-1, 3]: the front is x ∈ [0, 2], f2 = (√f1 - 2)²;
//   f1 = x² + y², f2 = (x-2)² + y² on [-1, 3] × [-1, 1]: the same front, at y = 0.
// Tolerance: a front point lies within 1e-3 of the curve in f2 (x known to xtol = 1e-3 gives
// |Δf2| <= 2·|x - 2|·xtol + xtol² < 5e-3; the search does better) and within [0, 2] in x ± xtol.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_evaluator.hpp"
#include "seatpan/optimizer/pareto.hpp"

namespace seatpan::optimizer {
namespace {

using testing::AnalyticEvaluator;

AnalyticEvaluator two_objectives(bool two_d) {
  return AnalyticEvaluator("front", [two_d](const std::vector<double>& x) {
    const double y2 = two_d ? x[1] * x[1] : 0.0;
    Metrics m;
    m.stht_peak = x[0] * x[0] + y2;                                    // f1
    m.discs = testing::one_lumbar_disc(std::pow(x[0] - 2.0, 2) + y2);  // f2
    return m;
  });
}

DesignSpace line_space(bool two_d) {
  DesignSpace s;
  s.add({"x", "", 0.5, true, -1.0, 3.0, 1e-3});
  if (two_d) s.add({"y", "", 0.3, true, -1.0, 1.0, 1e-3});
  return s;
}

void expect_on_front(const ParetoResult& r, bool two_d, double tol_f2) {
  for (const auto& p : r.front) {
    const double x = p.x[0];
    EXPECT_GE(x, -2e-3) << p.subproblem;
    EXPECT_LE(x, 2.0 + 2e-3) << p.subproblem;
    if (two_d) {
      EXPECT_NEAR(p.x[1], 0.0, 0.03) << p.subproblem;
    }
    const double exact_f2 = std::pow(std::sqrt(std::max(p.first, 0.0)) - 2.0, 2);
    EXPECT_NEAR(p.second, exact_f2, tol_f2) << p.subproblem << " f1 = " << p.first;
  }
  for (std::size_t i = 1; i < r.front.size(); ++i) {
    EXPECT_GT(r.front[i].first, r.front[i - 1].first);    // sorted by f1
    EXPECT_LT(r.front[i].second, r.front[i - 1].second);  // and so f2 falls
  }
}

TEST(Pareto, EpsilonConstraintOneVariable) {
  auto eval = two_objectives(false);
  Objective proto({1.0, 1.0});
  ParetoOptions o;
  o.first = "stht";
  o.second = "pressure";
  o.points = 6;
  o.design.maxeval_per_variable = 40;
  const ParetoResult r = pareto_front(eval, proto, line_space(false), o);
  EXPECT_EQ(r.method, "epsilon");
  ASSERT_EQ(r.front.size() + r.dominated.size(), 6u);
  EXPECT_GE(r.front.size(), 5u);
  expect_on_front(r, false, 1e-3);
  // The anchors: f1's minimum at x = 0 (f2 = 4), f2's at x = 2 (f1 = 4).
  EXPECT_NEAR(r.front.front().first, 0.0, 1e-5);
  EXPECT_NEAR(r.front.back().second, 0.0, 1e-5);
  // ε-constraints: f2 of the k-th inner point at its bound ε_k = 4 - 4k/5 (active: f1 falls as f2 rises).
  for (const auto& p : r.front)
    if (p.subproblem.find("s.t.") != std::string::npos) {
      const double eps = std::stod(p.subproblem.substr(p.subproblem.find("<=") + 2));
      EXPECT_LE(p.second, eps * (1 + 1e-6)) << p.subproblem;
      EXPECT_NEAR(p.second, eps, 2e-3) << p.subproblem;
    }
  for (const auto& p : r.front)
    std::cout << p.subproblem << " x=" << p.x[0] << " f1=" << p.first << " f2=" << p.second
              << " n=" << p.evaluations << "\n";
  for (const auto& w : r.warnings) std::cout << w << "\n";
  std::cout << "epsilon 1-D: " << r.evaluation_count << " evaluations, " << r.cache_hits << " cache hits\n";
}

TEST(Pareto, WeightedSumTwoVariables) {
  auto eval = two_objectives(true);
  Objective proto({1.0, 1.0});
  ParetoOptions o;
  o.first = "stht";
  o.second = "pressure";
  o.points = 5;
  o.method = ParetoMethod::weighted_sum;
  o.design.maxeval_per_variable = 40;
  const ParetoResult r = pareto_front(eval, proto, line_space(true), o);
  EXPECT_EQ(r.method, "weighted-sum");
  EXPECT_GE(r.front.size(), 4u);
  expect_on_front(r, true, 1e-3);
  // Weights (1-t)/r1, t/r2 with r1 = 1, r2 = 0.46 (the references): minimiser x = 2a/(1+a), a = t/(1-t)/0.46.
  for (const auto& p : r.front)
    if (p.subproblem.rfind("weights", 0) == 0) {
      const double t = std::stod(p.subproblem.substr(p.subproblem.find(',') + 1));
      const double a = t / (1.0 - t) / kDiscPressureReferenceMpa;
      EXPECT_NEAR(p.x[0], 2.0 * a / (1.0 + a), 5e-3) << p.subproblem;
    }
}

TEST(Pareto, EpsilonConstraintTwoVariables) {
  auto eval = two_objectives(true);
  Objective proto({1.0, 1.0});
  ParetoOptions o;
  o.first = "stht";
  o.second = "pressure";
  o.points = 5;
  o.design.maxeval_per_variable = 40;
  const ParetoResult r = pareto_front(eval, proto, line_space(true), o);
  EXPECT_GE(r.front.size(), 4u);
  expect_on_front(r, true, 2e-3);
  std::cout << "epsilon 2-D: " << r.evaluation_count << " evaluations for " << o.points << " points\n";
}

TEST(Pareto, DominatedPointsAreRemovedAndListed) {
  auto pt = [](double a, double b, const char* name) {
    ParetoPoint p;
    p.first = a;
    p.second = b;
    p.subproblem = name;
    return p;
  };
  std::vector<ParetoPoint> front, removed;
  split_dominated({pt(0.0, 5.0, "a"), pt(0.0, 4.0, "a'"), pt(1.0, 1.0, "b"), pt(2.0, 2.0, "c"),
                   pt(1.0, 1.0, "b-duplicate"), pt(3.0, 0.0, "d")},
                  front, removed);
  ASSERT_EQ(front.size(), 3u);
  EXPECT_EQ(front[0].subproblem, "a'");
  EXPECT_EQ(front[1].subproblem, "b");
  EXPECT_EQ(front[2].subproblem, "d");
  ASSERT_EQ(removed.size(), 3u);
  EXPECT_EQ(removed[0].subproblem, "a");
  EXPECT_EQ(removed[1].subproblem, "c");
  EXPECT_EQ(removed[2].subproblem, "b-duplicate");
  EXPECT_TRUE(dominates(pt(0, 1, ""), pt(0, 2, "")));
  EXPECT_FALSE(dominates(pt(0, 1, ""), pt(0, 1, "")));
  EXPECT_FALSE(dominates(pt(0, 2, ""), pt(1, 1, "")));
}

TEST(Pareto, FlatTermLeavesADominatedAnchorThatIsReported) {
  // f1 = max(x - 1, 0)² is flat (zero) on [-1, 1]: minimising it alone may stop anywhere there, and
  // every such point but x = 1 is dominated by the ε-points near x = 1. Whatever the anchor, nothing
  // dominated may stay on the front, and the warning must count what was removed.
  auto eval = AnalyticEvaluator("flat", [](const std::vector<double>& x) {
    Metrics m;
    m.stht_peak = std::pow(std::max(x[0] - 1.0, 0.0), 2);
    m.discs = testing::one_lumbar_disc(std::pow(x[0] - 2.0, 2));
    return m;
  });
  Objective proto({1.0, 1.0});
  ParetoOptions o;
  o.first = "stht";
  o.second = "pressure";
  o.points = 5;
  o.design.maxeval_per_variable = 40;
  const ParetoResult r = pareto_front(eval, proto, line_space(false), o);
  for (const auto& a : r.front)
    for (const auto& b : r.front) EXPECT_FALSE(dominates(a, b)) << a.subproblem << " vs " << b.subproblem;
  for (const auto& d : r.dominated) {
    bool by_someone = false;
    for (const auto& a : r.front)
      by_someone = by_someone || dominates(a, d) || (a.first == d.first && a.second == d.second);
    EXPECT_TRUE(by_someone) << d.subproblem;
  }
  if (!r.dominated.empty()) {
    bool warned = false;
    for (const auto& w : r.warnings) warned = warned || w.find("removed from the front") != std::string::npos;
    EXPECT_TRUE(warned);
  }
}

TEST(Pareto, RefusesBadRequests) {
  auto eval = two_objectives(false);
  Objective proto({1.0, 1.0});
  ParetoOptions o;
  o.first = "stht";
  o.second = "stht";
  EXPECT_THROW(pareto_front(eval, proto, line_space(false), o), std::invalid_argument);
  o.second = "nonsense";
  EXPECT_THROW(pareto_front(eval, proto, line_space(false), o), std::invalid_argument);
  o.second = "pressure";
  o.points = 1;
  EXPECT_THROW(pareto_front(eval, proto, line_space(false), o), std::invalid_argument);
}

}  // namespace
}  // namespace seatpan::optimizer
