#include "seatpan/spine/evaluation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "evaluation_internal.hpp"
#include "seatpan/fe/analysis/harmonic_analysis.hpp"
#include "seatpan/fe/analysis/stress_recovery.hpp"
#include "seatpan/fe/linear_solver.hpp"
#include "seatpan/fe/units.hpp"

namespace seatpan::spine {
namespace {

void validate(const EvaluationOptions& o) {
  if (!std::isfinite(o.rms_g) || o.rms_g <= 0.0)
    throw std::invalid_argument(
        fmt::format("evaluation: rms_g = {} must be a positive RMS acceleration in g", o.rms_g));
  if (!std::isfinite(o.fmin_hz) || !std::isfinite(o.fmax_hz) || o.fmin_hz <= 0.0 || o.fmin_hz >= o.fmax_hz)
    throw std::invalid_argument(fmt::format(
        "evaluation: frequency band [{}, {}] Hz must satisfy 0 < fmin < fmax", o.fmin_hz, o.fmax_hz));
  if (o.points < 2)
    throw std::invalid_argument(fmt::format("evaluation: points = {} must be at least 2", o.points));
  if (o.modes < 1)
    throw std::invalid_argument(fmt::format("evaluation: modes = {} must be at least 1", o.modes));
  if (!std::isfinite(o.mode_cutoff) || o.mode_cutoff < 1.0)
    throw std::invalid_argument(
        fmt::format("evaluation: mode_cutoff = {} must be at least 1 (a multiple of fmax)", o.mode_cutoff));
  if (o.harmonic != "auto" && o.harmonic != "direct" && o.harmonic != "modal")
    throw std::invalid_argument(
        fmt::format("evaluation: harmonic = '{}' (expected auto, direct or modal)", o.harmonic));
  if (o.damping_ratio && !(*o.damping_ratio > 0.0 && *o.damping_ratio < 1.0))
    throw std::invalid_argument(
        fmt::format("evaluation: damping_ratio = {} must lie in (0, 1)", *o.damping_ratio));
}

bool has_dashpots(const fe::System& s) {
  const auto& C = s.C();
  for (Eigen::Index i = 0; i < C.nonZeros(); ++i)
    if (C.valuePtr()[i] != 0.0) return true;
  return false;
}

// One frequency sample of everything the evaluation reports.
struct Sample {
  double f = 0.0;
  std::complex<double> t;                    // a_head,z / a_seat,z
  std::vector<std::complex<double>> points;  // a_z / a_seat,z at EvaluationOptions::transmissibility_at
  std::complex<double> mass;                 // apparent mass F_seat,z / a_seat,z, kg
  std::vector<double> pressure_amp;          // dynamic nucleus pressure amplitude per disc, MPa
};

class HarmonicRunner {
 public:
  // The modal set-up (residual correction, mode stresses of every nucleus set) is
  // done once here, not once per call: the peak refinement calls run() nine times.
  HarmonicRunner(const detail::PrestressedModes& pm, const fe::HarmonicOptions& base, bool direct)
      : pm_(pm), analysis_(pm.system), base_(base), direct_(direct) {
    if (!direct_) modal_.emplace(analysis_.prepare_modal(pm_.modal, base_));
    fe::throw_if_cancelled(pm_.cancelled, "after the harmonic set-up");
  }

  // supported_mass_kg: where to put the f -> 0 limit of the apparent mass (fe::HarmonicResult).
  std::vector<Sample> run(const std::vector<double>& f, double* supported_mass_kg = nullptr) const {
    fe::throw_if_cancelled(pm_.cancelled, "in the harmonic sweep");
    auto o = base_;
    o.frequencies_hz = f;
    const auto r = direct_ ? analysis_.solve_direct(o, pm_.prestress()) : modal_->solve(f);
    if (supported_mass_kg) *supported_mass_kg = pm_.mass_factor() * r.supported_mass / fe::units::kg;
    std::vector<Sample> out(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
      out[i].f = f[i];
      out[i].t = r.node_acceleration.at(0).at(i)(2) / base_.base_acceleration;
      for (std::size_t p = 1; p < base_.nodes.size(); ++p)
        out[i].points.push_back(r.node_acceleration.at(p).at(i)(2) / base_.base_acceleration);
      out[i].mass = pm_.mass_factor() * r.base_reaction.at(i) / base_.base_acceleration / fe::units::kg;
      for (const auto& p : r.set_pressure) out[i].pressure_amp.push_back(std::abs(p.at(i)));
    }
    return out;
  }

