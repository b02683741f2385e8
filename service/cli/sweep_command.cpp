#include <fmt/core.h>

#include <cmath>

#include "commands.hpp"
#include "common.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/progress_meter.hpp"
#include "seatpan/app/schema.hpp"

namespace seatpan::cli {

namespace {
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
}  // namespace

void register_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "evaluate a grid of seat-pan angles (STHT peak, disc pressure, J)");
  const auto c = add_job_options(
      *cmd, {app::Group::model, app::Group::seat, app::Group::weights, app::Group::excitation});
  struct Grid {
    double from_deg = 0.0, to_deg = 0.0, step_deg = 0.0;
  };
  auto grid = std::make_shared<Grid>();
  cmd->add_option("--from", grid->from_deg, "first angle, deg")->required();
  cmd->add_option("--to", grid->to_deg, "last angle, deg")->required();
  cmd->add_option("--step", grid->step_deg, "angle step, deg")->required();
  cmd->callback([c, grid] {
    auto spec = c->spec;
    spec.angle_min_deg = grid->from_deg;
    spec.angle_max_deg = grid->to_deg;
    const auto r = app::run_sweep(spec, grid->step_deg, [meter = app::ProgressMeter()](const app::Progress& p) {
      progress_line(meter.line(
          {p.evaluations, p.max_evaluations, false, "angles", p.best_angle_deg, p.best_objective, "sweep"}));
    });
    progress_done();
    if (c->json) {
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& row : r.rows)
        rows.push_back({{"angle_deg", row.angle_deg},
                        {"stht_peak", number(row.stht_peak)},
                        {"disc_pressure_max_mpa", number(row.disc_pressure_max_mpa)},
                        {"disc_pressure_level", row.disc_pressure_level},
                        {"objective", row.objective}});
      print_json({{"model", app::name(spec.model)},
                  {"mesh", app::name(spec.mesh)},
                  {"weights", {spec.weight_stht, spec.weight_pressure}},
                  {"disc", spec.disc},
                  {"rows", rows},
                  {"best_angle_deg", r.rows.at(r.best).angle_deg},
                  {"flat_band_deg", app::flat_bands_json(r.flat_bands)},
                  {"warnings", r.warnings},
                  {"elapsed_s", r.elapsed_s}});
      return;
    }
    fmt::print("{:>10} {:>12} {:>14} {:>10}\n", "angle", "STHT peak", "P max [MPa]", "J");
    for (const auto& row : r.rows)
      fmt::print("{:>10.2f} {:>12.4f} {:>14.4f} {:>10.4f}\n", row.angle_deg, row.stht_peak,
                 row.disc_pressure_max_mpa, row.objective);
    fmt::print("best: {:.2f} deg; {} evaluations, {:.1f} s\n", r.rows.at(r.best).angle_deg,
               r.evaluation_count, r.elapsed_s);
    for (const auto& b : r.flat_bands)
      fmt::print(
          "flat band {:>4}: J within {} of its minimum over [{:.2f}, {:.2f}] deg (edges to one step)\n",
          b.label, b.label, b.lo_deg, b.hi_deg);
    for (const auto& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
  });
}

}  // namespace seatpan::cli
