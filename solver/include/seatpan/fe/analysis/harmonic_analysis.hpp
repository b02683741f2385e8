#pragma once
// Harmonic (steady-state) response to a base acceleration a_g d e^{iωt} (support excitation). In
// coordinates relative to the moving base (fixed dofs and ground springs/dashpots move with it):
//     (K + iωC - ω²M) u_rel = -a_g Tᵀ M_all r_all          (r_all: translation d of every node)
// Absolute acceleration = -ω² u_rel + a_g d.
//
// Two solvers:
//  (a) solve_modal: modal superposition over a ModalResult, with modal damping ratios (one ζ for all
//      or one per mode) and/or Rayleigh α M + β K, and the assembled dashpots projected on the modes
//      (the small coupled modal system is solved exactly per frequency). Truncated modes are
//      represented by the static (residual) correction (K⁻¹ - Σ φφᵀ/ω²) f, on by default.
//  (b) solve_direct: UMFPACK LU of K + iωC - ω²M at each frequency with C = dashpots + αM + βK.
//      Modal damping ratios do not exist in this form and are rejected (use α, β).
// Outputs are requested up front (only they are computed per frequency): complex absolute
// acceleration of nodes and node-set averages, complex set-averaged stress / hydrostatic pressure
// (the dynamic part, linear in u), and the total base reaction along the excitation direction (the
// driving-point force; over the base acceleration it is the apparent mass).
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "seatpan/fe/analysis/modal_analysis.hpp"
#include "seatpan/fe/analysis/static_analysis.hpp"
#include "seatpan/fe/system.hpp"

namespace seatpan::fe {

using Voigtc = Eigen::Matrix<std::complex<double>, 6, 1>;

struct HarmonicOptions {
  std::vector<double> frequencies_hz;
  Vec3 direction = Vec3::UnitZ();  // unit excitation direction
  double base_acceleration = 1.0;  // amplitude a_g, mm/s² (0.1 g RMS sinusoid: sqrt(2)*0.1*units::gravity)
  // Damping. Modal ratios apply to solve_modal only; Rayleigh and dashpots to both.
  double modal_damping = 0.0;                  // ζ for every mode
  std::vector<double> modal_damping_ratios{};  // ζ per mode (overrides modal_damping where given)
  double rayleigh_alpha = 0.0;                 // 1/s
  double rayleigh_beta = 0.0;                  // s
  bool residual_correction = true;             // solve_modal only
  // Outputs
  std::vector<std::int32_t> nodes{};        // absolute acceleration of these nodes
  std::vector<std::string> node_sets{};     // ... and of these node-set averages
  std::vector<std::string> element_sets{};  // set-averaged dynamic stress / pressure
  // The force the moving base exerts on the body along `direction` (fixed-dof reactions plus the forces of
  // the ground springs/dashpots and of the modal/Rayleigh damping, which act against the base in this
  // relative formulation). One more output row: no extra solve.
  bool base_reaction = false;
};

struct HarmonicResult {
  std::vector<double> frequencies_hz;
  // [output][frequency]: complex absolute acceleration, mm/s², x y z.
  std::vector<std::vector<Eigen::Vector3cd>> node_acceleration;  // HarmonicOptions::nodes order
  std::vector<std::vector<Eigen::Vector3cd>> set_acceleration;   // HarmonicOptions::node_sets order
  // [output][frequency]: complex set-averaged dynamic stress (MPa) and hydrostatic pressure.
  std::vector<std::vector<Voigtc>> set_stress;
  std::vector<std::vector<std::complex<double>>> set_pressure;
  // [frequency], HarmonicOptions::base_reaction only: complex base force along the direction, N. Over
  // base_acceleration it is the driving-point apparent mass (t); it tends to supported_mass as f -> 0.
  std::vector<std::complex<double>> base_reaction;
  double supported_mass = 0.0;  // r_allᵀ M_all r_all (t): every mass, fixed and slave dofs included
};

// solve_modal in two steps: the frequency-independent set-up (modal loads and damping, the residual
// correction's factorisation of K, the output and set-stress projections of every mode) done once on
// construction, and the small modal solve per frequency in solve(). A caller that samples the same
// response many times (a peak search refining around a resonance) pays the set-up once.
class ModalHarmonicSolver {
 public:
  // options.frequencies_hz is ignored here; the frequencies are passed to solve().
  ModalHarmonicSolver(std::shared_ptr<const System> system, const ModalResult& modal,
                      const HarmonicOptions& options);
  HarmonicResult solve(const std::vector<double>& frequencies_hz) const;

 private:
  std::shared_ptr<const System> system_;
  HarmonicOptions options_;
  Eigen::VectorXd lambda_, Fm_, Oresidual_;
  double supported_mass_ = 0.0;  // HarmonicResult::supported_mass (base_reaction only)
  Eigen::MatrixXd Cm_, OPhi_;
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> mode_stress_;
  std::vector<Voigt> residual_stress_;
};

class HarmonicAnalysis {
 public:
  explicit HarmonicAnalysis(const Model& model);
  explicit HarmonicAnalysis(std::shared_ptr<const System> system);

  // Uses modal.stiffness (K or K + K_G) for the residual correction and Rayleigh β.
  HarmonicResult solve_modal(const ModalResult& modal, const HarmonicOptions& options) const;
  // The set-up of solve_modal, for repeated solves at new frequencies.
  ModalHarmonicSolver prepare_modal(const ModalResult& modal, const HarmonicOptions& options) const;
  // prestress adds K_G(prestress) to K, as in the modal analysis.
  HarmonicResult solve_direct(const HarmonicOptions& options, const StaticResult* prestress = nullptr) const;

  const System& system() const { return *system_; }

 private:
  std::shared_ptr<const System> system_;
};

}  // namespace seatpan::fe
