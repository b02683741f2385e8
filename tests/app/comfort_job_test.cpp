// The comfort figures and terms through the job layer: the head's a_w is the model's STHT times Wk
// integrated over the sweep (checked by an independent integration), the comfort term is a_w over its
// fixed reference, zero comfort weights leave a job's result bit-identical, and (slow, FE coarse) the
// optimiser's answer with a comfort weight agrees with a sweep of the same objective.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "seatpan/app/job.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/schema.hpp"
#include "seatpan/app/vibration.hpp"
#include "seatpan/comfort/signals.hpp"
#include "seatpan/comfort/wk_weighting.hpp"
#include "seatpan/optimizer/references.hpp"

namespace app = seatpan::app;
using app::JobSpec;

namespace {

// (1/δ)∫ |Wk(f)|²·|H(f)|² df over the grid, |H| linear between the STHT's points (the transfer function's
// interpolation), by Simpson's rule with 200 intervals on every piece: written here, independent of the
// comfort library's trapezoid rule on its own grid.
double mean_weighted_square(const std::vector<double>& f, const std::vector<double>& h) {
  double sum = 0.0;
  for (std::size_t i = 1; i < f.size(); ++i) {
    constexpr int n = 200;
    const double step = (f[i] - f[i - 1]) / n;
    for (int k = 0; k <= n; ++k) {
      const double u = static_cast<double>(k) / n, x = f[i - 1] + u * (f[i] - f[i - 1]);
      const double mod = h[i - 1] + u * (h[i] - h[i - 1]);
      const double y = std::norm(seatpan::comfort::wk(x)) * mod * mod;
      sum += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * y * step / 3.0;
    }
  }
  return sum / (f.back() - f.front());
}

}  // namespace

// A sine at (almost) one frequency: a sweep over 5.000-5.001 Hz at 0.1 g RMS on lumped7. The head's a_w
// is A·[mean |Wk·H|²]^½ with H the model's own STHT: to 1e-9 against the independent integral above, and
// within the band's width of |H(5 Hz)|·|Wk(5 Hz)|·A.
TEST(ComfortJob, HeadAwOfASineAtOneFrequencyIsTheSthtTimesWk) {
  JobSpec s;
  s.model = app::Model::lumped7;
  s.excitation = {0.1, 5.0, 5.001, 2};
  app::validate(s);
  const auto r = seatpan::spine::evaluate(app::build_model(s), app::evaluation_options(s.excitation));
  const auto m = app::assess_comfort(r, app::comfort_excitation(s));
  const double a = 0.1 * seatpan::comfort::kStandardGravity;
  const double by_hand = a * std::sqrt(mean_weighted_square(r.frequency_hz, r.stht));
  EXPECT_NEAR(m.head.a_w_ms2, by_hand, 1e-9 * by_hand);
  const double at_5 = a * r.stht.front() * std::abs(seatpan::comfort::wk(5.0));
  EXPECT_NEAR(m.head.a_w_ms2, at_5, 1e-3 * at_5);
  EXPECT_NEAR(m.seat.a_w_ms2, a * std::abs(seatpan::comfort::wk(5.0)), 1e-3 * a);  // the rigid seat: floor
  EXPECT_DOUBLE_EQ(m.seat_percent, 100.0);
}

// J = w_s S/1 + w_a A/0.315 at every angle, with A the head's a_w of the comfort figures at that angle.
TEST(ComfortJob, HeadAwTermIsTheHeadAwOverItsReference) {
  JobSpec s;
  s.model = app::Model::lumped7;
  s.weight_stht = 1.0, s.weight_pressure = 0.0, s.weight_head_aw = 2.0;
  s.vibration.form = "road:C:60";
  const auto sweep = app::run_sweep(s, 20.0);
  ASSERT_EQ(sweep.rows.size(), 3u);
  const auto r = seatpan::spine::evaluate(app::build_model(s, 0.0), app::evaluation_options(s.excitation));
  const double a_w = app::assess_comfort(r, app::comfort_excitation(s)).head.a_w_ms2;
  for (const auto& row : sweep.rows) {
    EXPECT_EQ(row.head_aw_ms2, a_w) << row.angle_deg;  // deterministic: the same figures
    EXPECT_TRUE(std::isfinite(row.head_vdv_ms175));
    const double j = row.stht_peak / seatpan::optimizer::kSthtReference +
                     2.0 * a_w / seatpan::optimizer::kHeadAwReferenceMs2;
    EXPECT_NEAR(row.objective, j, 1e-12 * j) << row.angle_deg;
  }
  JobSpec v = s;
  v.weight_head_aw = 0.0, v.weight_head_vdv = 1.0;
  const auto vdv = app::run_sweep(v, 40.0);
  for (const auto& row : vdv.rows)
    EXPECT_NEAR(row.objective,
                row.stht_peak + row.head_vdv_ms175 / seatpan::optimizer::kHeadVdvReferenceMs175, 1e-12);
}