 private:
  const detail::PrestressedModes& pm_;
  fe::HarmonicAnalysis analysis_;
  fe::HarmonicOptions base_;
  std::optional<fe::ModalHarmonicSolver> modal_;
  bool direct_;
};

// What a peak search maximises: the STHT modulus or the apparent-mass modulus.
using Response = std::complex<double> Sample::*;

std::size_t argmax(const std::vector<Sample>& s, Response x = &Sample::t) {
  return static_cast<std::size_t>(
      std::max_element(s.begin(), s.end(),
                       [x](const auto& a, const auto& b) { return std::abs(a.*x) < std::abs(b.*x); }) -
      s.begin());
}

// Zooms into the bracket around the largest sample: each round samples 8 interior points (an even number,
// so the current best, at the centre, is not sampled twice) and keeps the neighbours of the best one,
// shrinking the bracket by 4.5x. After 8 rounds the peak frequency is known to ~1e-5 of the local grid
// spacing, and the peak value (flat there) far better than 1e-6.
void refine_peak(const HarmonicRunner& h, std::vector<Sample>& s, double fmin, double fmax,
                 Response x = &Sample::t) {
  constexpr int rounds = 8, inner = 8;
  std::size_t k = argmax(s, x);
  double lo = k > 0 ? s[k - 1].f : fmin, hi = k + 1 < s.size() ? s[k + 1].f : fmax;
  for (int r = 0; r < rounds && hi - lo > 1e-12 * hi; ++r) {
    std::vector<double> f;
    for (int i = 1; i <= inner; ++i) f.push_back(lo + (hi - lo) * i / (inner + 1));
    auto extra = h.run(f);
    s.insert(s.end(), extra.begin(), extra.end());
    std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.f < b.f; });
    s.erase(std::unique(s.begin(), s.end(),
                        [](const auto& a, const auto& b) { return b.f - a.f <= 1e-13 * b.f; }),
            s.end());
    k = argmax(s, x);
    lo = k > 0 ? s[k - 1].f : fmin;
    hi = k + 1 < s.size() ? s[k + 1].f : fmax;
  }
}

// Phase in degrees, unwrapped along frequency so that a curve passing -180 deg stays continuous.
std::vector<double> unwrapped_phase(const std::vector<Sample>& s, Response x = &Sample::t) {
  std::vector<double> p;
  for (const auto& sample : s) {
    double d = std::arg(sample.*x) * 180.0 / std::numbers::pi;
    if (!p.empty()) d -= 360.0 * std::round((d - p.back()) / 360.0);
    p.push_back(d);
  }
  return p;
}

void require_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw std::runtime_error(fmt::format("evaluation: {} is not finite ({})", what, v));
}

