// Driver mechanics: cache, strict budget, progress, cancellation, evaluator errors, option validation,
// algorithm selection, determinism.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>
#include <stdexcept>

#include "analytic_evaluator.hpp"
#include "seatpan/optimizer/algorithm.hpp"
#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/errors.hpp"

namespace seatpan::optimizer {
namespace {

using testing::AnalyticEvaluator;
using testing::stht_only;

AnalyticEvaluator quadratic() {
  return stht_only("quadratic",
                   [](const std::vector<double>& x) { return 1.0 + std::pow(x[0] - 16.2, 2) / 400.0; });
}

TEST(DriverCache, NoPointIsSolvedTwice) {
  auto eval = quadratic();
  Objective j({1.0, 0.0});
  const OptimizeResult r = optimize(eval, j, OptimizeOptions{});
  std::set<long long> keys;
  for (const auto& p : eval.points) keys.insert(std::llround(p[0] * 1e9));
  EXPECT_EQ(keys.size(), eval.points.size());
  EXPECT_EQ(static_cast<int>(eval.points.size()), r.evaluation_count);
  EXPECT_EQ(r.evaluations.size(), eval.points.size());
  // BOBYQA's first call is DIRECT's best point: at least that one is served by the cache.
  EXPECT_GE(r.cache_hits, 1);
}

TEST(DriverCache, SharedCacheMakesARepeatedRunFree) {
  auto eval = quadratic();
  EvaluationCache cache;
  Objective j1({1.0, 0.0});
  const OptimizeResult first = optimize(eval, j1, OptimizeOptions{}, &cache);
  const int calls = eval.calls;
  Objective j2({1.0, 0.0});
  const OptimizeResult second = optimize(eval, j2, OptimizeOptions{}, &cache);
  EXPECT_EQ(eval.calls, calls);  // deterministic algorithm + shared cache → nothing new to solve
  EXPECT_EQ(second.evaluation_count, 0);
  EXPECT_DOUBLE_EQ(second.angle_deg(), first.angle_deg());
  for (const auto& e : second.evaluations) EXPECT_TRUE(e.from_cache);
}

TEST(DriverBudget, MaxevalIsStrictAndReported) {
  for (int m : {1, 2, 5, 9}) {
    auto eval = quadratic();
    Objective j({1.0, 0.0});
    OptimizeOptions o;
    o.maxeval = m;
    o.band_maxeval = 0;
    const OptimizeResult r = optimize(eval, j, o);
    EXPECT_LE(eval.calls, m);
    EXPECT_EQ(r.evaluation_count, eval.calls);
    EXPECT_FALSE(r.stop_reason.empty());
    // With the band phase: maxeval for the search, band_maxeval on top, both strict.
    auto eval2 = quadratic();
    Objective j2({1.0, 0.0});
    o.band_maxeval = 3;
    const OptimizeResult r2 = optimize(eval2, j2, o);
    EXPECT_LE(r2.search_points, m);
    EXPECT_LE(r2.band_points, 3);
    EXPECT_LE(eval2.calls, m + 3);
    EXPECT_EQ(r2.budget, m + 3);
  }
}

TEST(DriverProgress, ReportsEveryNewEvaluationThenDone) {
  auto eval = quadratic();
  Objective j({1.0, 0.0});
  std::vector<Progress> seen;
  OptimizeOptions o;
  o.progress = [&](const Progress& p) { seen.push_back(p); };
  const OptimizeResult r = optimize(eval, j, o);
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen.front().phase, "global");  // no reference point: the references are fixed
  EXPECT_EQ(seen.back().phase, "done");
  EXPECT_EQ(seen.back().evaluations, r.evaluation_count);
  EXPECT_DOUBLE_EQ(seen.back().best_angle_deg(), r.angle_deg());
  std::set<std::string> phases;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    phases.insert(seen[i].phase);
    EXPECT_EQ(seen[i].budget, o.maxeval + o.band_maxeval);
    if (i > 0) {
      EXPECT_LE(seen[i].best_objective, seen[i - 1].best_objective);  // best so far never worsens
    }
  }
  EXPECT_TRUE(phases.count("global"));
  EXPECT_TRUE(phases.count("local"));
  EXPECT_TRUE(phases.count("band"));
}

TEST(DriverCancel, CancelMidRunThrowsCancelledAndStopsEvaluating) {
  auto eval = quadratic();
  Objective j({1.0, 0.0});
  std::atomic<bool> cancel{false};
  OptimizeOptions o;
  o.cancel = &cancel;
  o.progress = [&](const Progress& p) {
    if (p.evaluations == 6) cancel = true;  // as the service does from another thread
  };
  try {
    optimize(eval, j, o);
    FAIL() << "expected Cancelled";
  } catch (const Cancelled& c) {
    EXPECT_EQ(c.evaluations, 6);
    EXPECT_EQ(eval.calls, 6);
  }
}

