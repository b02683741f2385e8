// `seatpan report --out DIR`: the paper's Figs. 4-6 recomputed by this model, as CSV data, gnuplot
// scripts and PNG images, mode-shape .vtu files for ParaView, and a summary (Markdown + JSON).
#include <fmt/core.h>
#include <fmt/os.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "commands.hpp"
#include "common.hpp"
#include "external_program.hpp"
#include "interrupt_flag.hpp"
#include "seatpan/app/job.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/progress_meter.hpp"
#include "seatpan/app/report.hpp"
#include "seatpan/app/schema.hpp"
#include "seatpan/fe/io/vtu_writer.hpp"
#include "seatpan/optimizer/sweep.hpp"
#include "staging_dir.hpp"

namespace seatpan::cli {

namespace {

namespace fs = std::filesystem;

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  if (!f) throw std::runtime_error("cannot write " + p.string());
  f << text;
}

// gnuplot (Debian gnuplot-nox) draws the figures. It runs with an argument vector in the report directory,
// never through a shell, so the directory's name is never parsed as a command.
fs::path find_gnuplot() {
  if (auto p = find_program("gnuplot")) return *p;
  throw std::runtime_error(
      "gnuplot not found on PATH: `seatpan report` draws its figures with gnuplot (Debian package "
      "gnuplot-nox); install it, or use `seatpan sweep --json` / `seatpan stht --csv` for the data alone");
}

// Empty when the image was drawn, else why not.
std::string run_gnuplot(const fs::path& gnuplot, const fs::path& dir, const std::string& script) {
  const auto run = run_program(gnuplot, {script}, dir);
  if (run.exit_code == 0) return {};
  return fmt::format("gnuplot {} failed (exit {}): {}", script, run.exit_code,
                     run.output.empty() ? std::string("no output") : run.output);
}

// A metric a model does not have (NaN) is never the minimum.
double or_inf(double v) { return std::isnan(v) ? INFINITY : v; }

}  // namespace