// The node of a transmissibility point (EvaluationOptions::transmissibility_at).
std::int32_t point_node(const SpineModel& model, const std::string& name) {
  if (name == "pelvis") {
    if (model.pelvis_node < 0)
      throw std::invalid_argument(
          "transmissibility_at: 'pelvis' needs the tissue seat (on the rigid seat the pelvis is the base)");
    return model.pelvis_node;
  }
  for (const auto& lm : model.level_masses)
    if (lm.bone == name) return lm.node;
  throw std::invalid_argument("transmissibility_at: unknown point '" + name +
                              "' (a vertebra L5..C1 with a trunk mass, or pelvis)");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

EvaluationResult evaluate(const SpineModel& model, const EvaluationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  validate(options);
  // Before any solve: a bad point name fails at once.
  std::vector<std::int32_t> point_nodes;
  for (const auto& name : options.transmissibility_at) point_nodes.push_back(point_node(model, name));
  // Enough modes to pass mode_cutoff × fmax (24 do on every mesh, seat and angle of the spine: the 16th-19th
  // mode lies near 40 Hz); should they not, the count doubles and the modal step (not the preload) runs
  // again.
  const double cutoff_hz = options.mode_cutoff * options.fmax_hz;
  // The optional viscera column adds two in-plane dofs per node, all of their modes below 40 Hz.
  int count = std::max(options.modes, 24) + 2 * static_cast<int>(model.viscera_nodes.size());
  auto pm = detail::prestressed_modes(model, count, options.geometric_stiffness, options.eigensolver,
                                      options.symmetric_half, options.cancelled);
  while (!pm.modal.frequencies_hz.empty() && pm.modal.frequencies_hz.back() < cutoff_hz &&
         static_cast<std::size_t>(count) < pm.system->size()) {
    count *= 2;
    detail::solve_modes(pm, count, pm.modal.solver);
  }
  EvaluationResult res;
  res.prestressed = pm.prestressed;
  res.dofs = pm.system->size();
  res.symmetric_half = pm.symmetric_half;
  fe::throw_if_cancelled(options.cancelled, "after the modal analysis");
  res.modes = detail::mode_table(pm.modal, pm.mass_factor());
  if (res.modes.size() > static_cast<std::size_t>(options.modes))
    res.modes.resize(static_cast<std::size_t>(options.modes));
  res.timing.system_s = pm.system_s;
  res.timing.static_s = pm.static_s;
  res.timing.modal_s = pm.modal_s;
  // The seat's springs on the plane are whole in `model` and their nodes' displacements the whole body's,
  // so this is the whole seat's load on the half too.
  if (pm.preload) res.seat = seat_loads(model, pm.preload->displacement);

  const bool dashpots = has_dashpots(*pm.system);
  const bool direct = options.harmonic == "direct" ||
                      (options.harmonic == "auto" && dashpots && model.damped_by_dashpots_only);
  res.harmonic_method = direct ? "direct" : "modal";
  res.eigensolver = pm.modal.eigensolver;
  // The direct solve uses the modes only to place the frequency grid.
  res.superposed_modes = direct ? 0 : static_cast<int>(pm.modal.frequencies_hz.size());

  fe::HarmonicOptions ho;
  ho.direction = fe::Vec3::UnitZ();
  // 0.1 g RMS sine: amplitude sqrt(2) * rms. STHT is amplitude-independent (linear model); the pressures
  // are not, and are reported for this amplitude.
  ho.base_acceleration = std::sqrt(2.0) * options.rms_g * fe::units::gravity;
  ho.nodes = {model.head_node};
  ho.nodes.insert(ho.nodes.end(), point_nodes.begin(), point_nodes.end());
  ho.base_reaction = true;  // the apparent mass: one more output row, no extra solve
  for (const auto& d : model.discs) ho.element_sets.push_back(d.nucleus_set);
  std::vector<double> zeta_per_mode;
  if (direct) {
    if (!dashpots)
      throw std::invalid_argument(
          "evaluation: the direct harmonic solve uses the model's dashpots and the model "
          "has none (use harmonic = modal with a damping ratio)");
    // Only to place refinement points: each mode's own damping ratio phi^T C phi / (2 omega).
    const auto& C = pm.system->C();
    for (Eigen::Index i = 0; i < pm.modal.modes.cols(); ++i) {
      const Eigen::VectorXd p = pm.modal.modes.col(i);
      zeta_per_mode.push_back(p.dot(C * p) / (2.0 * std::sqrt(pm.modal.eigenvalues(i))));
    }
  } else {
    res.damping_ratio = options.damping_ratio       ? *options.damping_ratio
                        : model.modal_damping_ratio ? *model.modal_damping_ratio
                                                    : default_damping_ratio();
    ho.modal_damping = res.damping_ratio;
    zeta_per_mode.assign(pm.modal.frequencies_hz.size(), res.damping_ratio);
    if (dashpots) {
      // The seat foam's dashpots: each mode's own share phi^T C phi / (2 omega) on top of the body's.
      const auto& C = pm.system->C();
      for (Eigen::Index i = 0; i < pm.modal.modes.cols(); ++i) {
        const Eigen::VectorXd p = pm.modal.modes.col(i);
        zeta_per_mode[static_cast<std::size_t>(i)] +=
            p.dot(C * p) / (2.0 * std::sqrt(pm.modal.eigenvalues(i)));
      }
      ho.modal_damping_ratios = zeta_per_mode;
    }
  }

  auto t1 = std::chrono::steady_clock::now();
  const HarmonicRunner runner(pm, ho, direct);
  res.timing.harmonic_setup_s = seconds_since(t1);
  t1 = std::chrono::steady_clock::now();
  auto samples = runner.run(frequency_grid(options.fmin_hz, options.fmax_hz, options.points,
                                           pm.modal.frequencies_hz, zeta_per_mode),
                            &res.static_mass_kg);
  // The apparent-mass peak is zoomed into on a copy, so that the curves keep the STHT's grid.
  auto mass_samples = samples;
  refine_peak(runner, samples, options.fmin_hz, options.fmax_hz);
  refine_peak(runner, mass_samples, options.fmin_hz, options.fmax_hz, &Sample::mass);
  res.timing.harmonic_s = seconds_since(t1);

  const auto phase = unwrapped_phase(samples);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double m = std::abs(samples[i].t);
    require_finite(m, fmt::format("STHT at {:.6g} Hz", samples[i].f));
    res.frequency_hz.push_back(samples[i].f);
    res.stht.push_back(m);
    res.phase_deg.push_back(phase[i]);
  }
  for (std::size_t p = 0; p < options.transmissibility_at.size(); ++p) {
    PointTransmissibility pt{options.transmissibility_at[p], {}};
    for (const auto& sample : samples) pt.value.push_back(std::abs(sample.points.at(p)));
    res.transmissibility.push_back(std::move(pt));
  }
  const auto k = argmax(samples);
  res.stht_peak = res.stht[k];
  res.stht_peak_frequency_hz = res.frequency_hz[k];

  const auto mass_phase = unwrapped_phase(samples, &Sample::mass);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    res.apparent_mass_kg.push_back(std::abs(samples[i].mass));
    require_finite(res.apparent_mass_kg.back(), fmt::format("apparent mass at {:.6g} Hz", samples[i].f));
    res.apparent_mass_phase_deg.push_back(mass_phase[i]);
  }
  const auto& mass_peak = mass_samples[argmax(mass_samples, &Sample::mass)];
  res.apparent_mass_peak_kg = std::abs(mass_peak.mass);
  res.apparent_mass_peak_frequency_hz = mass_peak.f;

  t1 = std::chrono::steady_clock::now();
  for (std::size_t d = 0; d < model.discs.size(); ++d) {
    DiscPressure p;
    p.level = model.discs[d].level;
    // Only the nucleus elements: a StressRecovery of the whole model would recompute every element.
    p.static_mpa = pm.preload ? fe::hydrostatic_pressure(fe::StressRecovery::set_average(
                                    *pm.model, model.discs[d].nucleus_set, pm.preload->displacement))
                              : 0.0;
    for (const auto& s : samples) p.dynamic_mpa = std::max(p.dynamic_mpa, s.pressure_amp.at(d));
    p.max_mpa = p.static_mpa + p.dynamic_mpa;
    require_finite(p.max_mpa, fmt::format("nucleus pressure of disc {}", p.level));
    res.discs.push_back(p);
  }
  res.timing.pressure_s = seconds_since(t1);
  // The last poll: a result finished after the stop was asked for is not handed out either.
  fe::throw_if_cancelled(options.cancelled, "after the disc pressures");
  if (pm.modal.solver) {
    const auto& st = pm.modal.solver->stats();
    res.timing.factorisations = st.factorisations;
    res.timing.solves = st.solves;
    res.timing.analyse_s = st.analyse_s;
    res.timing.factorise_s = st.factorise_s;
    res.timing.solve_s = st.solve_s;
    res.timing.ordering_reused = st.reused_orderings > 0;
  }
  res.elapsed_s = seconds_since(t0);
  return res;
}

}  // namespace seatpan::spine
