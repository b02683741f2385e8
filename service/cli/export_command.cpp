#include <fmt/core.h>

#include "commands.hpp"
#include "common.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/schema.hpp"
#include "seatpan/fe/io/inp_writer.hpp"
#include "seatpan/fe/io/vtu_writer.hpp"

namespace seatpan::cli {

void register_export(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "write the model as ParaView .vtu or CalculiX .inp");
  const auto c = add_job_options(*cmd, {app::Group::model, app::Group::seat, app::Group::angle});
  auto format = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto modes = std::make_shared<int>(10);
  cmd->add_option("--format", *format, "vtu | inp")->required()->check(CLI::IsMember({"vtu", "inp"}));
  cmd->add_option("--out", *out, "output file")->required();
  cmd->add_option("--modes", *modes, "inp: number of modes of the *FREQUENCY step")
      ->capture_default_str()
      ->check(CLI::Range(1, 200));
  cmd->callback([c, format, out, modes] {
    app::validate(c->spec);
    const auto model = app::build_model(c->spec);
    if (*format == "vtu") {
      fe::io::write_vtu(*out, model.model.mesh);
    } else {
      fe::io::InpOptions options;
      options.heading = model.description;
      options.frequency_modes = *modes;
      fe::io::write_inp(*out, model.model, options);
    }
    if (c->json) {
      print_json({{"format", *format},
                  {"out", *out},
                  {"nodes", model.model.mesh.nodes.size()},
                  {"elements", model.model.mesh.element_count()},
                  {"description", model.description}});
    } else {
      fmt::print("wrote {} ({} nodes, {} elements): {}\n", *out, model.model.mesh.nodes.size(),
                 model.model.mesh.element_count(), model.description);
    }
  });
}

}  // namespace seatpan::cli
