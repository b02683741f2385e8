// The n-variable design search (optimizer/design_driver.hpp) against a dense grid on the FE spine:
// pan angle × back angle (default 41 × 21: 0-40 deg by 1, 20-60 deg by 2) on the seated body on the
// cushion with a backrest, objective J = S/S_ref + P/P_ref (the job's default weights and references).
// Prints, for the unconstrained search and for the trunk-thigh constraint (design.json), the grid's best
// point, the search's optimum, their distance in grid steps and both evaluation counts; then a 4-variable
// search (pan, back, lumbar support, cushion stiffness) and its evaluation count. Figures, never pass/fail.
//   grid_vs_nlopt [--mesh coarse] [--pan-step 1] [--back-step 2] [--per-variable 25] [--grid-csv FILE]
//                 [--load-grid FILE] [--no-grid] [--no-4d] [--pareto N]
// --grid-csv writes the grid (pan, back, S, P, J); --load-grid reads one back instead of solving it.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/seat_constraints.hpp"
#include "seatpan/fe/process_policy.hpp"
#include "seatpan/optimizer/design_driver.hpp"
#include "seatpan/optimizer/pareto.hpp"
#include "seatpan/spine/evaluation.hpp"
#include "seatpan/spine/spine_model.hpp"

namespace {

using namespace seatpan;

struct Args {
  std::string mesh = "coarse";
  double pan_step = 1.0, back_step = 2.0;
  int per_variable = 25;
  std::string grid_csv, load_grid;
  bool grid = true, four_d = true;
  int pareto = 0;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument("option " + k + " needs a value");
      return argv[++i];
    };
    if (k == "--mesh")
      a.mesh = value();
    else if (k == "--pan-step")
      a.pan_step = std::stod(value());
    else if (k == "--back-step")
      a.back_step = std::stod(value());
    else if (k == "--per-variable")
      a.per_variable = std::stoi(value());
    else if (k == "--grid-csv")
      a.grid_csv = value();
    else if (k == "--load-grid")
      a.load_grid = value();
    else if (k == "--no-grid")
      a.grid = false;
    else if (k == "--no-4d")
      a.four_d = false;
    else if (k == "--pareto")
      a.pareto = std::stoi(value());
    else
      throw std::invalid_argument("unknown option " + k);
  }
  return a;
}

// The seated body on the cushion with a backrest; the design vector is (pan, back, lumbar, cushion k),
// in the order of the space below.
class SeatEvaluator final : public optimizer::Evaluator {
 public:
  explicit SeatEvaluator(std::string mesh) : mesh_(std::move(mesh)) {}
  optimizer::Metrics evaluate(const optimizer::DesignPoint& p) override {
    spine::SpineModelSpec s;
    s.mesh = mesh_;
    s.calibration = "seated";
    s.seat_contact = "cushion";
    s.seat_pan_angle_deg = p.x.at(0);
    s.back_angle_deg = p.x.at(1);
    s.lumbar_support_mm = p.x.at(2);
    s.cushion_stiffness_n_per_mm3 = p.x.at(3);
    ++solves;
    return app::to_metrics(spine::evaluate(spine::build_spine_model(s), spine::EvaluationOptions{}));
  }
  std::string name() const override { return "fe/" + mesh_ + "/seated/cushion"; }
  int solves = 0;

 private:
  std::string mesh_;
};

constexpr double kLumbar = 0.0, kCushionK = 4.0e-4;  // seat.json's cushion; no lumbar support

optimizer::DesignSpace space(bool four) {
  optimizer::DesignSpace s;
  s.add({"angle", "deg", 20.0, true, 0.0, 40.0, 0.1});
  s.add({"back", "deg", 40.0, true, 20.0, 60.0, 0.1});
  if (four) {
    s.add({"lumbar", "mm", 20.0, true, 0.0, 40.0, 0.5});
    s.add({"cushion-k", "N/mm3", 4.0e-4, true, 1.5e-4, 1.2e-3, 1e-5});
  } else {
    s.add({"lumbar", "mm", kLumbar, false, 0, 0, 0});
    s.add({"cushion-k", "N/mm3", kCushionK, false, 0, 0, 0});
  }
  return s;
}

