// The n-variable design job (design_job.hpp): its fields' checks, `vary = angle` giving today's 1-D
// answer, the JSON forms, and the Pareto front end to end on the coarse FE spine.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "job_rejection.hpp"
#include "seatpan/app/design_job.hpp"
#include "seatpan/app/job.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/schema.hpp"

namespace seatpan::app {
namespace {

using seatpan::app::testing::rejection;

TEST(DesignJob, FieldsAreCheckedByName) {
  auto with = [](auto f) {
    JobSpec s;
    f(s);
    return rejection(s);
  };
  EXPECT_NE(with([](JobSpec& s) { s.vary = "seat-height"; }).find("'vary'"), std::string::npos);
  EXPECT_NE(with([](JobSpec& s) { s.vary = "angle,angle"; }).find("named twice"), std::string::npos);
  EXPECT_NE(with([](JobSpec& s) { s.bounds = "angle=0:30"; }).find("'bounds'"), std::string::npos);
  EXPECT_NE(with([](JobSpec& s) { s.vary = "angle", s.bounds = "angle=10"; }).find("NAME=LO:HI"),
            std::string::npos);
  EXPECT_NE(with([](JobSpec& s) { s.vary = "angle", s.bounds = "angle=x:30"; }).find("not a number"),
            std::string::npos);
  EXPECT_NE(with([](JobSpec& s) { s.vary = "angle", s.bounds = "angle=30:10"; }).find("LO < HI"),
            std::string::npos);
  EXPECT_NE(with([](JobSpec& s) { s.vary = "angle", s.bounds = "angle=10:50"; }).find("outside the limits"),
            std::string::npos);
  EXPECT_NE(with([](JobSpec& s) {
              s.vary = "angle", s.bounds = "angle=10:30", s.angle_min_deg = 5.0;
            }).find("given twice"),
            std::string::npos);
  EXPECT_NE(with([](JobSpec& s) { s.pareto = "stht,pressure"; }).find("'pareto'"), std::string::npos);
  EXPECT_NE(with([](JobSpec& s) { s.vary = "angle", s.pareto = "stht,stht"; }).find("'pareto'"),
            std::string::npos);
  EXPECT_NE(with([](JobSpec& s) { s.vary = "angle", s.pareto_points = 7; }).find("'pareto_points'"),
            std::string::npos);
  EXPECT_NE(with([](JobSpec& s) {
              s.vary = "angle", s.pareto = "stht,pressure", s.pareto_points = 1;
            }).find("'pareto_points'"),
            std::string::npos);
  EXPECT_EQ(with([](JobSpec& s) { s.vary = "angle", s.bounds = "angle=10:30", s.pareto = "pressure,stht"; }),
            "");
}

TEST(DesignJob, SpaceHoldsEveryVariableAndVariesTheNamedOnes) {
  JobSpec s;
  s.vary = "angle";
  s.bounds = "angle=5:35";
  const auto space = design_space(s);
  ASSERT_EQ(space.size(), 1u);  // the rigid seat without a backrest has only the pan angle
  const auto& a = space.variables().at(space.index("angle"));
  EXPECT_TRUE(a.varied);
  EXPECT_EQ(a.lower, 5.0);
  EXPECT_EQ(a.upper, 35.0);
  EXPECT_EQ(a.xtol, s.xtol_deg);
  EXPECT_TRUE(design_constraints(s, space).empty());  // no back angle: no trunk-thigh constraint
}

TEST(DesignJob, JobFileCarriesTheDesignFieldsOnlyWhenSet) {
  JobSpec s;
  EXPECT_FALSE(to_json(s).contains("design"));  // a 1-D job's file is what it always was
  s.vary = "angle";
  s.pareto = "stht,pressure";
  s.pareto_points = 3;
  const auto j = to_json(s);
  EXPECT_EQ(j.at("design").at("vary"), "angle");
  const JobSpec back = spec_from_json(j);
  EXPECT_EQ(back.vary, "angle");
  EXPECT_EQ(back.pareto, "stht,pressure");
  EXPECT_EQ(back.pareto_points, 3);
}

TEST(DesignJob, ResultJsonRoundTrip) {
  JobResult r;
  r.optimal_angle_deg = 12.5;
  r.nlopt_result = "XTOL_REACHED";
  r.design = {{"angle", "angle_deg", "deg", 12.5, true, 0.0, 40.0, false}};
  r.constraints = {{"trunk-thigh angle <= 120 deg", -0.5, true}};
  r.pareto_terms = {"pressure", "stht"};
  r.pareto = {{{10.0}, 0.4, 1.5, "min pressure"}, {{14.0}, 0.45, 1.45, "min stht"}};
  r.pareto_removed = {{{9.0}, 0.4, 1.6, "weights 0.5, 0.5"}};
  Evaluation e{12.5, 2.1, 1.4, 0.4, "L4-L5"};
  e.design = {12.5};  // by name: the comfort figures stand between the level and the design point
  r.evaluations = {e};
  const auto j = to_json(r);
  EXPECT_EQ(j.at("design").at("angle_deg"), 12.5);
  EXPECT_EQ(j.at("pareto").at(1).at("terms").at("stht"), 1.45);
  EXPECT_EQ(j.at("pareto").at(0).at("design").at("angle_deg"), 10.0);
  const JobResult back = j.get<JobResult>();
  ASSERT_EQ(back.design.size(), 1u);
  EXPECT_EQ(back.design[0].value, 12.5);
  EXPECT_EQ(back.constraints.at(0).value, -0.5);
  ASSERT_EQ(back.pareto.size(), 2u);
  EXPECT_EQ(back.pareto[1].second, 1.45);
  EXPECT_EQ(back.pareto_removed.at(0).subproblem, "weights 0.5, 0.5");
  EXPECT_EQ(back.evaluations.at(0).design, std::vector<double>{12.5});
  EXPECT_FALSE(to_json(JobResult{}).contains("design"));  // a 1-D answer keeps today's keys
}

// The FE spine, coarse mesh (about 0.3 s per evaluation): `vary = angle` is today's 1-D search, point
// for point (design_driver.hpp delegates to the 1-D driver; tests/optimizer prove the driver equal).
TEST(DesignJob, VaryAngleIsTodaysSearch) {
  JobSpec s;
  s.maxeval = 12;
  const JobResult line = run_job(s);
  s.vary = "angle";
  const JobResult design = run_job(s);
  EXPECT_EQ(design.optimal_angle_deg, line.optimal_angle_deg);
  EXPECT_EQ(design.objective, line.objective);
  ASSERT_EQ(design.evaluations.size(), line.evaluations.size());
  for (std::size_t i = 0; i < line.evaluations.size(); ++i) {
    EXPECT_EQ(design.evaluations[i].angle_deg, line.evaluations[i].angle_deg) << i;
    EXPECT_EQ(design.evaluations[i].objective, line.evaluations[i].objective) << i;
  }
  ASSERT_EQ(design.flat_bands.size(), line.flat_bands.size());
  for (std::size_t i = 0; i < line.flat_bands.size(); ++i) {
    EXPECT_EQ(design.flat_bands[i].lo_deg, line.flat_bands[i].lo_deg);
    EXPECT_EQ(design.flat_bands[i].hi_deg, line.flat_bands[i].hi_deg);
  }
  EXPECT_EQ(design.on_bound, line.on_bound);
  EXPECT_EQ(design.nlopt_result, line.nlopt_result);
  ASSERT_EQ(design.design.size(), 1u);
}

// The front of the lumbar pressure against the STHT over the pan angle: non-dominated, sorted, the
// anchors at its ends, every design inside the range.
TEST(DesignJob, ParetoFrontOnTheCoarseSpine) {
  JobSpec s;
  s.vary = "angle";
  s.maxeval = 12;
  s.pareto = "pressure,stht";
  s.pareto_points = 3;
  const JobResult r = run_job(s);
  ASSERT_EQ(r.pareto_terms, (std::vector<std::string>{"pressure", "stht"}));
  ASSERT_FALSE(r.pareto.empty());
  EXPECT_EQ(r.pareto.size() + r.pareto_removed.size(), 3u);
  for (std::size_t i = 1; i < r.pareto.size(); ++i) {
    EXPECT_GT(r.pareto[i].first, r.pareto[i - 1].first);
    EXPECT_LT(r.pareto[i].second, r.pareto[i - 1].second);
  }
  for (const auto& p : r.pareto) {
    EXPECT_GE(p.design.at(0), 0.0);
    EXPECT_LE(p.design.at(0), 40.0);
  }
  // The weighted optimum is no better in both terms than the whole front (it lies on or above it).
  for (const auto& p : r.pareto)
    EXPECT_FALSE(p.first > r.disc_pressure_max_mpa * (1 + 1e-9) && p.second > r.stht_peak * (1 + 1e-9))
        << p.subproblem;
  const auto j = to_json(r);
  EXPECT_EQ(j.at("pareto").size(), r.pareto.size());
}

// The seat's fields as design variables: pan and back angle of the seated body on the cushion, with the
// trunk-thigh constraint. The answer is the best feasible evaluated design, within the budget, its
// constraints met, every design variable reported by its job field.
TEST(DesignJob, PanAndBackAngleOnTheCushionSeat) {
  JobSpec s;
  s.calibration = Calibration::seated;
  s.seat_contact = SeatContact::cushion;
  s.back_angle_deg = 30.0;
  s.vary = "angle,back";
  s.maxeval = 15;  // per variable: 30 in all
  const JobResult r = run_job(s);
  EXPECT_LE(r.evaluations.size(), 30u);
  ASSERT_EQ(r.design.size(), 5u);  // angle, back (varied); lumbar 0 mm, cushion k and c (seat.json's)
  EXPECT_EQ(r.design[1].key, "back_angle_deg");
  EXPECT_TRUE(r.design[0].varied && r.design[1].varied);
  EXPECT_FALSE(r.design[2].varied);
  EXPECT_EQ(r.design[2].key, "lumbar_support_mm");
  EXPECT_EQ(r.design[3].key, "cushion_stiffness_n_per_mm3");
  EXPECT_EQ(r.design[3].value, 4.0e-4);
  ASSERT_EQ(r.constraints.size(), 2u);
  for (const auto& c : r.constraints) EXPECT_TRUE(c.satisfied) << c.name;
  const double tt = 90.0 + r.design[1].value - r.design[0].value;
  EXPECT_GE(tt, 95.0 - 1e-3);
  EXPECT_LE(tt, 120.0 + 1e-3);
  double best = INFINITY;
  for (const auto& e : r.evaluations) {
    ASSERT_EQ(e.design.size(), 5u);
    const double t = 90.0 + e.design[1] - e.design[0];
    if (t >= 95.0 - 1e-3 && t <= 120.0 + 1e-3) best = std::min(best, e.objective);
  }
  EXPECT_EQ(r.objective, best);
  EXPECT_EQ(r.optimal_angle_deg, r.design[0].value);
}

}  // namespace
}  // namespace seatpan::app
