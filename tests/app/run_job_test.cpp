// The job pipeline end to end on the cheap lumped reference models (milliseconds per evaluation).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "seatpan/app/job.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/optimizer/errors.hpp"

using seatpan::app::JobSpec;

TEST(RunJob, LumpedModelHasNoAngleEffectAndNoDiscPressure) {
  JobSpec s;
  s.model = seatpan::app::Model::lumped7;
  const auto r = seatpan::app::run_job(s);
  // A 1-D model's STHT does not depend on the angle: J is flat over the whole range, the plateau rule
  // reports the lowest angle (a bound) and every flat band is the whole range; both are warned about.
  EXPECT_DOUBLE_EQ(r.optimal_angle_deg, 0.0);
  ASSERT_EQ(r.flat_bands.size(), 2u);
  for (const auto& b : r.flat_bands) {
    EXPECT_DOUBLE_EQ(b.lo_deg, 0.0) << b.label;
    EXPECT_DOUBLE_EQ(b.hi_deg, 40.0) << b.label;
  }
  EXPECT_TRUE(r.on_bound);
  bool bound_warning = false, band_warning = false;
  for (const auto& w : r.warnings) {
    bound_warning = bound_warning || w.find("bound") != std::string::npos;
    band_warning = band_warning || w.find("0.5 %") != std::string::npos;
  }
  EXPECT_TRUE(bound_warning && band_warning);
  EXPECT_TRUE(std::isnan(r.disc_pressure_max_mpa));
  EXPECT_NE(r.message.find("pressure"), std::string::npos) << r.message;  // the dropped term is reported
  EXPECT_GT(r.stht_peak, 1.0);
  EXPECT_FALSE(r.evaluations.empty());
  for (const auto& e : r.evaluations) EXPECT_DOUBLE_EQ(e.stht_peak, r.stht_peak);
  const auto j = seatpan::app::to_json(r);
  EXPECT_TRUE(j["disc_pressure_max_mpa"].is_null());
  EXPECT_EQ(j["flat_band_deg"]["0.5%"], nlohmann::json({0.0, 40.0}));
  EXPECT_EQ(j["flat_band_deg"]["2%"], nlohmann::json({0.0, 40.0}));
  EXPECT_EQ(j["on_bound"], true);
  EXPECT_EQ(j["disc_selection"], "lumbar");
}

TEST(RunJob, UnknownDiscLevelIsRefusedNamingIt) {
  JobSpec s;  // fe
  s.disc = "L9-L10";
  try {
    seatpan::app::run_job(s);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'L9-L10'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("disc"), std::string::npos) << e.what();
  }
}

TEST(RunJob, DeterministicAndProgressReported) {
  JobSpec s;
  s.model = seatpan::app::Model::kim4;
  int calls = 0;
  const auto a = seatpan::app::run_job(s, [&](const seatpan::app::Progress& p) {
    ++calls;
    EXPECT_LE(p.evaluations, p.max_evaluations);
  });
  const auto b = seatpan::app::run_job(s);
  EXPECT_GT(calls, 0);
  EXPECT_EQ(a.optimal_angle_deg, b.optimal_angle_deg);
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  for (std::size_t i = 0; i < a.evaluations.size(); ++i)
    EXPECT_EQ(a.evaluations[i].angle_deg, b.evaluations[i].angle_deg);
}

TEST(RunJob, CancelAndInvalid) {
  JobSpec s;
  s.model = seatpan::app::Model::lumped7;
  std::atomic<bool> cancel{true};
  EXPECT_THROW(seatpan::app::run_job(s, {}, &cancel), seatpan::app::JobCancelled);
  s.weight_stht = s.weight_pressure = 0;
  EXPECT_THROW(seatpan::app::run_job(s), std::invalid_argument);
}

// The job's cancel flag reaches inside an FE evaluation: the evaluator polls it itself (before and after
// the model build, then between the analysis steps) and stops with the optimiser's Cancelled, which the
// session passes on as a cancellation.
TEST(RunJob, CancelFlagStopsTheModelEvaluatorInsideTheEvaluation) {
  JobSpec s;  // the FE spine, coarse mesh
  std::atomic<bool> cancel{true};
  seatpan::app::ModelEvaluator evaluator(s, &cancel);
  try {
    evaluator.evaluate(seatpan::optimizer::DesignPoint{{10.0}});
    FAIL() << "expected optimizer::Cancelled";
  } catch (const seatpan::optimizer::Cancelled& e) {
    EXPECT_NE(std::string(e.what()).find("cancelled inside an evaluation, before the model build"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(seatpan::app::evaluation_options(s.excitation).cancelled);  // no flag: no check
  EXPECT_TRUE(seatpan::app::evaluation_options(s.excitation, &cancel).cancelled());
}

// The sweep runs through the app like the optimiser: the spec's range and weights, the plateau rule, and a
// lumped model's missing disc pressure reported (NaN in the rows, a warning) instead of invented.
TEST(RunSweep, GridOverTheSpecsRange) {
  JobSpec s;
  s.model = seatpan::app::Model::kim4;
  s.angle_min_deg = 10;
  s.angle_max_deg = 30;
  int calls = 0;
  const auto r = seatpan::app::run_sweep(s, 5.0, [&](const seatpan::app::Progress& p) {
    ++calls;
    EXPECT_LE(p.evaluations, p.max_evaluations);
  });
  ASSERT_EQ(r.rows.size(), 5u);
  EXPECT_EQ(r.rows.front().angle_deg, 10.0);
  EXPECT_EQ(r.rows.back().angle_deg, 30.0);
  EXPECT_EQ(calls, 5);
  for (const auto& row : r.rows) {
    EXPECT_TRUE(std::isnan(row.disc_pressure_max_mpa));
    EXPECT_DOUBLE_EQ(row.stht_peak, r.rows.front().stht_peak);  // 1-D: no angle effect
  }
  EXPECT_EQ(r.best, 0u);               // flat J: the lowest angle
  ASSERT_EQ(r.flat_bands.size(), 2u);  // flat J: both bands are the whole grid
  for (const auto& b : r.flat_bands) {
    EXPECT_EQ(b.lo_deg, 10.0);
    EXPECT_EQ(b.hi_deg, 30.0);
  }
  EXPECT_FALSE(r.warnings.empty());
  EXPECT_THROW(seatpan::app::run_sweep(s, 3.0), std::invalid_argument);  // 20 deg is not a multiple of 3
  s.maxeval = 0;
  EXPECT_THROW(seatpan::app::run_sweep(s, 5.0), std::invalid_argument);  // validated like every job
}
