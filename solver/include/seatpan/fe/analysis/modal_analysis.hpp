#pragma once
// Modal analysis: the lowest N eigenpairs of (K [+ K_G]) φ = ω² M φ over the independent dofs, by
// shift-invert Lanczos on a CHOLMOD-factorised K - σM operator (σ < 0 so that K - σM is positive definite
// even with rigid-body modes): block Lanczos (block_lanczos.hpp, the default: its solves take a block of
// right-hand sides at once), or Spectra's single-vector SymGEigsShiftSolver, the reference it is tested
// against. Small systems (fewer than 2*(count+extra)+2 dofs) use a dense generalized eigensolver instead,
// where Lanczos cannot run.
//
// Modes are mass-normalised (φᵀ M φ = 1). Participation factors Γ_j = φ_jᵀ M r and effective modal
// masses Γ_j² are given per direction x, y, z (r = rigid translation of the independent dofs); the
// total mass per direction rᵀ M r is the limit of their sum over all modes.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "seatpan/fe/analysis/static_analysis.hpp"
#include "seatpan/fe/cancellation.hpp"
#include "seatpan/fe/system.hpp"

namespace seatpan::fe {

class CholeskySolver;

enum class Eigensolver { block_lanczos, lanczos };

struct ModalOptions {
  int count = 10;             // modes wanted
  int extra = 4;              // extra modes iterated (clusters and multiplicities converge reliably)
  double shift = -1.0;        // σ in (rad/s)²; must be below the lowest eigenvalue (negative)
  double tolerance = 1e-10;   // relative residual of the shift-invert eigenpairs (both eigensolvers)
  int max_iterations = 1000;  // Spectra's restarts (lanczos only)
  Eigensolver eigensolver = Eigensolver::block_lanczos;
  int block_size = 8;  // right-hand sides per solve (block_lanczos only)
  // Fill ModalResult::shapes (every node's translations per mode, for output). A pipeline that works on
  // the independent dofs (`modes`) skips it: 0.1 s of expansions at the default spine.
  bool shapes = true;
  // Polled before the factorisation, at every block Lanczos step and before the mode checks: Cancelled
  // when it returns true (Spectra's Lanczos, the fallback, is polled only before and after).
  CancelCheck cancelled{};
};

struct ModalResult {
  std::vector<double> frequencies_hz;  // ascending
  Eigen::VectorXd eigenvalues;         // ω² (rad/s)²
  Eigen::MatrixXd shapes;              // full nodal translations, 3 per node x modes (mass-normalised);
                                       // empty unless ModalOptions::shapes
  Eigen::MatrixXd modes;               // the same over the independent dofs q (n_q x modes)
  Eigen::MatrixXd participation;       // modes x 3 (x, y, z): Γ = φᵀ M r  (sqrt(t))
  Eigen::MatrixXd effective_mass;      // modes x 3: Γ² (t)
  Eigen::Vector3d total_mass = Eigen::Vector3d::Zero();  // rᵀ M r per direction (t)
  std::size_t dofs = 0;                                  // independent (free) dofs
  bool prestressed = false;
  // "dense", "lanczos", "block-lanczos", or "lanczos (block Lanczos: <why it gave up>)" after a fallback.
  std::string eigensolver;
  // The stiffness the modes belong to (K or K + K_G), kept for the harmonic residual correction.
  std::shared_ptr<const SparseMatrix> stiffness;
  // The solver holding the shift-invert Lanczos factor of stiffness - σM (null for the dense path). The
  // harmonic residual correction solves with `stiffness` by iterative refinement on this factor,
  // without a factorisation of its own. Copies of a result share it (not thread-safe).
  std::shared_ptr<CholeskySolver> solver;
};

class ModalAnalysis {
 public:
  explicit ModalAnalysis(const Model& model);  // assembles its own System (consistent mass)
  explicit ModalAnalysis(std::shared_ptr<const System> system);

  // prestress: a static state whose geometric stiffness is added (K + K_G). Throws
  // SingularModelError "prestress unstable (buckling)" when K + K_G - σM cannot be factorised or a
  // clearly negative eigenvalue appears; std::runtime_error when Lanczos does not converge; Cancelled when
  // options.cancelled returns true.
  // solver: factorised in place of a new one (e.g. the one the static preload used: the symbolic
  // analysis of the shared pattern and the factor's memory are reused); ends up in ModalResult::solver.
  ModalResult solve(const ModalOptions& options = {}, const StaticResult* prestress = nullptr,
                    std::shared_ptr<CholeskySolver> solver = nullptr) const;

  const System& system() const { return *system_; }

 private:
  std::shared_ptr<const System> system_;
};

}  // namespace seatpan::fe
