// calibration_study: fits the FE spine's free stabilisation parameters to named data with NLopt and
// reports the fit next to data kept out of it (docs/validation.md §8).
//
// Fitted data: the first four natural frequencies of Table 5's literature column (0.43, 2.79, 5.34,
// 8.32 Hz; the seed paper's ref. [18]), m50 at 0°, rigid seat. Objective: the sum over the four modes of
// ln(f_model / f_data)², so that a 10 % miss costs the same on the 0.43 Hz and the 8.32 Hz mode.
// Parameters, each bounded by the physiological range recorded in solver/spine/data/anatomy.json
// (stabilisation.range): the muscle-equivalent fore-aft stiffness per level (thoracic, lumbar, cervical;
// 0-1.2 N/mm) and the follower-load fraction (0-2). Every other number of the model stays as published.
// Held out (never seen by the fit): the STHT principal resonance (4-6 Hz, peak about 1.3-2), the static
// L4-L5 nucleus pressure (Wilke 1999: 0.46 MPa) and the modal damping ratio (not a parameter here: it
// does not move a frequency).
//
// --data stht: the second fit, of the tissue seat (SpineModelSpec::seat_contact = tissue) to the seated
// STHT principal resonance, the ISO 5982:2001 mean of shared/reference/literature.md §1 (about 1.5 at
// about 5 Hz; status U, the shape only). Parameters: the modal damping ratio (0.30-0.50,
// solver/spine/data/damping.json) and the contact stiffness scale (0.472-1.690: Van Toen's 85.2-305 kN/m
// subjects over the 180.5 kN/m of the data file). Misfit ln(f_peak/5)² + ln(S_peak/1.5)². Held out:
// Table 5 and the L4-L5 pressure on the same tissue-seat model.
//
// A parameter set whose preloaded model is unstable (static preload or K_G buckling) is a real outcome,
// not an error: it scores a fixed penalty above any stable set, and the fit moves away from it.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <string>
#include <vector>

#include "seatpan/spine/anatomy.hpp"
#include "seatpan/spine/evaluation.hpp"
#include "seatpan/spine/spine_model.hpp"

namespace {

using seatpan::spine::AnatomyData;

constexpr std::array<double, 4> kTable5Literature{0.43, 2.79, 5.34, 8.32};  // Hz, ascending
constexpr double kUnstablePenalty = 100.0;

struct Parameter {
  const char* name;
  double lower, upper;
  double AnatomyData::*scalar = nullptr;  // either a scalar field ...
  const char* muscle_region = nullptr;    // ... or one region of muscle_k
};

const std::vector<Parameter>& parameters() {
  static const std::vector<Parameter> p{
      {"muscle_k thoracic (N/mm)", 0.0, 1.2, nullptr, "thoracic"},
      {"muscle_k lumbar (N/mm)", 0.0, 1.2, nullptr, "lumbar"},
      {"muscle_k cervical (N/mm)", 0.0, 1.2, nullptr, "cervical"},
      {"follower_fraction", 0.0, 2.0, &AnatomyData::follower_fraction, nullptr},
  };
  return p;
}

void set_parameters(AnatomyData& data, const std::vector<double>& x) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Parameter& p = parameters()[i];
    if (p.scalar)
      data.*p.scalar = x[i];
    else
      data.muscle_k.at(p.muscle_region) = x[i];
  }
}

std::vector<double> current(const AnatomyData& data) {
  std::vector<double> x;
  for (const Parameter& p : parameters())
    x.push_back(p.scalar ? data.*p.scalar : data.muscle_k.at(p.muscle_region));
  return x;
}

struct Fit {
  AnatomyData base;
  seatpan::spine::SpineModelSpec spec;
  std::vector<std::size_t> free;  // indices into parameters() that NLopt varies
  bool with_pressure = false;     // add the L4-L5 static pressure (Wilke 1999) to the fitted data
  int evaluations = 0;
};

constexpr double kWilkeL4L5Mpa = 0.46;

// The full parameter vector from NLopt's free subset (the others keep the data-file values).
std::vector<double> expand(const Fit& fit, const std::vector<double>& free_x) {
  std::vector<double> x = current(fit.base);
  for (std::size_t i = 0; i < fit.free.size(); ++i) x[fit.free[i]] = free_x[i];
  return x;
}

struct Measured {
  std::vector<double> f;  // first four frequencies; empty when unstable
  double l45_mpa = 0.0;   // static L4-L5 nucleus pressure (only with --with-pressure)
};

