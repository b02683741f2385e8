#include <fmt/core.h>

#include "commands.hpp"
#include "common.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/schema.hpp"

namespace seatpan::cli {

void register_modes(CLI::App& app) {
  auto* cmd = app.add_subcommand("modes", "natural frequencies of the prestressed seated model");
  const auto c = add_job_options(*cmd, {app::Group::model, app::Group::seat, app::Group::angle});
  auto count = std::make_shared<int>(10);
  auto preload = std::make_shared<std::string>("on");
  cmd->add_option("--count", *count, "number of modes")->capture_default_str()->check(CLI::Range(1, 200));
  cmd->add_option(
         "--preload", *preload,
         "on: prestressed by gravity (the evaluation's modes) | off: no geometric stiffness (what the "
         "`export --format inp` deck gives in CalculiX)")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  cmd->callback([c, count, preload] {
    const auto& spec = c->spec;
    app::validate(spec);
    const auto model = app::build_model(spec);
    std::size_t dofs = 0;
    bool half = false;
    const bool prestressed = *preload == "on";
    const auto modes = spine::modes(model, *count, &dofs, prestressed, true, &half);
    if (c->json) {
      nlohmann::json j{{"angle_deg", spec.angle_deg},
                       {"model", app::name(spec.model)},
                       {"mesh", app::name(spec.mesh)},
                       {"occupant", app::name(spec.occupant)},
                       {"dofs", dofs},
                       {"symmetric_half", half},
                       {"preload", prestressed}};
      nlohmann::json f = nlohmann::json::array(), mx = nlohmann::json::array(), mz = nlohmann::json::array();
      for (const auto& m : modes) {
        f.push_back(m.frequency_hz);
        mx.push_back(m.effective_mass_x_kg);
        mz.push_back(m.effective_mass_z_kg);
      }
      j["frequencies_hz"] = f;
      j["effective_mass_x_kg"] = mx;
      j["effective_mass_z_kg"] = mz;
      print_json(j);
      return;
    }
    fmt::print("{} at {:.1f} deg, {} free dofs solved{}, {}\n", model.description, spec.angle_deg, dofs,
               half ? " (the symmetric half)" : "",
               prestressed ? "prestressed by gravity" : "no preload (as the exported CalculiX deck)");
    fmt::print("{:>4} {:>12} {:>16} {:>16}\n", "mode", "f [Hz]", "m_eff,x [kg]", "m_eff,z [kg]");
    for (std::size_t i = 0; i < modes.size(); ++i)
      fmt::print("{:>4} {:>12.4f} {:>16.3f} {:>16.3f}\n", i + 1, modes[i].frequency_hz,
                 modes[i].effective_mass_x_kg, modes[i].effective_mass_z_kg);
  });
}

}  // namespace seatpan::cli