void register_report(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("report", "the paper's Figs. 4-6 as images, mode shapes as .vtu, and a summary");
  const auto c = add_job_options(*cmd, {app::Group::model, app::Group::seat});
  auto out = std::make_shared<std::string>();
  auto step = std::make_shared<double>(2.0);
  auto vtu_modes = std::make_shared<int>(4);
  cmd->add_option("--out", *out, "output directory")->required();
  cmd->add_option("--step", *step, "angle step of the 0-40 deg study")->capture_default_str();
  cmd->add_option("--vtu-modes", *vtu_modes, "mode shapes written as .vtu")
      ->capture_default_str()
      ->check(CLI::Range(0, 20));
  cmd->callback([c, out, step, vtu_modes] {
    const auto& spec = c->spec;
    app::validate(spec);
    const fs::path gnuplot = find_gnuplot();  // before minutes of work, not after
    // Everything goes into a staging directory that becomes --out only when complete: Ctrl-C, a failure
    // or a crash never leave a half-written report under the name the user asked for.
    StagingDir staging(*out, "--out", "summary.json");
    const fs::path& dir = staging.path();
    const InterruptFlag interrupt;

    // One progress line over the whole report: Fig. 4, each angle of the study, the mode shapes.
    const auto grid_size = static_cast<int>(optimizer::sweep_grid(0.0, 40.0, *step).size());
    const app::ProgressMeter meter;
    app::ProgressState state{0, 1 + grid_size + (*vtu_modes > 0 ? 1 : 0), false, "steps", {}, {}, ""};
    const auto show = [&](int done, const std::string& phase) {
      state.done = done;
      state.phase = "report: " + phase;
      progress_line(meter.line(state));
    };

    // The paper's case (the job's defaults) with this command's model options: app::run_report, which
    // stops at the next evaluation when Ctrl-C raises the flag.
    show(0, "STHT at 0 deg");
    const auto data = [&] {
      try {
        return app::run_report(
            spec, *step, *vtu_modes,
            [&](const app::Progress& p) {
              if (p.phase == "stht") {
                show(0, "STHT at 0 deg");
              } else if (p.phase == "modes") {
                state.best_angle_deg.reset();
                state.best_objective.reset();
                show(1 + grid_size, "mode shapes");
              } else {
                state.best_angle_deg = p.best_angle_deg;
                state.best_objective = p.best_objective;
                show(1 + p.evaluations, "angle study");
              }
            },
            &InterruptFlag::flag());
      } catch (const app::JobCancelled& e) {
        interrupt.check(("in the report's analyses (" + std::string(e.what()) + ")").c_str());
        throw;
      }
    }();
    const auto& model0 = data.model;
    const auto& r0 = data.stht;
    const auto& sweep = data.angles;

    // Fig. 4: STHT vs frequency at 0 deg.
    {
      auto f = fmt::output_file((dir / "fig4_stht_0deg.csv").string());
      f.print("frequency_hz,stht,phase_deg\n");
      for (std::size_t i = 0; i < r0.frequency_hz.size(); ++i)
        f.print("{:.6g},{:.6g},{:.6g}\n", r0.frequency_hz[i], r0.stht[i], r0.phase_deg[i]);
    }
    interrupt.check("after Fig. 4");

    // Figs. 5 and 6: STHT peak and maximum disc pressure vs seat-pan angle.
    {
      auto f = fmt::output_file((dir / "fig5_6_angle_study.csv").string());
      f.print("angle_deg,stht_peak,disc_pressure_max_mpa,objective\n");
      for (const auto& row : sweep.rows)
        f.print("{:.4f},{:.6g},{:.6g},{:.6g}\n", row.angle_deg, row.stht_peak, row.disc_pressure_max_mpa,
                row.objective);
    }
    interrupt.check("after the angle study");

    // Mode shapes at 0 deg (prestressed by gravity), one .vtu per mode.
    std::vector<std::string> vtus;
    if (*vtu_modes > 0) {
      const auto& pre = data.prestress;
      const auto& modal = data.modes;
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
      interrupt.check("after the mode shapes");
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
    // Fig. 6 only for a model with discs (the lumped models have none: gnuplot would find no points).
    const bool has_discs = std::any_of(sweep.rows.begin(), sweep.rows.end(),
                                       [](const auto& row) { return std::isfinite(row.disc_pressure_max_mpa); });
    std::vector<std::string> scripts{"fig4.gp", "fig5.gp"};
    std::string pngs = "fig4_stht_0deg.png, fig5_stht_peak_vs_angle.png";
    if (has_discs) {
      scripts.push_back("fig6.gp");
      pngs += ", fig6_disc_pressure_vs_angle.png";
      write_file(dir / "fig6.gp",
                 "set terminal pngcairo size 900,600\nset output 'fig6_disc_pressure_vs_angle.png'\n"
                 "set datafile separator ','\nset title 'Maximum nucleus pressure vs seat-pan angle'\n"
                 "set xlabel 'Seat-pan angle [deg]'\nset ylabel 'Pressure [MPa]'\nset grid\n"
                 "plot 'fig5_6_angle_study.csv' skip 1 using 1:3 with linespoints lw 2 title 'seatpan'\n");
    } else {
      pngs += " (no Fig. 6: the model has no discs)";
    }
    std::string image_error;
    for (const auto& script : scripts)
      if (image_error.empty()) image_error = run_gnuplot(gnuplot, dir, script);
    interrupt.check("while drawing the figures");  // gnuplot got the signal too
    const bool images = image_error.empty();

    // Summary: where our minimum and knee fall, next to the paper's.
    std::size_t s_min = 0, p_min = 0;
    for (std::size_t i = 0; i < sweep.rows.size(); ++i) {
      if (or_inf(sweep.rows[i].stht_peak) < or_inf(sweep.rows[s_min].stht_peak)) s_min = i;
      if (or_inf(sweep.rows[i].disc_pressure_max_mpa) < or_inf(sweep.rows[p_min].disc_pressure_max_mpa))
        p_min = i;
    }
    const auto& best = sweep.rows.at(sweep.best);
    nlohmann::json summary{
        {"model", model0.description},
        {"stht_0deg", {{"peak", r0.stht_peak}, {"frequency_hz", r0.stht_peak_frequency_hz}}},
        {"stht_peak_min_angle_deg", sweep.rows[s_min].angle_deg},
        {"disc_pressure_min_angle_deg", sweep.rows[p_min].angle_deg},
        {"equal_weights_best_angle_deg", best.angle_deg},
        {"flat_band_deg", app::flat_bands_json(sweep.flat_bands)},
        {"paper", {{"stht_min_deg", 14.8}, {"pressure_knee_deg", 18.7}, {"optimum_range_deg", {15, 19}}}},
        {"images", images},
        {"images_error", image_error},
        {"mode_shapes", vtus}};
    write_file(dir / "summary.json", summary.dump(2) + "\n");
    write_file(dir / "summary.md",
               fmt::format("# seatpan report\n\nModel: {}\n\n| quantity | seatpan | paper |\n|---|---|---|\n"
                           "| STHT peak at 0 deg | {:.3f} at {:.2f} Hz | (Fig. 4) |\n"
                           "| angle of minimum peak STHT | {:.1f} deg | 14.8 deg |\n"
                           "| angle of minimum disc pressure | {:.1f} deg | knee at 18.7 deg, flat above |\n"
                           "| equal-weight optimum (grid {:.1f} deg) | {:.1f} deg | 15-19 deg |\n\n"
                           "Images: {}. Data: fig4_stht_0deg.csv, fig5_6_angle_study.csv. Mode shapes: {}.\n",
                           model0.description, r0.stht_peak, r0.stht_peak_frequency_hz,
                           sweep.rows[s_min].angle_deg, sweep.rows[p_min].angle_deg, *step,
                           best.angle_deg, images ? pngs : "NOT produced (" + image_error + ")",
                           vtus.empty() ? std::string("none") : fmt::format("{} .vtu files", vtus.size())));
    interrupt.check("before the report was complete");
    staging.commit();
    const std::string where = staging.target().string();
    // The data and the summary are kept (they took the time), but a report without its figures is a failure.
    if (!images) throw std::runtime_error("report in " + where + " has no figures: " + image_error);
    if (c->json) {
      summary["out"] = where;
      print_json(summary);
    } else {
      fmt::print("report written to {} ({} mode shapes)\n", where, vtus.size());
    }
  });
}

}  // namespace seatpan::cli
