#pragma once
// Block shift-invert Lanczos for the lowest eigenpairs of K φ = λ M φ (K symmetric, K - σM positive
// definite, M symmetric positive semi-definite).
//
// Why a block method: on the spine model a solve with the CHOLMOD factor is memory-bound (it streams the
// 140 MB factor twice), so a block of 16 right-hand sides costs about four single solves
// (docs/performance.md, "Session 7"). The method builds an M-orthonormal basis V of the block Krylov
// space of the operator Op = (K - σM)⁻¹ M, whose eigenvalues θ = 1/(λ - σ) are largest for the lowest λ,
// with full re-orthogonalisation (classical Gram-Schmidt twice, then SVQB within the block: Stathopoulos
// & Wu 2002, SIAM J Sci Comput 23:2165), and extracts Ritz pairs of H = Vᵀ M Op V. There is no restart:
// the basis grows by a block per step until every wanted Ritz pair has converged, or up to a cap.
//
// Convergence of a Ritz pair (θ, x = V s): the block Arnoldi relation Op V = V H + V_next R E_lastᵀ gives
// its residual ‖Op x - θ x‖_M = ‖R s_last‖ exactly, with no further products; a pair is accepted when
// that is below tolerance · θ, the criterion Spectra (the single-vector path) applies to the same
// operator, or below the round-off floor 100 ε θ_max (block_lanczos.cpp says why). The caller checks
// the pairs in K φ - λ M φ (ModalAnalysis does).
#include <Eigen/Core>

#include "seatpan/fe/assembler.hpp"
#include "seatpan/fe/cancellation.hpp"

namespace seatpan::fe {

class CholeskySolver;

struct BlockLanczosOptions {
  int block_size = 16;
  double tolerance = 1e-10;
  // Largest basis (columns) before giving up; 0: min(n, max(8 nev, nev + 16 block_size)).
  int max_basis = 0;
  // Polled before every block step (a block solve with the factor): Cancelled when it returns true.
  CancelCheck cancelled{};
};

struct BlockLanczosResult {
  Eigen::VectorXd values;   // λ, ascending (the lowest nev)
  Eigen::MatrixXd vectors;  // n x nev, M-orthonormal
  int steps = 0;            // block steps: one block solve with the factor and one product with M each
  int basis = 0;            // columns of the final basis
};

// `solver` holds the factor of K - sigma·M (sigma below the lowest eigenvalue). Deterministic: the start
// block comes from a fixed-seed generator. Throws std::invalid_argument for nev < 1 or nev > n, or a bad
// option; std::runtime_error when the basis cap is reached before nev pairs converge; Cancelled when
// options.cancelled returns true.
BlockLanczosResult block_lanczos(const SparseMatrix& M, const CholeskySolver& solver, double sigma, int nev,
                                 const BlockLanczosOptions& options = {});

}  // namespace seatpan::fe
