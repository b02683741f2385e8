#include <fmt/core.h>

#include <cmath>

#include "commands.hpp"
#include "common.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/optimizer/sweep.hpp"

namespace seatpan::cli {

namespace {
nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}
}  // namespace

void register_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "evaluate a grid of seat-pan angles (STHT peak, disc pressure, J)");
  auto o = std::make_shared<ModelOptions>();
  auto opt = std::make_shared<optimizer::SweepOptions>();
  auto weights = std::make_shared<std::vector<double>>(std::vector<double>{1.0, 1.0});
  auto e = std::make_shared<app::Excitation>();
  auto disc = std::make_shared<std::string>("lumbar");
  add_model_options(*cmd, *o, false);
  cmd->add_option("--from", opt->from_deg, "first angle, deg")->required();
  cmd->add_option("--to", opt->to_deg, "last angle, deg")->required();
  cmd->add_option("--step", opt->step_deg, "angle step, deg")->required();
  cmd->add_option("--weights", *weights, "objective weights WS,WP")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
  cmd->add_option("--disc", *disc,
                  "discs of the pressure term: lumbar | all | a region | a level such as L4-L5")
      ->capture_default_str();
  cmd->add_option("--fmin", e->fmin_hz, "lowest frequency, Hz")->capture_default_str();
  cmd->add_option("--fmax", e->fmax_hz, "highest frequency, Hz")->capture_default_str();
  cmd->add_option("--points", e->points, "minimum number of frequencies")->capture_default_str();
  cmd->callback([o, opt, weights, e, disc] {
    auto spec = to_spec(*o);
    spec.excitation = *e;
    spec.weight_stht = (*weights)[0];
    spec.weight_pressure = (*weights)[1];
    spec.angle_min_deg = opt->from_deg;
    spec.angle_max_deg = opt->to_deg;
    spec.disc = *disc;
    app::validate(spec);
    app::ModelEvaluator evaluator(spec);
    optimizer::Objective objective(optimizer::Weights{spec.weight_stht, spec.weight_pressure},
                                   optimizer::DiscSelection{spec.disc});
    auto options = *opt;
    options.progress = [](const optimizer::Progress& p) {
      progress_line(fmt::format("sweep: {}/{} angles, best {:.2f} deg (J = {:.4f})", p.evaluations, p.budget,
                                p.best_angle_deg(), p.best_objective));
    };
    const auto r = optimizer::sweep(evaluator, objective, options);
    progress_done();
    nlohmann::json bands = nlohmann::json::object();
    for (const auto& b : r.bands) bands[fmt::format("{:g}%", 100.0 * b.rtol)] = {b.lo.front(), b.hi.front()};
    if (o->json) {
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& row : r.rows)
        rows.push_back({{"angle_deg", row.angle_deg()},
                        {"stht_peak", optional_number(row.stht_peak)},
                        {"disc_pressure_max_mpa", optional_number(row.disc_pressure_max_mpa)},
                        {"disc_pressure_level", row.disc_pressure_level},
                        {"objective", row.objective}});
      print_json({{"model", o->model},
                  {"mesh", o->mesh},
                  {"weights", *weights},
                  {"disc", spec.disc},
                  {"rows", rows},
                  {"best_angle_deg", r.rows.at(r.best).angle_deg()},
                  {"flat_band_deg", bands},
                  {"warnings", r.warnings},
                  {"elapsed_s", r.elapsed_s}});
      return;
    }
    fmt::print("{:>10} {:>12} {:>14} {:>10}\n", "angle", "STHT peak", "P max [MPa]", "J");
    for (const auto& row : r.rows)
      fmt::print("{:>10.2f} {:>12.4f} {:>14.4f} {:>10.4f}\n", row.angle_deg(), row.stht_peak.value_or(NAN),
                 row.disc_pressure_max_mpa.value_or(NAN), row.objective);
    fmt::print("best: {:.2f} deg; {} evaluations, {:.1f} s\n", r.rows.at(r.best).angle_deg(),
               r.evaluation_count, r.elapsed_s);
    for (const auto& b : r.bands)
      fmt::print(
          "flat band {:>4}: J within {:g} % of its minimum over [{:.2f}, {:.2f}] deg (edges to one step)\n",
          fmt::format("{:g}%", 100.0 * b.rtol), 100.0 * b.rtol, b.lo.front(), b.hi.front());
    for (const auto& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
  });
}

}  // namespace seatpan::cli