// Comfort weights 0 (the default): nothing of the comfort figures is computed, and the answer, every
// evaluation and J are bit for bit those of the job without an excitation (which only adds its warning).
TEST(ComfortJob, ZeroComfortWeightsLeaveTheResultBitIdentical) {
  JobSpec s;
  s.model = app::Model::kim4;
  s.maxeval = 8;
  const auto a = app::run_job(s);
  JobSpec t = s;
  t.vibration.form = "road:C:60";
  const auto b = app::run_job(t);
  EXPECT_EQ(a.optimal_angle_deg, b.optimal_angle_deg);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.stht_term, b.stht_term);
  EXPECT_EQ(b.head_aw_term, 0.0);
  EXPECT_TRUE(std::isnan(b.head_aw_ms2));
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  for (std::size_t i = 0; i < a.evaluations.size(); ++i) {
    EXPECT_EQ(a.evaluations[i].angle_deg, b.evaluations[i].angle_deg);
    EXPECT_EQ(a.evaluations[i].objective, b.evaluations[i].objective);
    EXPECT_TRUE(std::isnan(b.evaluations[i].head_aw_ms2));
  }
  EXPECT_EQ(b.warnings.size(), a.warnings.size() + 1);
  EXPECT_NE(b.warnings.back().find("enters only the comfort terms"), std::string::npos);
  // The JSON of a job without comfort terms has no comfort keys: it reads as it always did.
  const auto j = app::to_json(a);
  EXPECT_FALSE(j.contains("head_aw_ms2"));
  EXPECT_FALSE(j.at("evaluations").at(0).contains("head_aw_ms2"));
  app::ModelEvaluator e(s);
  const auto m = e.evaluate({{10.0}});
  EXPECT_TRUE(std::isnan(m.head_aw_ms2));
  EXPECT_TRUE(std::isnan(m.head_vdv_ms175));
}

TEST(ComfortJob, ResultJsonCarriesTheComfortFiguresBothWays) {
  JobSpec s;
  s.model = app::Model::lumped7;
  s.weight_head_aw = 1.0, s.weight_head_vdv = 0.5;
  s.maxeval = 4;
  const auto r = app::run_job(s);
  ASSERT_TRUE(std::isfinite(r.head_aw_ms2));
  EXPECT_GT(r.head_aw_term, 0.0);
  EXPECT_GT(r.head_vdv_term, 0.0);
  EXPECT_NEAR(r.objective, r.stht_term + r.pressure_term + r.head_aw_term + r.head_vdv_term, 1e-12);
  const auto back = app::to_json(r).get<app::JobResult>();
  EXPECT_EQ(back.head_aw_ms2, r.head_aw_ms2);
  EXPECT_EQ(back.head_vdv_ms175, r.head_vdv_ms175);
  EXPECT_EQ(back.head_aw_term, r.head_aw_term);
  EXPECT_EQ(back.evaluations.at(0).head_aw_ms2, r.evaluations.at(0).head_aw_ms2);
}

// The FE spine (coarse): a 1-D optimisation with a comfort weight against a 2-degree sweep of the same
// objective. The optimiser's J is no worse than the grid's best, its angle lies in the grid's 0.5 % flat
// band widened by one step, and a point both evaluated has the same J in both.
TEST(ComfortSearch, OptimumWithAComfortWeightAgreesWithASweep) {
  JobSpec s;  // fe, coarse, m50, rigid: the paper's body
  s.weight_stht = 1.0, s.weight_pressure = 1.0, s.weight_head_aw = 1.0;
  s.vibration.form = "road:C:60";
  constexpr double step = 2.0;
  const auto grid = app::run_sweep(s, step);
  const auto opt = app::run_job(s);
  double j_min = grid.rows.front().objective;
  for (const auto& row : grid.rows) j_min = std::min(j_min, row.objective);
  EXPECT_LE(opt.objective, j_min * (1 + 1e-9));
  ASSERT_FALSE(grid.flat_bands.empty());
  const auto& band = grid.flat_bands.front();  // 0.5 %
  EXPECT_GE(opt.optimal_angle_deg, band.lo_deg - step);
  EXPECT_LE(opt.optimal_angle_deg, band.hi_deg + step);
  int shared = 0;
  for (const auto& e : opt.evaluations)
    for (const auto& row : grid.rows)
      if (e.angle_deg == row.angle_deg) {
        ++shared;
        EXPECT_EQ(e.objective, row.objective) << e.angle_deg;
        EXPECT_EQ(e.head_aw_ms2, row.head_aw_ms2) << e.angle_deg;
      }
  EXPECT_GT(shared, 0);
  EXPECT_TRUE(std::isfinite(opt.head_aw_ms2));
  EXPECT_GT(opt.head_aw_term, 0.0);
}
