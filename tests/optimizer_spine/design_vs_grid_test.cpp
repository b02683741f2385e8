// Verification of the n-variable design search on the coarse FE spine (issue 19, "Design variables"):
// pan angle × back angle, the seated body on the cushion with a backrest, J = S/S_ref + P/P_ref.
//
// The full reference, a dense 41 × 21 grid (1 deg × 2 deg, 861 solves), is bench/design/grid_vs_nlopt
// (docs/design.md gives its figures). This test is its smaller proxy, at about a fifth of the solves:
//   global  an 11 × 11 grid (4 deg × 4 deg, 121 solves): no grid point may beat the search's J;
//   local   the 3 × 3 patch of the DENSE grid's step (1 deg, 2 deg) centred on the search's optimum:
//           no neighbour at the dense grid's resolution may beat it either.
// Together: the search's optimum is at least as good as the dense grid's best within its step (the
// issue's "within the grid step"), using <= 1/10 of the dense grid's solves (<= 86, here 50 by budget).
// Tolerance on J: 1e-6 relative (the solves are deterministic; J is compared, not positions, because a
// flat direction may put an equally good optimum anywhere along it). Unconstrained and with the
// trunk-thigh angle constraint (design.json), where only feasible grid points compete.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/seat_constraints.hpp"
#include "seatpan/optimizer/design_driver.hpp"
#include "seatpan/spine/evaluation.hpp"
#include "seatpan/spine/spine_model.hpp"

namespace {

using namespace seatpan;

class SeatEvaluator final : public optimizer::Evaluator {
 public:
  optimizer::Metrics evaluate(const optimizer::DesignPoint& p) override {
    spine::SpineModelSpec s;
    s.mesh = "coarse";
    s.calibration = "seated";
    s.seat_contact = "cushion";
    s.seat_pan_angle_deg = p.x.at(0);
    s.back_angle_deg = p.x.at(1);
    ++solves;
    return app::to_metrics(spine::evaluate(spine::build_spine_model(s), spine::EvaluationOptions{}));
  }
  std::string name() const override { return "fe/coarse/seated/cushion"; }
  int solves = 0;
};

optimizer::DesignSpace pan_back() {
  optimizer::DesignSpace s;
  s.add({"angle", "deg", 20.0, true, 0.0, 40.0, 0.1});
  s.add({"back", "deg", 40.0, true, 20.0, 60.0, 0.1});
  return s;
}

// J at a design, through the same objective (fixed references) as the search.
double objective_at(SeatEvaluator& model, double pan, double back) {
  optimizer::Objective j({1.0, 1.0});
  const auto m = model.evaluate({{pan, back}});
  j.bind({{pan, back}}, m);
  return j.evaluate(m).value;
}

void check_against_grids(bool constrained) {
  SeatEvaluator model;
  optimizer::Objective objective({1.0, 1.0});
  const auto space = pan_back();
  const app::TrunkThighRange range = app::comfortable_trunk_thigh_range();
  optimizer::DesignOptions o;  // 25 evaluations per variable
  if (constrained) o.constraints = app::trunk_thigh_constraints(space, range);
  const optimizer::DesignResult r = optimizer::optimize_design(model, objective, space, o);
  const double j_search = r.optimum.record.objective;
  EXPECT_LE(r.evaluation_count, 86) << "more than 1/10 of the dense 41 x 21 grid";
  EXPECT_TRUE(r.optimum.feasible);
  std::printf("search: angle %.3f back %.3f J %.6f, %d solves\n", r.x[0], r.x[1], j_search,
              r.evaluation_count);

  auto feasible = [&](double pan, double back) {
    if (!constrained) return true;
    const double t = app::trunk_thigh_angle_deg(pan, back);
    return t >= range.min_deg - 1e-9 && t <= range.max_deg + 1e-9;
  };
  SeatEvaluator reference;
  double best_grid = INFINITY;
  for (double back = 20.0; back <= 60.0 + 1e-9; back += 4.0)
    for (double pan = 0.0; pan <= 40.0 + 1e-9; pan += 4.0)
      if (feasible(pan, back)) best_grid = std::min(best_grid, objective_at(reference, pan, back));
  EXPECT_LE(j_search, best_grid * (1.0 + 1e-6)) << "a point of the 4-deg grid beats the search";
  for (int i = -1; i <= 1; ++i)
    for (int k = -1; k <= 1; ++k) {
      const double pan = r.x[0] + i * 1.0, back = r.x[1] + k * 2.0;
      if (pan < 0.0 || pan > 40.0 || back < 20.0 || back > 60.0 || (i == 0 && k == 0) || !feasible(pan, back))
        continue;
      const double j = objective_at(reference, pan, back);
      EXPECT_LE(j_search, j * (1.0 + 1e-6)) << "neighbour (" << pan << ", " << back << ") beats the search";
    }
  std::printf("best of the 11 x 11 grid: J %.6f (%d reference solves)\n", best_grid, reference.solves);
}

TEST(DesignVsGrid, PanAndBackAngleUnconstrained) { check_against_grids(false); }

TEST(DesignVsGrid, PanAndBackAngleWithTheTrunkThighConstraint) { check_against_grids(true); }

}  // namespace
