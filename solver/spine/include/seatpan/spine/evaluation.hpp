#pragma once
// One "evaluation" of a model at one posture: static preload (gravity) -> prestressed modal analysis ->
// harmonic base excitation (STHT) -> nucleus pressures. The same pipeline serves the FE spine and the
// lumped reference models (which have no discs).
#include <optional>
#include <string>
#include <vector>

#include "seatpan/fe/analysis/modal_analysis.hpp"
#include "seatpan/fe/cancellation.hpp"
#include "seatpan/spine/seat.hpp"
#include "seatpan/spine/spine_model.hpp"

namespace seatpan::spine {

struct EvaluationOptions {
  double rms_g = 0.1;  // RMS vertical seat acceleration, g
  double fmin_hz = 0.5;
  double fmax_hz = 20.0;
  int points = 200;  // at least this many frequencies, refined around resonances
  int modes = 10;    // modes reported (frequencies, effective masses)
  // Modal superposition keeps every mode below mode_cutoff × fmax_hz (and at least `modes`); the rest
  // enter through the static residual correction. That correction is exact only far below a mode: a
  // mode at 25 Hz, left to it, is under-represented by 1/(1 - (f/25)²) at f = 15 Hz. With the first 10
  // modes only (10th at 19.7 Hz on the default mesh) the STHT peak came out 8 % high
  // (docs/validation.md §3). >= 1.
  double mode_cutoff = 2.0;
  // Modal damping ratio of the FE spine's modes (modal superposition). Unset: the model's own
  // (SpineModel::modal_damping_ratio, set by a calibration), else solver/spine/data/damping.json (its
  // value, source and range are documented there).
  std::optional<double> damping_ratio;
  // "auto": direct complex solve with the assembled dashpot matrix C when the model is damped by its
  // dashpots alone (the lumped models: exact), modal superposition with residual correction otherwise (the
  // FE spine; its seat-foam dashpots, if any, add phi_i^T C phi_i / (2 omega_i) to each mode's ratio, the
  // coupling between modes that C adds being left out).
  std::string harmonic = "auto";  // auto | direct | modal
  // Add the geometric stiffness K_G of the gravity preload to the modal and harmonic stiffness. false: the
  // preload still gives the static pressures, but modes and STHT use the unstressed K (a diagnostic for
  // models whose linearised prestress is unstable; results say which was used).
  bool geometric_stiffness = true;
  // The modal step's eigensolver (fe::ModalOptions::eigensolver): block Lanczos, or Spectra's Lanczos,
  // the reference it is tested and benchmarked against.
  fe::Eigensolver eigensolver = fe::Eigensolver::block_lanczos;
  // Also the seat-to-point transmissibility |a_z / a_seat,z| at these points, on the STHT's grid: a bone
  // name from L5 to C1 (its trunk-mass node: the level's centre of mass) or "pelvis" (the pelvis rigid
  // body, seat_contact = tissue). A diagnostic of where along the body the vertical motion is gained or
  // lost (docs/validation.md 3c); extra output rows of the same harmonic solve.
  std::vector<std::string> transmissibility_at;
  // Solve the half y >= 0 of a model that is mirror-symmetric about its sagittal plane y = 0
  // (fe::symmetric_half): the same results (the seat motion and gravity are symmetric, and the spine's
  // modes below 40 Hz are all symmetric: docs/validation.md §1), about half the dofs and a quarter of the
  // factor. A model that is not symmetric (or lies on the plane, like the lumped models) is solved whole;
  // EvaluationResult::symmetric_half says which. false: always the whole model (the reference the tests
  // compare with).
  bool symmetric_half = true;
  // Polled between the steps (system assembly, static preload, modal analysis, harmonic set-up, each
  // harmonic solve of the sweep and the peak refinement, pressures) and at every block Lanczos step:
  // evaluate() throws fe::Cancelled as soon as it returns true, so that a stopping service or Ctrl-C does
  // not wait for the whole evaluation (seconds on the default mesh). Empty: never cancelled.
  fe::CancelCheck cancelled{};
};

struct DiscPressure {
  std::string level;
  double static_mpa = 0.0;   // nucleus hydrostatic pressure under the gravity preload
  double dynamic_mpa = 0.0;  // amplitude of its oscillation, max over the band
  double max_mpa = 0.0;      // static + dynamic
};

struct ModeInfo {
  double frequency_hz = 0.0;
  double effective_mass_x_kg = 0.0;  // fore-aft
  double effective_mass_z_kg = 0.0;  // vertical
};

// Where one evaluation's wall time went (seconds), for the benchmarks. The steps run one after another,
// so the step times add up to about elapsed_s; the factorisations and solves are inside them.
struct EvaluationTiming {
  double system_s = 0.0;               // DofMap, constraints, pattern, assembly of K, M, C
  double static_s = 0.0;               // gravity preload (factorisation of K)
  double modal_s = 0.0;                // K_G, factorisation of K + K_G - σM, Lanczos, mode checks
  double harmonic_setup_s = 0.0;       // residual correction, mode stresses of the nucleus sets
  double harmonic_s = 0.0;             // the frequency samples, with the peak refinement
  double pressure_s = 0.0;             // static nucleus pressures
  int factorisations = 0, solves = 0;  // of the one Cholesky solver of the pipeline
  double analyse_s = 0.0, factorise_s = 0.0, solve_s = 0.0;
  bool ordering_reused = false;  // the fill-reducing ordering came from an earlier evaluation's analysis
};

struct PointTransmissibility {
  std::string point;          // as asked for in EvaluationOptions::transmissibility_at
  std::vector<double> value;  // |a_z / a_seat,z| on EvaluationResult::frequency_hz
};

struct EvaluationResult {
  std::size_t dofs = 0;
  std::vector<ModeInfo> modes;  // the first EvaluationOptions::modes
  int superposed_modes = 0;     // modes in the modal superposition (to mode_cutoff × fmax); 0 if direct
  std::vector<double> frequency_hz, stht, phase_deg;
  double stht_peak = 0.0, stht_peak_frequency_hz = 0.0;
  // Vertical driving-point apparent mass M_app(f) = F_seat / a_seat on the same grid: the base reaction
  // of the harmonic solve (fe::HarmonicOptions::base_reaction) over the seat acceleration. Modulus (kg)
  // and phase (deg, unwrapped). The peak is zoomed into like the STHT's; its extra samples are not added
  // to the curve, so the grid (and everything else) is what it was without this output.
  std::vector<double> apparent_mass_kg, apparent_mass_phase_deg;
  double apparent_mass_peak_kg = 0.0, apparent_mass_peak_frequency_hz = 0.0;
  // Its f -> 0 limit, the static seated mass: every mass that the seat carries, including the masses
  // fixed to the base (the sacrum tissue of the rigid seat), i.e. r_allᵀ M_all r_all along z.
  double static_mass_kg = 0.0;
  std::vector<DiscPressure> discs;  // empty for the lumped models
  // What the seat pan and the backrest carry under the gravity preload (zero without one).
  SeatLoads seat;
  std::vector<PointTransmissibility> transmissibility;  // one per EvaluationOptions::transmissibility_at
  double elapsed_s = 0.0;
  EvaluationTiming timing;
  std::string harmonic_method;  // "direct" or "modal" (what "auto" resolved to)
  std::string eigensolver;      // what computed the modes (fe::ModalResult::eigensolver)
  double damping_ratio = 0.0;   // modal damping ratio used by "modal"; 0 for "direct" (dashpots only)
  bool prestressed = false;     // K_G of the gravity preload was in the modal/harmonic stiffness
  // The half y >= 0 was solved (EvaluationOptions::symmetric_half); `dofs` are then the half's. Masses
  // (effective, apparent, static) are reported for the whole body either way.
  bool symmetric_half = false;
};

// Harmonic building blocks, exposed for tests and benchmarks.
// The frequency grid: `points` equally spaced in [fmin, fmax] plus a cluster around each modal frequency
// in the band (spacing scaled by the mode's damping ratio, so a peak is resolved however sharp), sorted,
// duplicates removed. Throws std::invalid_argument for fmin >= fmax, fmin <= 0, points < 2 or NaN.
std::vector<double> frequency_grid(double fmin_hz, double fmax_hz, int points,
                                   const std::vector<double>& mode_hz,
                                   const std::vector<double>& mode_damping);
// The modal damping ratio from solver/spine/data/damping.json.
double default_damping_ratio();

// Throws fe::Cancelled when options.cancelled returns true (nothing is returned then).
EvaluationResult evaluate(const SpineModel& model, const EvaluationOptions& options);
// Modal analysis only (for `seatpan modes`): prestressed by the same gravity preload. *dofs: the free dofs
// solved; *solved_half: whether that was the symmetric half (EvaluationOptions::symmetric_half).
std::vector<ModeInfo> modes(const SpineModel& model, int count, std::size_t* dofs = nullptr,
                            bool geometric_stiffness = true, bool symmetric_half = true,
                            bool* solved_half = nullptr);

}  // namespace seatpan::spine