double misfit(const Measured& m, bool with_pressure) {
  if (m.f.size() < 4) return kUnstablePenalty;
  double s = 0.0;
  for (std::size_t i = 0; i < 4; ++i) s += std::pow(std::log(m.f[i] / kTable5Literature[i]), 2);
  if (with_pressure) s += std::pow(std::log(m.l45_mpa / kWilkeL4L5Mpa), 2);
  return s;
}

// The fitted quantities at one parameter set; no frequencies when the preloaded model is unstable.
Measured measure(const AnatomyData& data, const seatpan::spine::SpineModelSpec& spec, bool with_pressure,
                 std::string* why) {
  Measured m;
  try {
    const auto model = seatpan::spine::build_spine_model(spec, data);
    if (with_pressure) {
      // The full evaluation gives modes and pressures from one preload (few STHT points: not used).
      seatpan::spine::EvaluationOptions o;
      o.points = 2;
      o.modes = 4;
      const auto r = seatpan::spine::evaluate(model, o);
      for (const auto& md : r.modes) m.f.push_back(md.frequency_hz);
      for (const auto& d : r.discs)
        if (d.level == "L4-L5") m.l45_mpa = d.static_mpa;
    } else {
      for (const auto& md : seatpan::spine::modes(model, 4)) m.f.push_back(md.frequency_hz);
    }
  } catch (const std::runtime_error& e) {
    if (why) *why = e.what();
    m.f.clear();
  }
  return m;
}

double objective(const std::vector<double>& free_x, std::vector<double>& /*grad: derivative-free*/,
                 void* ctx) {
  auto& fit = *static_cast<Fit*>(ctx);
  const std::vector<double> x = expand(fit, free_x);
  AnatomyData data = fit.base;
  set_parameters(data, x);
  std::string why;
  const Measured m = measure(data, fit.spec, fit.with_pressure, &why);
  const auto& f = m.f;
  const double J = misfit(m, fit.with_pressure);
  ++fit.evaluations;
  std::string xs, fs;
  for (double v : x) xs += fmt::format(" {:.4f}", v);
  for (double v : f) fs += fmt::format(" {:.3f}", v);
  if (fit.with_pressure && !f.empty()) fs += fmt::format(" ] L4-L5 [ {:.4f} MPa", m.l45_mpa);
  fmt::print(stderr, "calibration: eval {:3d} x =[{} ] f =[{} ] misfit {:.5f}{}\n", fit.evaluations, xs,
             f.empty() ? " unstable" : fs, J, f.empty() ? " (" + why.substr(0, 60) + ")" : "");
  return J;
}

void report_held_out(const AnatomyData& data, const std::string& mesh, const char* label) {
  seatpan::spine::SpineModelSpec spec;
  spec.mesh = mesh;
  const auto r = seatpan::spine::evaluate(seatpan::spine::build_spine_model(spec, data), {});
  double l45 = 0.0;
  for (const auto& d : r.discs)
    if (d.level == "L4-L5") l45 = d.static_mpa;
  fmt::print("| {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.4f} at {:.2f} Hz | {:.4f} |\n", label, mesh,
             r.modes[0].frequency_hz, r.modes[1].frequency_hz, r.modes[2].frequency_hz,
             r.modes[3].frequency_hz, r.stht_peak, r.stht_peak_frequency_hz, l45);
}

constexpr double kIsoPeakHz = 5.0, kIsoPeak = 1.5;

struct TissueFit {
  std::string mesh;
  int evaluations = 0;
};

seatpan::spine::EvaluationResult tissue_evaluation(const std::string& mesh, double zeta, double scale) {
  seatpan::spine::SpineModelSpec spec;
  spec.mesh = mesh;
  spec.seat_contact = "tissue";
  spec.contact_stiffness_scale = scale;
  seatpan::spine::EvaluationOptions o;
  o.damping_ratio = zeta;
  return seatpan::spine::evaluate(seatpan::spine::build_spine_model(spec), o);
}

double stht_misfit(const seatpan::spine::EvaluationResult& r) {
  return std::pow(std::log(r.stht_peak_frequency_hz / kIsoPeakHz), 2) +
         std::pow(std::log(r.stht_peak / kIsoPeak), 2);
}

