#include <fmt/core.h>

#include "commands.hpp"
#include "common.hpp"
#include "seatpan/app/job_json.hpp"

namespace seatpan::cli {

void register_optimize(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "optimize", "find the seat-pan angle minimising the weighted STHT + disc-pressure objective");
  auto o = std::make_shared<ModelOptions>();
  auto spec = std::make_shared<app::JobSpec>();
  auto range = std::make_shared<std::vector<double>>(std::vector<double>{0.0, 40.0});
  auto weights = std::make_shared<std::vector<double>>(std::vector<double>{1.0, 1.0});
  add_model_options(*cmd, *o, false);
  cmd->add_option("--range", *range, "angle range LO,HI in degrees")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
  cmd->add_option("--weights", *weights, "objective weights WS,WP (STHT, disc pressure)")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
  cmd->add_option(
         "--disc", spec->disc,
         "discs of the pressure term: lumbar (L1-L2..L5-S1) | all | a region | a level such as L4-L5")
      ->capture_default_str();
  cmd->add_option("--algorithm", spec->algorithm, "default (GN_DIRECT_L then LN_BOBYQA) or an NLopt name")
      ->capture_default_str();
  cmd->add_option("--xtol", spec->xtol_deg, "angle tolerance, degrees")->capture_default_str();
  cmd->add_option("--maxeval", spec->maxeval, "maximum number of model evaluations")->capture_default_str();
  cmd->add_option("--fmin", spec->excitation.fmin_hz, "lowest frequency, Hz")->capture_default_str();
  cmd->add_option("--fmax", spec->excitation.fmax_hz, "highest frequency, Hz")->capture_default_str();
  cmd->add_option("--points", spec->excitation.points, "minimum number of frequencies")
      ->capture_default_str();
  cmd->add_option("--rms-g", spec->excitation.rms_g, "RMS seat acceleration, g")->capture_default_str();
  cmd->callback([o, spec, range, weights] {
    auto s = *spec;
    const auto base = to_spec(*o);
    s.model = base.model;
    s.mesh = base.mesh;
    s.occupant = base.occupant;
    s.body_mass_kg = base.body_mass_kg;
    s.stature_m = base.stature_m;
    s.seat_contact = base.seat_contact;
    s.calibration = base.calibration;
    s.angle_min_deg = (*range)[0];
    s.angle_max_deg = (*range)[1];
    s.weight_stht = (*weights)[0];
    s.weight_pressure = (*weights)[1];
    const auto r = app::run_job(s, [](const app::Progress& p) {
      progress_line(fmt::format("optimize [{}]: {}/{} evaluations, best {:.3f} deg (J = {:.4f})", p.phase,
                                p.evaluations, p.max_evaluations, p.best_angle_deg, p.best_objective));
    });
    progress_done();
    // The answer's warnings go to stderr in both forms, so a script reading --json sees them too.
    for (const auto& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
    if (o->json) {
      auto j = app::to_json(r);
      j["request"] = app::to_json(s);
      j["mesh"] = s.model == "fe" ? s.mesh : "";  // the mesh the answer used (design.md); none for 1-D models
      print_json(j);
      return;
    }
    fmt::print("optimal seat-pan angle: {:.3f} deg   ({} over {:.0f}..{:.0f} deg, weights {},{})\n",
               r.optimal_angle_deg, s.model == "fe" ? "fe/" + s.mesh + "/" + s.occupant : s.model,
               s.angle_min_deg, s.angle_max_deg, s.weight_stht, s.weight_pressure);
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
