#include <fmt/core.h>

#include "commands.hpp"
#include "common.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/schema.hpp"

namespace seatpan::cli {

void register_pressure(CLI::App& app) {
  auto* cmd = app.add_subcommand("pressure", "nucleus pulposus pressure per disc: static, dynamic, maximum");
  const auto c =
      add_job_options(*cmd, {app::Group::model, app::Group::seat, app::Group::angle, app::Group::excitation});
  cmd->callback([c] {
    const auto& spec = c->spec;
    app::validate(spec);
    if (spec.model != app::Model::fe)
      throw std::invalid_argument(
          fmt::format("option '--model': {} is a lumped model and has no discs", app::name(spec.model)));
    const auto model = app::build_model(spec);
    const auto r = spine::evaluate(model, app::evaluation_options(spec.excitation));
    if (c->json) {
      nlohmann::json discs = nlohmann::json::array();
      for (const auto& d : r.discs)
        discs.push_back({{"level", d.level},
                         {"static_mpa", d.static_mpa},
                         {"dynamic_mpa", d.dynamic_mpa},
                         {"max_mpa", d.max_mpa}});
      print_json({{"angle_deg", spec.angle_deg}, {"mesh", app::name(spec.mesh)}, {"discs", discs}});
      return;
    }
    fmt::print("{} at {:.1f} deg\n{:>8} {:>12} {:>12} {:>12}\n", model.description, spec.angle_deg, "disc",
               "static MPa", "dynamic MPa", "max MPa");
    for (const auto& d : r.discs)
      fmt::print("{:>8} {:>12.4f} {:>12.4f} {:>12.4f}\n", d.level, d.static_mpa, d.dynamic_mpa, d.max_mpa);
  });
}

}  // namespace seatpan::cli