double tissue_objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* ctx) {
  auto& fit = *static_cast<TissueFit*>(ctx);
  ++fit.evaluations;
  try {
    const auto r = tissue_evaluation(fit.mesh, x[0], x[1]);
    const double J = stht_misfit(r);
    fmt::print(stderr,
               "calibration: eval {:3d} zeta {:.4f} contact scale {:.4f}: STHT peak {:.4f} at {:.3f} Hz, "
               "misfit {:.5f}\n",
               fit.evaluations, x[0], x[1], r.stht_peak, r.stht_peak_frequency_hz, J);
    return J;
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "calibration: eval {:3d} unstable ({})\n", fit.evaluations, e.what());
    return kUnstablePenalty;
  }
}

void print_tissue_row(const char* label, double zeta, double scale,
                      const seatpan::spine::EvaluationResult& r) {
  double l45 = 0.0;
  for (const auto& d : r.discs)
    if (d.level == "L4-L5") l45 = d.static_mpa;
  fmt::print(
      "| {} | {:.4f} | {:.4f} ({:.1f} kN/m) | {:.4f} at {:.3f} Hz | {:.5f} | {:.3f} | {:.3f} | {:.3f} | "
      "{:.3f} | {:.4f} |\n",
      label, zeta, scale, 180.5 * scale, r.stht_peak, r.stht_peak_frequency_hz, stht_misfit(r),
      r.modes[0].frequency_hz, r.modes[1].frequency_hz, r.modes[2].frequency_hz, r.modes[3].frequency_hz,
      l45);
}