struct GridPoint {
  double pan, back, s, p, j;
};

std::vector<GridPoint> solve_grid(const Args& a, SeatEvaluator& eval) {
  std::vector<GridPoint> grid;
  optimizer::Objective objective({1.0, 1.0});
  const int np = static_cast<int>(std::lround(40.0 / a.pan_step)) + 1;
  const int nb = static_cast<int>(std::lround(40.0 / a.back_step)) + 1;
  const auto t0 = std::chrono::steady_clock::now();
  for (int ib = 0; ib < nb; ++ib)
    for (int ip = 0; ip < np; ++ip) {
      const double pan = ip * a.pan_step, back = 20.0 + ib * a.back_step;
      const auto m = eval.evaluate({{pan, back, kLumbar, kCushionK}});
      objective.bind({{pan, back}}, m);
      const auto v = objective.evaluate(m);
      grid.push_back({pan, back, *v.term("stht").value, *v.term("pressure").value, v.value});
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "\rgrid %zu/%d  %.0f s", grid.size(), np * nb, el);
    }
  std::fprintf(stderr, "\n");
  return grid;
}

std::vector<GridPoint> load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<GridPoint> g;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    GridPoint p{};
    char c;
    std::istringstream s(line);
    s >> p.pan >> c >> p.back >> c >> p.s >> c >> p.p >> c >> p.j;
    if (s) g.push_back(p);
  }
  return g;
}

const GridPoint* grid_best(const std::vector<GridPoint>& g, const app::TrunkThighRange* range) {
  const GridPoint* best = nullptr;
  for (const auto& p : g) {
    if (range) {
      const double t = app::trunk_thigh_angle_deg(p.pan, p.back);
      if (t < range->min_deg - 1e-9 || t > range->max_deg + 1e-9) continue;
    }
    if (!best || p.j < best->j) best = &p;
  }
  return best;
}

