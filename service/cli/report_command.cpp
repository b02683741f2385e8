// `seatpan report --out DIR`: the paper's Figs. 4-6 recomputed by this model, as CSV data, gnuplot
// scripts and PNG images, mode-shape .vtu files for ParaView, and a summary (Markdown + JSON).
#include <fmt/core.h>
#include <fmt/os.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "commands.hpp"
#include "common.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/fe/analysis/modal_analysis.hpp"
#include "seatpan/fe/analysis/static_analysis.hpp"
#include "seatpan/fe/io/vtu_writer.hpp"
#include "seatpan/optimizer/sweep.hpp"

namespace seatpan::cli {

namespace {

namespace fs = std::filesystem;

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  if (!f) throw std::runtime_error("cannot write " + p.string());
  f << text;
}

// gnuplot is an established plotting tool (Debian gnuplot-nox); without it the CSV and scripts are still
// written and the summary says the images are missing.
bool run_gnuplot(const fs::path& dir, const std::string& script) {
  const auto cmd = fmt::format("cd '{}' && gnuplot '{}' >/dev/null 2>&1", dir.string(), script);
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

void register_report(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("report", "the paper's Figs. 4-6 as images, mode shapes as .vtu, and a summary");
  auto o = std::make_shared<ModelOptions>();
  auto out = std::make_shared<std::string>();
  auto step = std::make_shared<double>(2.0);
  auto vtu_modes = std::make_shared<int>(4);
  add_model_options(*cmd, *o, false);
  cmd->add_option("--out", *out, "output directory")->required();
  cmd->add_option("--step", *step, "angle step of the 0-40 deg study")->capture_default_str();
  cmd->add_option("--vtu-modes", *vtu_modes, "mode shapes written as .vtu")
      ->capture_default_str()
      ->check(CLI::Range(0, 20));
  cmd->callback([o, out, step, vtu_modes] {
    auto spec = to_spec(*o);
    app::validate(spec);
    const fs::path dir(*out);
    fs::create_directories(dir);

    // Fig. 4: STHT vs frequency at 0 deg.
    progress_line("report: STHT at 0 deg");
    const auto model0 = app::build_model(spec, 0.0);
    const auto r0 = spine::evaluate(model0, app::evaluation_options(spec.excitation));
    {
      auto f = fmt::output_file((dir / "fig4_stht_0deg.csv").string());
      f.print("frequency_hz,stht,phase_deg\n");
      for (std::size_t i = 0; i < r0.frequency_hz.size(); ++i)
        f.print("{:.6g},{:.6g},{:.6g}\n", r0.frequency_hz[i], r0.stht[i], r0.phase_deg[i]);
    }

    // Figs. 5 and 6: STHT peak and maximum disc pressure vs seat-pan angle.
    app::ModelEvaluator evaluator(spec);
    optimizer::Objective objective(optimizer::Weights{1.0, 1.0});
    optimizer::SweepOptions sw;
    sw.from_deg = 0.0;
    sw.to_deg = 40.0;
    sw.step_deg = *step;
    sw.progress = [](const optimizer::Progress& p) {
      progress_line(fmt::format("report: angle study {}/{}", p.evaluations, p.budget));
    };
    const auto sweep = optimizer::sweep(evaluator, objective, sw);
    {
      auto f = fmt::output_file((dir / "fig5_6_angle_study.csv").string());
      f.print("angle_deg,stht_peak,disc_pressure_max_mpa,objective\n");
      for (const auto& row : sweep.rows)
        f.print("{:.4f},{:.6g},{:.6g},{:.6g}\n", row.angle_deg(), row.stht_peak.value_or(NAN),
                row.disc_pressure_max_mpa.value_or(NAN), row.objective);
    }

    // Mode shapes at 0 deg (prestressed by gravity), one .vtu per mode.
    std::vector<std::string> vtus;
    if (*vtu_modes > 0) {
      progress_line("report: mode shapes");
      const auto pre = fe::static_analysis(model0.model);
      const auto modal = fe::ModalAnalysis(model0.model).solve(fe::ModalOptions{.count = *vtu_modes}, &pre);
      for (int m = 0; m < modal.shapes.cols(); ++m) {
        fe::io::VtuFields fields;
        std::vector<double> shape(modal.shapes.col(m).data(),
                                  modal.shapes.col(m).data() + modal.shapes.rows());
        fields.point.push_back(fe::io::Field::vectors("mode_shape", shape));
        fields.point.push_back(fe::io::Field::vectors(
            "static_displacement",
            std::vector<double>(pre.displacement.data(), pre.displacement.data() + pre.displacement.size())));
        const auto name = fmt::format("mode{:02d}_{:.3f}Hz.vtu", m + 1, modal.frequencies_hz[m]);
        fe::io::write_vtu(dir / name, model0.model.mesh, fields);
        vtus.push_back(name);
      }
    }
    progress_done();

    write_file(
        dir / "fig4.gp",
        "set terminal pngcairo size 900,600\nset output 'fig4_stht_0deg.png'\nset datafile separator ','\n"
        "set title 'Seat-to-head transmissibility, seat-pan angle 0 deg'\nset xlabel 'Frequency [Hz]'\n"
        "set ylabel 'STHT [-]'\nset grid\nplot 'fig4_stht_0deg.csv' skip 1 using 1:2 with lines lw 2 "
        "title 'seatpan'\n");
    write_file(dir / "fig5.gp",
               "set terminal pngcairo size 900,600\nset output 'fig5_stht_peak_vs_angle.png'\n"
               "set datafile separator ','\nset title 'Peak STHT (0.5-20 Hz) vs seat-pan angle'\n"
               "set xlabel 'Seat-pan angle [deg]'\nset ylabel 'Peak STHT [-]'\nset grid\n"
               "plot 'fig5_6_angle_study.csv' skip 1 using 1:2 with linespoints lw 2 title 'seatpan'\n");
    write_file(dir / "fig6.gp",
               "set terminal pngcairo size 900,600\nset output 'fig6_disc_pressure_vs_angle.png'\n"
               "set datafile separator ','\nset title 'Maximum nucleus pressure vs seat-pan angle'\n"
               "set xlabel 'Seat-pan angle [deg]'\nset ylabel 'Pressure [MPa]'\nset grid\n"
               "plot 'fig5_6_angle_study.csv' skip 1 using 1:3 with linespoints lw 2 title 'seatpan'\n");
    const bool images =
        run_gnuplot(dir, "fig4.gp") && run_gnuplot(dir, "fig5.gp") && run_gnuplot(dir, "fig6.gp");

    // Summary: where our minimum and knee fall, next to the paper's.
    std::size_t s_min = 0, p_min = 0;
    for (std::size_t i = 0; i < sweep.rows.size(); ++i) {
      if (sweep.rows[i].stht_peak.value_or(INFINITY) < sweep.rows[s_min].stht_peak.value_or(INFINITY))
        s_min = i;
      if (sweep.rows[i].disc_pressure_max_mpa.value_or(INFINITY) <
          sweep.rows[p_min].disc_pressure_max_mpa.value_or(INFINITY))
        p_min = i;
    }
    const auto& best = sweep.rows.at(sweep.best);
    nlohmann::json summary{
        {"model", model0.description},
        {"stht_0deg", {{"peak", r0.stht_peak}, {"frequency_hz", r0.stht_peak_frequency_hz}}},
        {"stht_peak_min_angle_deg", sweep.rows[s_min].angle_deg()},
        {"disc_pressure_min_angle_deg", sweep.rows[p_min].angle_deg()},
        {"equal_weights_best_angle_deg", best.angle_deg()},
        {"flat_band_deg",
         {{"0.5%", {sweep.bands.at(0).lo.front(), sweep.bands.at(0).hi.front()}},
          {"2%", {sweep.bands.at(1).lo.front(), sweep.bands.at(1).hi.front()}}}},
        {"paper", {{"stht_min_deg", 14.8}, {"pressure_knee_deg", 18.7}, {"optimum_range_deg", {15, 19}}}},
        {"images", images},
        {"mode_shapes", vtus}};
    write_file(dir / "summary.json", summary.dump(2) + "\n");
    write_file(dir / "summary.md",
               fmt::format(
                   "# seatpan report\n\nModel: {}\n\n| quantity | seatpan | paper |\n|---|---|---|\n"
                   "| STHT peak at 0 deg | {:.3f} at {:.2f} Hz | (Fig. 4) |\n"
                   "| angle of minimum peak STHT | {:.1f} deg | 14.8 deg |\n"
                   "| angle of minimum disc pressure | {:.1f} deg | knee at 18.7 deg, flat above |\n"
                   "| equal-weight optimum (grid {:.1f} deg) | {:.1f} deg | 15-19 deg |\n\n"
                   "Images: {}. Data: fig4_stht_0deg.csv, fig5_6_angle_study.csv. Mode shapes: {}.\n",
                   model0.description, r0.stht_peak, r0.stht_peak_frequency_hz, sweep.rows[s_min].angle_deg(),
                   sweep.rows[p_min].angle_deg(), *step, best.angle_deg(),
                   images ? "fig4_stht_0deg.png, fig5_stht_peak_vs_angle.png, fig6_disc_pressure_vs_angle.png"
                          : "NOT produced (gnuplot missing or failed)",
                   vtus.empty() ? std::string("none") : fmt::format("{} .vtu files", vtus.size())));
    if (o->json) {
      summary["out"] = dir.string();
      print_json(summary);
    } else {
      fmt::print("report written to {} (images: {}, {} mode shapes)\n", dir.string(), images ? "yes" : "NO",
                 vtus.size());
    }
  });
}

}  // namespace seatpan::cli
