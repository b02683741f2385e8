#include <fmt/core.h>

#include "commands.hpp"
#include "common.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/progress_meter.hpp"
#include "seatpan/app/schema.hpp"

namespace seatpan::cli {

void register_optimize(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "optimize", "find the seat-pan angle minimising the weighted STHT + disc-pressure objective");
  const auto c = add_job_options(*cmd, {app::Group::model, app::Group::seat, app::Group::range,
                                        app::Group::weights, app::Group::excitation, app::Group::search});
  cmd->callback([c] {
    const auto& s = c->spec;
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
    fmt::print("optimal seat-pan angle: {:.3f} deg   ({} over {:.0f}..{:.0f} deg, weights {},{})\n",
               r.optimal_angle_deg, app::ModelEvaluator(s).name(), s.angle_min_deg, s.angle_max_deg,
               s.weight_stht, s.weight_pressure);
    fmt::print("objective J = {:.5f} = {:.5f} (STHT) + {:.5f} (disc pressure)\n", r.objective, r.stht_term,
               r.pressure_term);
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