void compare(const char* label, const std::vector<GridPoint>& grid, const GridPoint* gb,
             const optimizer::DesignResult& r, const Args& a) {
  fmt::print("{}:\n", label);
  if (gb)
    fmt::print(
        "  grid ({} points)      angle {:6.2f} deg  back {:6.2f} deg  J {:.6f}  (S {:.4f}, P {:.4f} MPa)\n",
        grid.size(), gb->pan, gb->back, gb->j, gb->s, gb->p);
  const auto& o = r.optimum.record;
  fmt::print(
      "  search ({} solves)    angle {:6.2f} deg  back {:6.2f} deg  J {:.6f}  (S {:.4f}, P {:.4f} MPa)\n",
      r.evaluation_count, r.x[0], r.x[1], o.objective, o.stht_peak.value_or(NAN),
      o.disc_pressure_max_mpa.value_or(NAN));
  if (gb) {
    fmt::print("  distance: {:.2f} pan steps, {:.2f} back steps; J search - J grid = {:+.3g} ({:+.3g} %)\n",
               std::fabs(r.x[0] - gb->pan) / a.pan_step, std::fabs(r.x[1] - gb->back) / a.back_step,
               o.objective - gb->j, 100.0 * (o.objective - gb->j) / gb->j);
    fmt::print("  evaluations: search / grid = {} / {} = {:.3f}\n", r.evaluation_count, grid.size(),
               static_cast<double>(r.evaluation_count) / grid.size());
  }
  for (const auto& c : r.optimum.constraints) fmt::print("  constraint {}: g = {:.4g}\n", c.name, c.value);
  fmt::print("  {} ; {:.0f} s\n", r.stop_reason, r.elapsed_s);
  for (const auto& w : r.warnings) fmt::print("  warning: {}\n", w);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) try {
  fe::apply_process_policy();
  const Args a = parse(argc, argv);
  const app::TrunkThighRange range = app::comfortable_trunk_thigh_range();
  fmt::print(
      "mesh {}, seated body on the cushion with a backrest, J = S/1 + P/0.46 MPa; trunk-thigh {:g}-{:g} "
      "deg\n",
      a.mesh, range.min_deg, range.max_deg);
  std::vector<GridPoint> grid;
  if (!a.load_grid.empty()) {
    grid = load(a.load_grid);
  } else if (a.grid) {
    SeatEvaluator eval(a.mesh);
    const auto t0 = std::chrono::steady_clock::now();
    grid = solve_grid(a, eval);
    fmt::print("grid: {} solves in {:.0f} s\n", eval.solves,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (!a.grid_csv.empty()) {
      std::ofstream out(a.grid_csv);
      out << "angle_deg,back_angle_deg,stht_peak,disc_pressure_max_mpa,objective\n";
      for (const auto& p : grid)
        out << fmt::format("{},{},{:.10g},{:.10g},{:.10g}\n", p.pan, p.back, p.s, p.p, p.j);
    }
  }

  optimizer::DesignOptions o;
  o.maxeval_per_variable = a.per_variable;
  {
    SeatEvaluator eval(a.mesh);
    optimizer::Objective j({1.0, 1.0});
    const auto r = optimizer::optimize_design(eval, j, space(false), o);
    compare("2 variables (pan, back), unconstrained", grid, grid.empty() ? nullptr : grid_best(grid, nullptr),
            r, a);
  }
  {
    SeatEvaluator eval(a.mesh);
    optimizer::Objective j({1.0, 1.0});
    auto oc = o;
    const auto s = space(false);
    oc.constraints = app::trunk_thigh_constraints(s, range);
    const auto r = optimizer::optimize_design(eval, j, s, oc);
    compare("2 variables (pan, back), trunk-thigh constraint", grid,
            grid.empty() ? nullptr : grid_best(grid, &range), r, a);
  }
  if (a.four_d) {
    SeatEvaluator eval(a.mesh);
    optimizer::Objective j({1.0, 1.0});
    auto o4 = o;
    o4.maxeval_per_variable = 30;
    const auto s = space(true);
    o4.constraints = app::trunk_thigh_constraints(s, range);
    const auto r = optimizer::optimize_design(eval, j, s, o4);
    fmt::print(
        "4 variables (pan, back, lumbar, cushion-k), trunk-thigh constraint:\n  {}\n  J {:.6f}, {} solves "
        "(budget {}), {:.0f} s\n  {}\n",
        s.describe(r.x), r.optimum.record.objective, r.evaluation_count, r.budget, r.elapsed_s,
        r.stop_reason);
  }
  if (a.pareto > 0) {
    SeatEvaluator eval(a.mesh);
    optimizer::Objective proto({1.0, 1.0});
    optimizer::ParetoOptions po;
    po.first = "pressure";
    po.second = "stht";
    po.points = a.pareto;
    po.design = o;
    const auto s = space(false);
    po.design.constraints = app::trunk_thigh_constraints(s, range);
    const auto r = optimizer::pareto_front(eval, proto, s, po);
    fmt::print("Pareto front pressure vs STHT (epsilon, {} points, {} solves, {:.0f} s):\n", a.pareto,
               r.evaluation_count, r.elapsed_s);
    for (const auto& p : r.front)
      fmt::print("  angle {:6.2f} back {:6.2f}  P {:.4f} MPa  S {:.4f}   {}\n", p.x[0], p.x[1], p.first,
                 p.second, p.subproblem);
    for (const auto& p : r.dominated)
      fmt::print("  removed (dominated): angle {:6.2f} back {:6.2f}  P {:.4f}  S {:.4f}  {}\n", p.x[0],
                 p.x[1], p.first, p.second, p.subproblem);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "grid_vs_nlopt: %s\n", e.what());
  return 1;
}