TEST(DriverCancel, EvaluatorStoppingInsideAnEvaluationIsACancellationNotAnError) {
  // An evaluator that polls the cancel flag itself (the FE evaluation does, between its analysis steps)
  // throws Cancelled from inside its 4th evaluation: the run ends Cancelled, naming the point, with the
  // 3 completed evaluations counted, and not as the EvaluationError of a model failure.
  int calls = 0;
  auto eval = stht_only("polling-fe", [&](const std::vector<double>& x) {
    if (++calls == 4) throw Cancelled("cancelled inside an evaluation, after the static preload", 0);
    return 1.0 + std::pow(x[0] - 16.2, 2) / 400.0;
  });
  Objective j({1.0, 0.0});
  try {
    optimize(eval, j, OptimizeOptions{});
    FAIL() << "expected Cancelled";
  } catch (const Cancelled& c) {
    const std::string what = c.what();
    EXPECT_EQ(c.evaluations, 3);
    EXPECT_NE(what.find("cancelled inside an evaluation, after the static preload at x = {"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("3 evaluation(s) completed"), std::string::npos) << what;
  }
  EXPECT_EQ(calls, 4);
}

TEST(DriverErrors, EvaluatorExceptionBecomesEvaluationErrorNamingTheAngle) {
  auto eval = stht_only("diverging-fe", [](const std::vector<double>& x) {
    if (x[0] > 30.0) throw std::runtime_error("Newton iteration diverged");
    return 1.0 + x[0] / 100.0;
  });
  Objective j({1.0, 0.0});
  try {
    optimize(eval, j, OptimizeOptions{});
    FAIL() << "expected EvaluationError";
  } catch (const EvaluationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Newton iteration diverged"), std::string::npos) << what;
    EXPECT_NE(what.find("diverging-fe"), std::string::npos) << what;
    EXPECT_NE(what.find("x = {"), std::string::npos) << what;
    ASSERT_EQ(e.point.size(), 1u);
    EXPECT_GT(e.point[0], 30.0);
    EXPECT_NE(what.find(format_point(e.point)), std::string::npos) << what;
  }
}

TEST(DriverErrors, ExceptionFromTheProgressCallbackPropagatesThroughNlopt) {
  auto eval = quadratic();
  Objective j({1.0, 0.0});
  OptimizeOptions o;
  o.progress = [](const Progress& p) {
    if (p.phase == "global" && p.evaluations == 4) throw std::runtime_error("terminal closed");
  };
  try {
    optimize(eval, j, o);
    FAIL() << "expected the callback's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "terminal closed");  // not NLopt's "nlopt failure"
  }
}

TEST(DriverErrors, NaNMetricOfAUsedTermIsAnErrorNotAValue) {
  auto eval = stht_only("nan-model", [](const std::vector<double>& x) {
    return x[0] > 25.0 ? std::numeric_limits<double>::quiet_NaN() : 2.0 - x[0] / 100.0;
  });
  Objective j({1.0, 0.0});
  EXPECT_THROW(optimize(eval, j, OptimizeOptions{}), EvaluationError);
}

TEST(DriverOptions, InvalidOptionsAreRejectedWithTheField) {
  auto eval = quadratic();
  auto expect_invalid = [&](OptimizeOptions o, const char* field) {
    Objective j({1.0, 1.0});
    try {
      optimize(eval, j, o);
      FAIL() << "expected invalid_argument for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  OptimizeOptions o;
  o.lower = {40.0};
  o.upper = {0.0};
  expect_invalid(o, "range");
  o = {};
  o.upper = {std::numeric_limits<double>::infinity()};
  expect_invalid(o, "range");
  o = {};
  o.upper = {40.0, 1.0};
  expect_invalid(o, "bounds");
  o = {};
  o.xtol = 0.0;
  expect_invalid(o, "xtol");
  o = {};
  o.maxeval = 0;
  expect_invalid(o, "maxeval");
  o = {};
  o.start = std::vector<double>{50.0};
  expect_invalid(o, "start");
  o = {};
  o.band_rtol = {1.5};
  expect_invalid(o, "band_rtol");
  o = {};
  o.band_maxeval = -1;
  expect_invalid(o, "band_maxeval");
  o = {};
  o.algorithm = "GN_MAGIC";
  expect_invalid(o, "LN_BOBYQA");  // the message lists the valid names
  EXPECT_EQ(eval.calls, 0);        // nothing is solved for a bad request
}

TEST(DriverAlgorithms, EveryOfferedAlgorithmRunsAndReportsItsResult) {
  std::vector<std::string> names = global_algorithm_names();
  for (const auto& l : local_algorithm_names()) names.push_back(l);
  names.push_back("GN_DIRECT_L+LN_SBPLX");
  for (const auto& name : names) {
    auto eval = quadratic();
    Objective j({1.0, 0.0});
    OptimizeOptions o;
    o.algorithm = name;
    o.maxeval = 40;
    const OptimizeResult r = optimize(eval, j, o);
    EXPECT_NEAR(r.angle_deg(), 16.2, o.xtol) << name << ": " << r.stop_reason;
    EXPECT_FALSE(r.nlopt_result.empty()) << name;
    EXPECT_NE(r.nlopt_result, "NONE") << name;
  }
  EXPECT_THROW(parse_strategy("LN_BOBYQA+GN_DIRECT"), std::invalid_argument);
  EXPECT_EQ(parse_strategy("default").local, "LN_BOBYQA");
}

TEST(DriverDeterminism, TwoRunsAreIdentical) {
  auto run = [] {
    auto eval = stht_only("wavy", [](const std::vector<double>& x) {
      return 1.0 + std::pow(x[0] - 17.3, 2) / 100.0 + 0.001 * std::sin(40.0 * x[0]);
    });
    Objective j({1.0, 0.0});
    return optimize(eval, j, OptimizeOptions{});
  };
  const OptimizeResult a = run(), b = run();
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  for (std::size_t i = 0; i < a.evaluations.size(); ++i) {
    EXPECT_EQ(a.evaluations[i].x, b.evaluations[i].x);
    EXPECT_EQ(a.evaluations[i].objective, b.evaluations[i].objective);
  }
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.nlopt_result, b.nlopt_result);
}

}  // namespace
}  // namespace seatpan::optimizer
