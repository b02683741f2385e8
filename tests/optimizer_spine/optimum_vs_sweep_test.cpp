// Verification of the optimiser on the coarse FE spine (issue 4, "Verification"), m50 occupant.
//
// Reference: the dense sweep — 0.1° over 0–40° (401 points; one coarse evaluation takes ~0.3 s
// since the modal harmonic solver is set up once per evaluation, so this is ~2 min). Its minimum by the
// plateau rule of band.hpp (the optimiser's own rule) is the reference. The second, "refining" sweep
// below lies on the same grid and is answered from the cache; it is kept so that a coarser first sweep
// (step_deg) can be chosen again if the evaluation ever becomes expensive.
//
// Everything runs in ONE test so that ONE EvaluationCache of metrics (metrics do not depend on the
// weights) serves every sweep and every optimisation: a point is solved at most once.
//
// Tolerances: the optimum agrees with the refined reference within xtol = 0.1° (plus 1e-9 for the
// grid arithmetic); ≤ 25 distinct points per optimisation's search (maxeval; the band phase has its own
// budget). The objective is the default one: fixed references, lumbar discs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/optimizer/band.hpp"
#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/sweep.hpp"

namespace {

using namespace seatpan;

constexpr double kXtol = 0.1;
constexpr double kGrid = 1e-9;  // grid round-off (0.1 is not exact in binary)

struct Reference {
  double angle = 0.0;  // by the plateau rule
  optimizer::Band plateau;
};

// Dense 0.1° sweep (401 points), then 0.1° within ±0.5° of its optimum (cache hits).
Reference dense_sweep(optimizer::Evaluator& model, const optimizer::Weights& w,
                      optimizer::EvaluationCache& cache) {
  optimizer::SweepOptions coarse;
  coarse.step_deg = 0.1;  // the dense reference: 401 points
  coarse.plateau_min_width = kXtol;
  optimizer::Objective j1(w);
  const auto s = optimizer::sweep(model, j1, coarse, &cache);
  const double centre = s.rows.at(s.best).angle_deg();

  optimizer::SweepOptions fine = coarse;
  fine.step_deg = 0.1;
  fine.from_deg = std::max(0.0, centre - 0.5);
  fine.to_deg = std::min(40.0, centre + 0.5);
  optimizer::Objective j2(w);
  const auto f = optimizer::sweep(model, j2, fine, &cache);

  // Union of both grids, one record per angle, so the plateau rule sees the whole curve.
  std::map<long long, optimizer::EvaluationRecord> merged;
  for (const auto* rows : {&s.rows, &f.rows})
    for (const auto& r : *rows) merged.emplace(std::llround(r.angle_deg() / kGrid), r);
  std::vector<optimizer::EvaluationRecord> all;
  for (auto& [k, r] : merged) all.push_back(r);
  Reference ref;
  ref.plateau = optimizer::find_band(all, coarse.plateau_rtol);
  ref.angle = all.at(optimizer::reported_point(all, coarse.plateau_rtol, kXtol)).angle_deg();
  return ref;
}

}  // namespace

TEST(OptimumVsDenseSweep, CoarseSpineM50AllWeightLimits) {
  app::JobSpec spec;
  spec.model = "fe";
  spec.mesh = "coarse";
  spec.occupant = "m50";
  app::ModelEvaluator model(spec);
  optimizer::EvaluationCache cache;

  // From the STHT limit to the disc-pressure limit; the optimum must move monotonically along this list.
  const std::vector<optimizer::Weights> weights = {{1, 0}, {1, 0.3}, {1, 1}, {0.3, 1}, {0, 1}};
  std::vector<double> optimum, reference;
  for (const auto& w : weights) {
    SCOPED_TRACE(testing::Message() << "weights (" << w.stht << ", " << w.pressure << ")");
    const Reference ref = dense_sweep(model, w, cache);
    optimizer::Objective j(w);
    optimizer::OptimizeOptions o;  // default strategy, xtol 0.1°, maxeval 25, range 0–40°
    const auto r = optimizer::optimize(model, j, o, &cache);
    std::printf(
        "weights (%.1f, %.1f): optimum %.3f deg (plateau [%.3f, %.3f]%s), reference %.3f deg "
        "(plateau [%.3f, %.3f]%s), %zu points, %d FE solves so far\n",
        w.stht, w.pressure, r.angle_deg(), r.plateau.lo.at(0), r.plateau.hi.at(0),
        optimizer::is_plateau(r.plateau, kXtol) ? " flat" : "", ref.angle, ref.plateau.lo.at(0),
        ref.plateau.hi.at(0), optimizer::is_plateau(ref.plateau, kXtol) ? " flat" : "", r.evaluations.size(),
        model.solves());
    std::printf("  flat bands: 0.5%% [%.2f, %.2f], 2%% [%.2f, %.2f]%s\n", r.bands.at(0).lo.at(0),
                r.bands.at(0).hi.at(0), r.bands.at(1).lo.at(0), r.bands.at(1).hi.at(0),
                r.on_bound ? ", on a bound" : "");

    EXPECT_LE(r.search_points, 25) << "distinct points of one optimisation's search";
    EXPECT_NEAR(r.angle_deg(), ref.angle, kXtol + kGrid) << "optimum vs refined sweep minimum";
    if (optimizer::is_plateau(ref.plateau, kXtol)) {
      // On a plateau both report its lowest angle; the optimiser must have found the flat part too.
      EXPECT_TRUE(optimizer::is_plateau(r.plateau, kXtol))
          << "sweep is flat on [" << ref.plateau.lo.at(0) << ", " << ref.plateau.hi.at(0) << "]";
      EXPECT_NEAR(r.plateau.lo.at(0), ref.plateau.lo.at(0), kXtol + kGrid) << "plateau onset";
    }
    optimum.push_back(r.angle_deg());
    reference.push_back(ref.angle);
  }

  // Monotonic: between the STHT minimum (weights 1,0) and the disc-pressure minimum (0,1), in the
  // direction from the first to the second, each step within the xtol the angles are known to.
  const double dir = reference.back() >= reference.front() ? 1.0 : -1.0;
  for (std::size_t i = 1; i < optimum.size(); ++i) {
    EXPECT_GE(dir * (optimum[i] - optimum[i - 1]), -kXtol - kGrid)
        << "optimum moved backwards between weight sets " << i - 1 << " and " << i;
    EXPECT_GE(dir * (reference[i] - reference[i - 1]), -kGrid)
        << "reference minimum moved backwards between weight sets " << i - 1 << " and " << i;
  }
  std::printf("total coarse FE solves: %d (cache %zu points)\n", model.solves(), cache.size());
}