int fit_tissue_stht(const std::string& mesh, const std::string& validate_mesh, const std::string& algorithm,
                    int maxeval, double xtol) {
  TissueFit fit{mesh, 0};
  const double zeta0 = seatpan::spine::default_damping_ratio();
  std::vector<double> x{zeta0, 1.0};
  nlopt::opt opt(algorithm.c_str(), 2);
  opt.set_lower_bounds({0.30, 85.2 / 180.5});
  opt.set_upper_bounds({0.50, 305.0 / 180.5});
  opt.set_min_objective(tissue_objective, &fit);
  opt.set_maxeval(maxeval);
  opt.set_xtol_rel(xtol);
  double J = 0.0;
  const nlopt::result res = opt.optimize(x, J);
  fmt::print(
      "NLopt {} on `{}`, tissue seat, fitted data: ISO 5982 mean STHT peak {} at {} Hz; {} evaluations, "
      "result code {}\n\n",
      algorithm, mesh, kIsoPeak, kIsoPeakHz, fit.evaluations, static_cast<int>(res));
  fmt::print(
      "| parameters | zeta (0.30-0.50) | contact scale (0.472-1.690) | STHT peak (fitted) | misfit | f1 | f2 "
      "| f3 | "
      "f4 (Hz, held out) | L4-L5 static (MPa, held out) |\n|---|---|---|---|---|---|---|---|---|---|\n");
  print_tissue_row("data files", zeta0, 1.0, tissue_evaluation(mesh, zeta0, 1.0));
  print_tissue_row("fitted", x[0], x[1], tissue_evaluation(mesh, x[0], x[1]));
  if (!validate_mesh.empty() && validate_mesh != mesh) {
    print_tissue_row(("data files, " + validate_mesh).c_str(), zeta0, 1.0,
                     tissue_evaluation(validate_mesh, zeta0, 1.0));
    print_tissue_row(("fitted, " + validate_mesh).c_str(), x[0], x[1],
                     tissue_evaluation(validate_mesh, x[0], x[1]));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fits the FE spine's stabilisation parameters to Table 5 and reports held-out data"};
  std::string mesh = "coarse", validate_mesh, algorithm = "LN_BOBYQA";
  int maxeval = 60;
  double xtol = 1e-3;
  std::vector<std::string> fixed;
  bool with_pressure = false;
  app.add_option("--mesh", mesh, "mesh level of the fit")
      ->check(CLI::IsMember({"coarse", "default", "fine"}));
  app.add_option("--validate-mesh", validate_mesh, "also evaluate the fitted set on this level")
      ->check(CLI::IsMember({"coarse", "default", "fine"}));
  app.add_option("--algorithm", algorithm, "NLopt derivative-free algorithm")
      ->check(CLI::IsMember({"LN_BOBYQA", "LN_COBYLA", "LN_NELDERMEAD", "LN_SBPLX"}));
  app.add_option("--maxeval", maxeval, "evaluation budget of the fit")->check(CLI::Range(1, 10000));
  app.add_option("--xtol", xtol, "relative parameter tolerance")->check(CLI::PositiveNumber);
  app.add_option("--fix", fixed, "keep these parameters at their data-file values")
      ->check(CLI::IsMember({"thoracic", "lumbar", "cervical", "follower"}));
  app.add_flag("--with-pressure", with_pressure,
               "fit the L4-L5 static pressure (Wilke 1999) too; it is then no longer held out");
  std::string data = "table5";
  app.add_option("--data", data, "fitted data: table5 (rigid seat) or stht (tissue seat)")
      ->check(CLI::IsMember({"table5", "stht"}));
  CLI11_PARSE(app, argc, argv);

  try {
    if (data == "stht") return fit_tissue_stht(mesh, validate_mesh, algorithm, maxeval, xtol);
    Fit fit{seatpan::spine::default_anatomy(), {}, {}, with_pressure, 0};
    fit.spec.mesh = mesh;
    const std::vector<double> x0 = current(fit.base);
    const std::vector<std::string> keys{"thoracic", "lumbar", "cervical", "follower"};
    std::vector<double> lb, ub, free_x;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (std::find(fixed.begin(), fixed.end(), keys[i]) == fixed.end()) {
        fit.free.push_back(i);
        lb.push_back(parameters()[i].lower), ub.push_back(parameters()[i].upper), free_x.push_back(x0[i]);
      }
    if (fit.free.empty()) throw std::invalid_argument("--fix: every parameter is fixed; nothing to fit");
    nlopt::opt opt(algorithm.c_str(), static_cast<unsigned>(fit.free.size()));
    opt.set_lower_bounds(lb);
    opt.set_upper_bounds(ub);
    opt.set_min_objective(objective, &fit);
    opt.set_maxeval(maxeval);
    opt.set_xtol_rel(xtol);
    double J = 0.0;
    const nlopt::result res = opt.optimize(free_x, J);
    const std::vector<double> x = expand(fit, free_x);

    AnatomyData fitted = fit.base;
    set_parameters(fitted, x);
    std::string why0, why1;
    const Measured m0 = measure(fit.base, fit.spec, with_pressure, &why0);
    const Measured m1 = measure(fitted, fit.spec, with_pressure, &why1);
    const auto &f0 = m0.f, &f1 = m1.f;
    fmt::print(
        "NLopt {} on `{}`, fitted data: Table 5 literature{}; {} evaluations, result code {}, "
        "misfit {:.5f} -> {:.5f}\n\n",
        algorithm, mesh, with_pressure ? " + L4-L5 static pressure" : "", fit.evaluations,
        static_cast<int>(res), misfit(m0, with_pressure), J);
    fmt::print("| parameter | range | data-file value | fitted |\n|---|---|---|---|\n");
    for (std::size_t i = 0; i < x.size(); ++i) {
      const bool is_free = std::find(fit.free.begin(), fit.free.end(), i) != fit.free.end();
      fmt::print("| {} | {}-{} | {:.4f} | {} |\n", parameters()[i].name, parameters()[i].lower,
                 parameters()[i].upper, x0[i],
                 !is_free ? std::string("fixed")
                 : (x[i] <= parameters()[i].lower + 1e-9 || x[i] >= parameters()[i].upper - 1e-9)
                     ? fmt::format("{:.4f} (at a bound)", x[i])
                     : fmt::format("{:.4f}", x[i]));
    }
    fmt::print(
        "\n| mode | Table 5 literature (fitted) | data-file value | fitted | fitted vs literature |\n"
        "|---|---|---|---|---|\n");
    for (std::size_t i = 0; i < 4; ++i)
      fmt::print(
          "| {} | {} | {} | {} | {} |\n", i + 1, kTable5Literature[i],
          i < f0.size() ? fmt::format("{:.3f}", f0[i]) : "unstable",
          i < f1.size() ? fmt::format("{:.3f}", f1[i]) : "unstable",
          i < f1.size() ? fmt::format("{:+.1f} %", 100.0 * (f1[i] / kTable5Literature[i] - 1.0)) : "-");
    fmt::print("\nHeld-out data (STHT principal resonance 4-6 Hz, peak 1.3-2{}):\n\n",
               with_pressure ? "" : "; L4-L5 static 0.46 MPa");
    fmt::print(
        "| parameters | mesh | f1 | f2 | f3 | f4 | STHT peak | L4-L5 static (MPa) |\n"
        "|---|---|---|---|---|---|---|---|\n");
    report_held_out(fit.base, mesh, "data file");
    report_held_out(fitted, mesh, "fitted");
    if (!validate_mesh.empty() && validate_mesh != mesh) {
      report_held_out(fit.base, validate_mesh, "data file");
      report_held_out(fitted, validate_mesh, "fitted");
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "calibration_study: {}\n", e.what());
    return 1;
  }
  return 0;
}
