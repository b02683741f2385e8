// `seatpan comfort`: the ISO 2631-1 figures of one design (one angle) under one vibration, from the same
// FE frequency response as `seatpan stht` (the seat-to-head transfer's modulus and phase).
#include <fmt/core.h>

#include <cmath>

#include "commands.hpp"
#include "common.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/schema.hpp"
#include "seatpan/app/vibration.hpp"
#include "seatpan/comfort/comfort_json.hpp"
#include "seatpan/optimizer/disc_selection.hpp"

namespace seatpan::cli {

namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// One CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string(); }

void print_point(const char* name, const comfort::PointMetrics& p) {
  fmt::print("{:>6} {:>12.4f} {:>10.4f} {:>7.2f} {:>10.4f} {:>14.4f}  {}\n", name, p.a_w_ms2, p.peak_ms2,
             p.crest_factor, p.mtvv_ms2, p.vdv_ms175, p.basic_method_sufficient ? "yes" : "no");
}

}  // namespace

void register_comfort(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "comfort",
      "ISO 2631-1 comfort of one design: a_w at seat and head, crest factor, MTVV, VDV, SEAT, label");
  const auto c = add_job_options(*cmd, {app::Group::model, app::Group::seat, app::Group::angle,
                                        app::Group::excitation, app::Group::vibration});
  auto csv = std::make_shared<bool>(false);
  cmd->add_flag("--csv", *csv, "print one CSV row of the headline figures (with its header)")
      ->excludes("--json");
  cmd->callback([c, csv] {
    const auto& spec = c->spec;
    app::validate(spec);  // the excitation's file is read and refused here (FILE:LINE), exit code 2
    const auto vibration = app::comfort_excitation(spec);
    progress_line(fmt::format("seatpan comfort: FE frequency response at {:g} deg ...", spec.angle_deg));
    const auto model = app::build_model(spec);
    const auto r = spine::evaluate(model, app::evaluation_options(spec.excitation));
    progress_line(fmt::format("seatpan comfort: ISO 2631-1 figures under {} ...", spec.vibration.form));
    const auto m = app::assess_comfort(r, vibration);
    progress_done();
    // The disc term as the objective reads it (the lumbar discs; none for a lumped model).
    const auto disc = optimizer::DiscSelection{spec.disc}.worst(app::to_metrics(r));
    const double disc_mpa = disc ? disc->max_mpa : std::nan("");
    const std::string disc_level = disc ? disc->level : std::string();
    if (c->json) {
      auto j = comfort::comfort_json(m);
      j["angle_deg"] = spec.angle_deg;
      j["model"] = app::name(spec.model);
      j["mesh"] = spec.model == app::Model::fe ? std::string(app::name(spec.mesh)) : std::string();
      j["stht_peak"] = {{"stht", r.stht_peak}, {"frequency_hz", r.stht_peak_frequency_hz}};
      j["disc_pressure_max_mpa"] = number(disc_mpa);
      j["disc_pressure_level"] = disc_level;
      j["disc_selection"] = spec.disc;
      j["elapsed_s"] = r.elapsed_s;
      print_json(j);
      return;
    }
    if (*csv) {
      fmt::print(
          "angle_deg,excitation,a_w_seat_ms2,a_w_head_ms2,crest_factor,mtvv_head_ms2,vdv_head_ms175,"
          "seat_percent,comfort_label,a_w_floor_ms2,comfort_label_head,stht_peak,stht_peak_frequency_hz,"
          "disc_pressure_max_mpa,disc_pressure_level\n");
      fmt::print("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_number(spec.angle_deg),
                 csv_field(spec.vibration.form), csv_number(m.seat.a_w_ms2), csv_number(m.head.a_w_ms2),
                 csv_number(m.head.crest_factor), csv_number(m.head.mtvv_ms2), csv_number(m.head.vdv_ms175),
                 csv_number(m.seat_percent), csv_field(m.comfort_label), csv_number(m.floor.a_w_ms2),
                 csv_field(m.comfort_label_head), csv_number(r.stht_peak),
                 csv_number(r.stht_peak_frequency_hz), csv_number(disc_mpa), disc_level);
      return;
    }
    fmt::print("{} at {:.1f} deg under {}\n", model.description, spec.angle_deg, m.excitation);
    fmt::print("STHT peak {:.4f} at {:.3f} Hz", r.stht_peak, r.stht_peak_frequency_hz);
    if (disc)
      fmt::print("; max disc pressure ({}) {:.4f} MPa at {}\n", spec.disc, disc_mpa, disc_level);
    else
      fmt::print("; disc pressure not modelled by {}\n", app::name(spec.model));
    fmt::print("ISO 2631-1 (Wk, vertical) over {:g}-{:g} Hz, {:g} s{}\n", m.band_min_hz, m.band_max_hz,
               m.duration_s,
               spec.vibration.form.starts_with("time") ? " (the record)" : fmt::format(" (seed {})", m.seed));
    fmt::print("{:>6} {:>12} {:>10} {:>7} {:>10} {:>14}  {}\n", "point", "a_w [m/s2]", "peak", "crest",
               "MTVV", "VDV [m/s1.75]", "basic method enough");
    print_point("floor", m.floor);
    print_point("seat", m.seat);
    print_point("head", m.head);
    fmt::print("SEAT {:.1f} % (seat/floor), head/seat {:.1f} %\n", m.seat_percent, m.head_percent);
    fmt::print("comfort (Annex C, at the seat surface): {}\n", m.comfort_label);
    fmt::print("the same scale at the head:             {}\n", m.comfort_label_head);
    fmt::print("{:.2f} s\n", r.elapsed_s);
  });
}

}  // namespace seatpan::cli
