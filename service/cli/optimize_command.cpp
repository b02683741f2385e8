#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "common.hpp"
#include "seatpan/app/design_job.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/progress_meter.hpp"
#include "seatpan/app/schema.hpp"
#include "seatpan/app/vibration.hpp"

namespace seatpan::cli {

namespace {

// CSV: the front with --pareto (one row per design: its variables, the two terms, how it was found),
// otherwise every evaluated design (its variables, J, S, P).
void print_design_csv(const app::JobResult& r) {
  std::string head;
  for (const auto& v : r.design) head += v.key + ",";
  if (!r.pareto_terms.empty()) {
    fmt::print("{}{},{},subproblem\n", head, r.pareto_terms[0], r.pareto_terms[1]);
    for (const auto& p : r.pareto) {
      for (double x : p.design) fmt::print("{},", x);
      fmt::print("{},{},\"{}\"\n", p.first, p.second, p.subproblem);
    }
    return;
  }
  fmt::print("{}objective,stht_peak,disc_pressure_max_mpa,disc_pressure_level\n", head);
  for (const auto& e : r.evaluations) {
    for (double x : e.design) fmt::print("{},", x);
    fmt::print("{},{},{},{}\n", e.objective, e.stht_peak, e.disc_pressure_max_mpa, e.disc_pressure_level);
  }
}

void print_design(const app::JobResult& r, const app::JobSpec& s) {
  fmt::print("optimal design ({}, weights {},{}):\n", app::ModelEvaluator(s).name(), s.weight_stht,
             s.weight_pressure);
  for (const auto& v : r.design)
    if (v.varied)
      fmt::print("  {:<10} {:>10.4g} {:<6} (searched {:g}..{:g}{})\n", v.name, v.value, v.unit, v.lower,
                 v.upper, v.at_bound ? ", on a bound" : "");
    else
      fmt::print("  {:<10} {:>10.4g} {:<6} (fixed)\n", v.name, v.value, v.unit);
  fmt::print("objective J = {:.5f} = {:.5f} (STHT) + {:.5f} (disc pressure)\n", r.objective, r.stht_term,
             r.pressure_term);
  fmt::print("STHT peak {:.4f} at {:.3f} Hz; max disc pressure ({}) {:.4f} MPa at {}\n", r.stht_peak,
             r.stht_peak_frequency_hz, r.disc_selection, r.disc_pressure_max_mpa, r.disc_pressure_level);
  for (const auto& c : r.constraints)
    fmt::print("constraint {}: {} (g = {:.3g})\n", c.name, c.satisfied ? "met" : "VIOLATED", c.value);
  fmt::print("{} evaluations, NLopt {}, {:.2f} s\n", r.evaluations.size(), r.nlopt_result, r.elapsed_s);
  if (!r.pareto_terms.empty()) {
    fmt::print("Pareto front, {} vs {} ({} design(s); {} removed as dominated):\n", r.pareto_terms[0],
               r.pareto_terms[1], r.pareto.size(), r.pareto_removed.size());
    std::string head;
    for (const auto& v : r.design)
      if (v.varied) head += fmt::format("{:>10} ", v.name);
    fmt::print("  {}{:>12} {:>12}  sub-problem\n", head, r.pareto_terms[0], r.pareto_terms[1]);
    for (const auto& p : r.pareto) {
      std::string row;
      for (std::size_t i = 0; i < r.design.size(); ++i)
        if (r.design[i].varied) row += fmt::format("{:>10.4g} ", p.design[i]);
      fmt::print("  {}{:>12.5g} {:>12.5g}  {}\n", row, p.first, p.second, p.subproblem);
    }
  }
  if (!r.message.empty()) fmt::print("{}\n", r.message);
}

}  // namespace

void register_optimize(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "optimize", "find the seat-pan angle minimising the weighted STHT + disc-pressure objective");
  const auto c = add_job_options(*cmd, {app::Group::model, app::Group::seat, app::Group::range,
                                        app::Group::weights, app::Group::excitation, app::Group::vibration,
                                        app::Group::search, app::Group::design, app::Group::angle});
  auto csv = std::make_shared<bool>(false);
  cmd->add_flag("--csv", *csv,
                "print CSV: the evaluated designs (with --pareto: the Pareto front) instead of the summary")
      ->excludes("--json");
  cmd->callback([c, csv] {
    const auto& s = c->spec;
    // --angle is the fixed pan angle of a design search that does not vary it; anywhere else it would be
    // ignored.
    if (c->options->given("angle_deg")) {
      const auto names = app::varied_names(s);
      if (names.empty() || std::find(names.begin(), names.end(), "angle") != names.end())
        throw std::invalid_argument(
            "--angle is the fixed pan angle of --vary without angle; the search's range is --range (or "
            "--bounds "
            "angle=LO:HI)");
    }
    const auto r = app::run_job(s, [meter = app::ProgressMeter()](const app::Progress& p) {
      // maxeval is a budget the optimiser usually stops short of: the ETA is an upper bound.
      progress_line(meter.line({p.evaluations, p.max_evaluations, true, "evaluations", p.best_angle_deg,
                                p.best_objective, p.phase}));
    });
    progress_done();
    // The answer's warnings go to stderr in both forms, so a script reading --json sees them too.
    for (const auto& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
    if (c->json) {
      auto j = app::to_json(r);
      j["request"] = app::to_json(s);
      // The mesh the answer used; none for the 1-D models.
      j["mesh"] = s.model == app::Model::fe ? std::string(app::name(s.mesh)) : std::string();
      print_json(j);
      return;
    }
    if (!r.design.empty()) {
      if (*csv)
        print_design_csv(r);
      else
        print_design(r, s);
      return;
    }
    if (*csv) {
      fmt::print("angle_deg,objective,stht_peak,disc_pressure_max_mpa,disc_pressure_level\n");
      for (const auto& e : r.evaluations)
        fmt::print("{},{},{},{},{}\n", e.angle_deg, e.objective, e.stht_peak, e.disc_pressure_max_mpa,
                   e.disc_pressure_level);
      return;
    }
    fmt::print("optimal seat-pan angle: {:.3f} deg   ({} over {:.0f}..{:.0f} deg, weights {},{})\n",
               r.optimal_angle_deg, app::ModelEvaluator(s).name(), s.angle_min_deg, s.angle_max_deg,
               s.weight_stht, s.weight_pressure);
    fmt::print("objective J = {:.5f} = {:.5f} (STHT) + {:.5f} (disc pressure)", r.objective, r.stht_term,
               r.pressure_term);
    if (app::comfort_weighted(s))
      fmt::print(
          " + {:.5f} (head a_w) + {:.5f} (head VDV)\nunder {}: head a_w {:.4f} m/s^2, VDV {:.4f} m/s^1.75",
          r.head_aw_term, r.head_vdv_term, s.vibration.form, r.head_aw_ms2, r.head_vdv_ms175);
    fmt::print("\n");
    fmt::print("STHT peak {:.4f} at {:.3f} Hz; max disc pressure ({}) {:.4f} MPa at {}\n", r.stht_peak,
               r.stht_peak_frequency_hz, r.disc_selection, r.disc_pressure_max_mpa, r.disc_pressure_level);
    for (const auto& b : r.flat_bands)
      fmt::print("flat band {:>4}: J within {} of its minimum over [{:.2f}, {:.2f}] deg{}\n", b.label,
                 b.label, b.lo_deg, b.hi_deg,
                 b.located ? "" : " (edges not located to xtol, see the warnings)");
    if (r.on_bound) fmt::print("the optimum lies on a bound of the range\n");
    fmt::print("{} evaluations, NLopt {}, {:.2f} s\n{:>10} {:>10} {:>12} {:>14}\n", r.evaluations.size(),
               r.nlopt_result, r.elapsed_s, "angle", "J", "STHT peak", "P max [MPa]");
    for (const auto& e : r.evaluations)
      fmt::print("{:>10.3f} {:>10.5f} {:>12.4f} {:>14.4f}\n", e.angle_deg, e.objective, e.stht_peak,
                 e.disc_pressure_max_mpa);
    if (!r.message.empty()) fmt::print("{}\n", r.message);
  });
}

}  // namespace seatpan::cli
