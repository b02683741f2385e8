#include <fmt/core.h>

#include "commands.hpp"
#include "common.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/schema.hpp"

namespace seatpan::cli {

void register_stht(CLI::App& app) {
  auto* cmd = app.add_subcommand("stht", "seat-to-head transmissibility for vertical seat vibration");
  const auto c =
      add_job_options(*cmd, {app::Group::model, app::Group::seat, app::Group::angle, app::Group::excitation});
  auto csv = std::make_shared<bool>(false);
  // One output format: CSV and JSON are both the whole curve, so asking for both is an error.
  cmd->add_flag("--csv", *csv, "print the curve as CSV")->excludes("--json");
  cmd->callback([c, csv] {
    const auto& spec = c->spec;
    app::validate(spec);
    const auto model = app::build_model(spec);
    const auto r = spine::evaluate(model, app::evaluation_options(spec.excitation));
    if (c->json) {
      print_json({{"angle_deg", spec.angle_deg},
                  {"model", app::name(spec.model)},
                  {"mesh", app::name(spec.mesh)},
                  {"dofs", r.dofs},
                  {"symmetric_half", r.symmetric_half},
                  {"frequency_hz", r.frequency_hz},
                  {"stht", r.stht},
                  {"phase_deg", r.phase_deg},
                  {"peak", {{"stht", r.stht_peak}, {"frequency_hz", r.stht_peak_frequency_hz}}},
                  {"apparent_mass_kg", r.apparent_mass_kg},
                  {"apparent_mass_phase_deg", r.apparent_mass_phase_deg},
                  {"apparent_mass_peak",
                   {{"kg", r.apparent_mass_peak_kg}, {"frequency_hz", r.apparent_mass_peak_frequency_hz}}},
                  {"static_mass_kg", r.static_mass_kg},
                  {"harmonic", r.harmonic_method},
                  {"superposed_modes", r.superposed_modes},
                  {"elapsed_s", r.elapsed_s}});
      return;
    }
    if (*csv) {
      fmt::print("frequency_hz,stht,phase_deg,apparent_mass_kg,apparent_mass_phase_deg\n");
      for (std::size_t i = 0; i < r.frequency_hz.size(); ++i)
        fmt::print("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", r.frequency_hz[i], r.stht[i], r.phase_deg[i],
                   r.apparent_mass_kg[i], r.apparent_mass_phase_deg[i]);
      return;
    }
    fmt::print("{} at {:.1f} deg: STHT peak {:.4f} at {:.3f} Hz ({} frequencies, {:.2f} s)\n",
               model.description, spec.angle_deg, r.stht_peak, r.stht_peak_frequency_hz,
               r.frequency_hz.size(), r.elapsed_s);
    fmt::print("apparent mass: {:.2f} kg static, peak {:.2f} kg ({:.3f} x) at {:.3f} Hz\n", r.static_mass_kg,
               r.apparent_mass_peak_kg, r.apparent_mass_peak_kg / r.static_mass_kg,
               r.apparent_mass_peak_frequency_hz);
    fmt::print("{:>10} {:>10} {:>10} {:>12} {:>12}\n", "f [Hz]", "STHT", "phase [deg]", "M_app [kg]",
               "phase [deg]");
    const std::size_t stride = std::max<std::size_t>(1, r.frequency_hz.size() / 40);
    for (std::size_t i = 0; i < r.frequency_hz.size(); i += stride)
      fmt::print("{:>10.3f} {:>10.4f} {:>10.1f} {:>12.3f} {:>12.1f}\n", r.frequency_hz[i], r.stht[i],
                 r.phase_deg[i], r.apparent_mass_kg[i], r.apparent_mass_phase_deg[i]);
    fmt::print("(every {}th frequency shown; --csv or --json for all)\n", stride);
  });
}

}  // namespace seatpan::cli
