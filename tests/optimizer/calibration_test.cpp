// optimizer.Calibration.*: the bounded derivative-free fit behind bench/spine/calibration_study, on
// misfits whose minimum is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "seatpan/optimizer/calibration.hpp"

namespace seatpan::optimizer {
namespace {

double sq(double v) { return v * v; }

// The shape of the Table 5 misfit: Σ ln(model/data)² with model = parameter; exact minimum (0.7, 1.3).
TEST(Calibration, FindsAnInteriorMinimum) {
  const std::vector<CalibrationParameter> p{{"a", 0.1, 2.0, 1.0}, {"b", 0.1, 2.0, 1.0}};
  const auto r = calibrate(
      p, [](const std::vector<double>& x) { return sq(std::log(x[0] / 0.7)) + sq(std::log(x[1] / 1.3)); });
  EXPECT_NEAR(r.x[0], 0.7, 1e-3);
  EXPECT_NEAR(r.x[1], 1.3, 1e-3);
  EXPECT_LT(r.misfit, 1e-6);
  EXPECT_FALSE(r.at_bound[0]);
  EXPECT_FALSE(r.at_bound[1]);
  EXPECT_FALSE(r.evaluations.empty());
  EXPECT_LE(r.evaluations.size(), 60u);  // the default budget
}

// The data ask for more than the range allows: the fit stops on the bound and says so.
TEST(Calibration, ReportsAMinimumBeyondTheRangeAsABound) {
  const std::vector<CalibrationParameter> p{{"muscle", 0.0, 1.2, 0.6}, {"other", -1.0, 1.0, 0.5}};
  const auto r = calibrate(p, [](const std::vector<double>& x) { return sq(x[0] - 3.0) + sq(x[1]); });
  EXPECT_DOUBLE_EQ(r.x[0], 1.2);
  EXPECT_TRUE(r.at_bound[0]);
  EXPECT_NEAR(r.x[1], 0.0, 1e-3);
  EXPECT_FALSE(r.at_bound[1]);
}

// An infeasible region (an unstable model) scores the penalty; the fit still finds the minimum beside it.
// The start is feasible, as the data-file values are: a flat penalty gives a derivative-free method
// nothing to follow, so an infeasible start may end the fit at once (then NoFeasiblePointIsAnError).
TEST(Calibration, StepsAroundInfeasiblePoints) {
  const std::vector<CalibrationParameter> p{{"k", 0.0, 2.0, 0.3}};
  int infeasible = 0;
  const auto r = calibrate(p, [&](const std::vector<double>& x) {
    if (x[0] > 1.41) throw std::runtime_error("prestress unstable (buckling)");
    return sq(x[0] - 1.4);
  });
  EXPECT_NEAR(r.x[0], 1.4, 1e-3);
  for (const auto& e : r.evaluations)
    if (!e.feasible) {
      ++infeasible;
      EXPECT_EQ(e.misfit, 100.0);
      EXPECT_NE(e.why.find("unstable"), std::string::npos);
    }
  EXPECT_GT(infeasible, 0) << "the fit must have met the unstable region to show anything";
}

TEST(Calibration, NoFeasiblePointIsAnError) {
  const std::vector<CalibrationParameter> p{{"k", 0.0, 1.0, 0.5}};
  CalibrationOptions o;
  o.maxeval = 5;
  EXPECT_THROW(calibrate(
                   p, [](const std::vector<double>&) -> double { throw std::runtime_error("unstable"); }, o),
               std::runtime_error);
}

TEST(Calibration, InvalidInputNamesTheField) {
  const Misfit m = [](const std::vector<double>& x) { return x[0]; };
  auto message = [&](const std::vector<CalibrationParameter>& p, const CalibrationOptions& o) {
    try {
      calibrate(p, m, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const CalibrationOptions ok;
  EXPECT_NE(message({}, ok).find("parameters"), std::string::npos);
  EXPECT_NE(message({{"k", 1.0, 1.0, 1.0}}, ok).find("'k'"), std::string::npos);
  EXPECT_NE(message({{"k", 0.0, NAN, 0.5}}, ok).find("range"), std::string::npos);
  EXPECT_NE(message({{"k", 0.0, 1.0, 2.0}}, ok).find("start"), std::string::npos);
  CalibrationOptions bad = ok;
  bad.algorithm = "GN_DIRECT";
  EXPECT_NE(message({{"k", 0.0, 1.0, 0.5}}, bad).find("algorithm"), std::string::npos);
  bad = ok;
  bad.maxeval = 0;
  EXPECT_NE(message({{"k", 0.0, 1.0, 0.5}}, bad).find("maxeval"), std::string::npos);
  bad = ok;
  bad.xtol_rel = 0.0;
  EXPECT_NE(message({{"k", 0.0, 1.0, 0.5}}, bad).find("xtol_rel"), std::string::npos);
}

}  // namespace
}  // namespace seatpan::optimizer
