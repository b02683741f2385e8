// The optimiser against the dense sweep on the FE spine: evaluations and wall time of each, their ratio
// (goal of issue 4: >= 16x fewer evaluations) and the angle difference. Prints figures, never pass/fail.
//   bench_optimize_vs_sweep [--mesh coarse|default] [--step 0.1] [--occupant m50] [--weights 1,1]
//                           [--curve] [--no-sweep]
// The two sides use separate evaluators and caches, so each side's count and time are its own.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/sweep.hpp"

namespace {

using namespace seatpan;

struct Args {
  std::string mesh = "coarse", occupant = "m50";
  double step = 0.1, ws = 1.0, wp = 1.0;
  bool curve = false, sweep = true;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument("option " + k + " needs a value");
      return argv[++i];
    };
    if (k == "--mesh") {
      a.mesh = value();
    } else if (k == "--step") {
      a.step = std::stod(value());
    } else if (k == "--occupant") {
      a.occupant = value();
    } else if (k == "--weights") {
      const std::string v = value();
      const auto comma = v.find(',');
      if (comma == std::string::npos) throw std::invalid_argument("--weights expects WS,WP, got " + v);
      a.ws = std::stod(v.substr(0, comma));
      a.wp = std::stod(v.substr(comma + 1));
    } else if (k == "--curve") {
      a.curve = true;
    } else if (k == "--no-sweep") {
      a.sweep = false;
    } else {
      throw std::invalid_argument("unknown option " + k +
                                  " (valid: --mesh --step --occupant --weights --curve --no-sweep)");
    }
  }
  return a;
}

app::JobSpec spec_for(const Args& a) {
  app::JobSpec s;
  s.model = "fe";
  s.mesh = a.mesh;
  s.occupant = a.occupant;
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(const Args& a) {
  const optimizer::Weights w{a.ws, a.wp};
  std::printf("FE spine, mesh %s, occupant %s, weights (%g, %g), range 0-40 deg, fixed references\n",
              a.mesh.c_str(), a.occupant.c_str(), a.ws, a.wp);

  app::ModelEvaluator opt_model(spec_for(a));
  optimizer::Objective opt_j(w);
  const auto t_opt = std::chrono::steady_clock::now();
  const optimizer::OptimizeResult r = optimizer::optimize(opt_model, opt_j, optimizer::OptimizeOptions{});
  const double opt_s = seconds_since(t_opt);
  std::printf(
      "optimizer: %.3f deg  J %.6f  S %.6f  P %.6f MPa  band 0.5%% [%.3f, %.3f]  2%% [%.3f, %.3f]%s%s  nlopt "
      "%s\n",
      r.angle_deg(), r.optimum.objective, r.optimum.stht_peak.value_or(NAN),
      r.optimum.disc_pressure_max_mpa.value_or(NAN), r.bands.at(0).lo.at(0), r.bands.at(0).hi.at(0),
      r.bands.at(1).lo.at(0), r.bands.at(1).hi.at(0),
      optimizer::is_plateau(r.plateau, 0.1) ? " (plateau)" : "", r.on_bound ? " (on a bound)" : "",
      r.nlopt_result.c_str());
  std::printf("optimizer points: %d search + %d band\n", r.search_points, r.band_points);
  std::printf("optimizer evaluations (angle order of solving):");
  for (const auto& e : r.evaluations) std::printf(" %.3f", e.angle_deg());
  std::printf("\n");
  if (!a.sweep) {
    std::printf("%-10s %8d evals %9.1f s  (%.2f s/eval)\n", "optimizer", opt_model.solves(), opt_s,
                opt_s / opt_model.solves());
    return 0;
  }

  app::ModelEvaluator sweep_model(spec_for(a));
  optimizer::Objective sweep_j(w);
  optimizer::SweepOptions so;
  so.step_deg = a.step;
  so.plateau_min_width = optimizer::OptimizeOptions{}.xtol;  // the optimiser's rule, like with like
  const auto t_sw = std::chrono::steady_clock::now();
  const optimizer::SweepResult s = optimizer::sweep(sweep_model, sweep_j, so);
  const double sweep_s = seconds_since(t_sw);
  const auto& best = s.rows.at(s.best);
  std::printf(
      "sweep:     %.3f deg  J %.6f  S %.6f  P %.6f MPa  band 0.5%% [%.3f, %.3f]  2%% [%.3f, %.3f]%s\n",
      best.angle_deg(), best.objective, best.stht_peak.value_or(NAN),
      best.disc_pressure_max_mpa.value_or(NAN), s.bands.at(0).lo.at(0), s.bands.at(0).hi.at(0),
      s.bands.at(1).lo.at(0), s.bands.at(1).hi.at(0),
      optimizer::is_plateau(s.plateau, so.plateau_min_width) ? " (plateau)" : "");
  if (a.curve) {
    std::printf("%8s %12s %12s %12s\n", "angle", "J", "S", "P_MPa");
    for (const auto& row : s.rows)
      std::printf("%8.2f %12.6f %12.6f %12.6f\n", row.angle_deg(), row.objective, row.stht_peak.value_or(NAN),
                  row.disc_pressure_max_mpa.value_or(NAN));
  }
  std::printf("\n%-10s %8s %11s %10s\n", "", "evals", "wall_s", "s/eval");
  std::printf("%-10s %8d %11.1f %10.2f\n", "sweep", sweep_model.solves(), sweep_s,
              sweep_s / sweep_model.solves());
  std::printf("%-10s %8d %11.1f %10.2f\n", "optimizer", opt_model.solves(), opt_s,
              opt_s / opt_model.solves());
  std::printf("ratio (sweep/optimizer): %.1fx evaluations, %.1fx wall time (goal >= 16x evaluations)\n",
              static_cast<double>(sweep_model.solves()) / opt_model.solves(), sweep_s / opt_s);
  std::printf("angle difference |optimizer - sweep| = %.3f deg (sweep step %.2f deg)\n",
              std::fabs(r.angle_deg() - best.angle_deg()), a.step);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_optimize_vs_sweep: %s\n", e.what());
    return 1;
  }
}
