#include "seatpan/fe/analysis/block_lanczos.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "seatpan/fe/linear_solver.hpp"
#include "seatpan/fe/parallel_for.hpp"

namespace seatpan::fe {

namespace {

using Block = Eigen::MatrixXd;

// A column of a new block whose M-norm after the projection is below this fraction of its norm before is
// round-off: the basis already spans it (an invariant subspace, or the whole space). The threshold has to
// be near ε, not a "small" number: in shift-invert a legitimate new direction can be many orders smaller
// than the rest of the block (with rigid-body modes at θ = 1/|σ| = 1 and elastic ones at θ ~ 10⁻⁹, the
// elastic content of Op V is 10⁻⁹ of it), and dropping it would cut the Krylov space.
constexpr double dependent_column = 1e-13;
// Within a block, SVQB drops directions whose scaled Gram eigenvalue (a squared norm) is below this
// fraction of the largest, for the same reason set at the same level.
constexpr double dependent_direction = dependent_column * dependent_column;
// M-orthonormality the basis keeps. A block whose SVQB was better conditioned than `ill_conditioned`
// keeps it by construction (the amplification 1/sqrt(Λ_min) of what the projection left is below 10³);
// otherwise it is checked, and beyond it the block gets a second round of projection and SVQB.
constexpr double orthonormality = 1e-10;
constexpr double ill_conditioned = 1e-6;
// The residual of a Ritz pair cannot fall below about ε θ_max: every product with Op adds round-off of
// that size along the modes with the largest θ. With rigid-body modes (θ = 1/|σ|) far above the elastic
// ones (θ ~ 10⁻¹⁰ in the hex tests), that floor is 10⁻⁶ of an elastic θ, above any tolerance, and a basis
// grown past it only loses orthogonality. A pair at the floor is therefore accepted as converged as far
// as this method can tell; whether it is accurate enough is decided by the modal analysis's own residual
// check in K φ - λ M φ (for the free hex body of the tests it is not, 3·10⁻⁶ against 10⁻⁶, and the modal
// analysis hands over to Spectra's Lanczos). On the spine (no rigid-body modes, θ_max/θ ≤ 2·10³) the floor
// is below the tolerance and never decides.
constexpr double roundoff_floor = 100.0 * std::numeric_limits<double>::epsilon();

// Y = M X. M is symmetric with both triangles stored (SparseMatrix), so its compressed-column arrays read
// as compressed rows are M itself, and Eigen's row-major sparse times dense product streams M once for
// all columns of X (at the default mesh's blocks of 8-16 about 1.5× faster per column than the
// column-major product). Rows are independent, so they are split over the cores: the same result on any
// number of them.
Block mass_times(const SparseMatrix& M, const Block& X) {
  const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor, int>> rows(
      M.rows(), M.cols(), M.nonZeros(), M.outerIndexPtr(), M.innerIndexPtr(), M.valuePtr());
  Block Y(X.rows(), X.cols());
  const auto n = X.rows();
  const std::size_t parts = n < 20000 ? 1 : 2;  // a thread is worth it from about 1 ms of work
  parallel_for(
      parts,
      [&](std::size_t p) {
        const auto lo = n * static_cast<Eigen::Index>(p) / static_cast<Eigen::Index>(parts);
        const auto hi = n * static_cast<Eigen::Index>(p + 1) / static_cast<Eigen::Index>(parts);
        Y.middleRows(lo, hi - lo).noalias() = rows.middleRows(lo, hi - lo) * X;
      },
      parts, 1);
  return Y;
}

// Uniform numbers in [-1, 1) from splitmix64: a fixed, fully specified generator, so the start block -
// and with it every result - is the same on every run and platform.
Block random_block(Eigen::Index n, Eigen::Index b, std::uint64_t seed) {
  std::uint64_t s = 0x5EA7'9A11'2026'0000ULL + seed;
  Block X(n, b);
  for (Eigen::Index c = 0; c < b; ++c) {
    for (Eigen::Index i = 0; i < n; ++i) {
      s += 0x9E37'79B9'7F4A'7C15ULL;
      std::uint64_t z = s;
      z = (z ^ (z >> 30)) * 0xBF58'476D'1CE4'E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D0'49BB'1331'11EBULL;
      z ^= z >> 31;
      X(i, c) = static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
    }
  }
  return X;
}

// The M-orthonormal basis, block by block, with M times each block (kept so that every M-inner product
// with the basis is a dense product, not a sparse one).
struct Basis {
  std::vector<Block> V, MV;

  Eigen::Index columns() const {
    Eigen::Index k = 0;
    for (const auto& v : V) k += v.cols();
    return k;
  }
  // Vᵀ M W for the blocks from `first` on, all blocks stacked (rows of earlier blocks zero).
  Eigen::MatrixXd coefficients(const Block& W, std::size_t first = 0) const {
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(columns(), W.cols());
    Eigen::Index row = 0;
    for (std::size_t i = 0; i < V.size(); ++i) {
      if (i >= first) C.middleRows(row, V[i].cols()).noalias() = MV[i].transpose() * W;
      row += V[i].cols();
    }
    return C;
  }
  // One classical Gram-Schmidt pass in the M-inner product against the blocks from `first` on:
  // C = Vᵀ M W, W ← W - V C. Returns C.
  Eigen::MatrixXd project_out(Block& W, std::size_t first = 0) const {
    const Eigen::MatrixXd C = coefficients(W, first);
    Eigen::Index row = 0;
    for (std::size_t i = 0; i < V.size(); ++i) {
      if (i >= first) W.noalias() -= V[i] * C.middleRows(row, V[i].cols());
      row += V[i].cols();
    }
    return C;
  }
};

// W = V R with V M-orthonormal (SVQB: W D Q Λ^-1/2 from the eigenpairs Q, Λ of the scaled Gram matrix
// D Wᵀ M W D, D = diag(Wᵀ M W)^-1/2). Dependent directions are dropped, so V may have fewer columns than
// W; R then has as many rows as V has columns. `negligible[j]` marks columns already known to be zero.
struct Orthonormal {
  Block V, MV;
  Eigen::MatrixXd R;
  double conditioning = 1.0;  // smallest kept over largest Gram eigenvalue
};

Orthonormal svqb(const Block& W, const Block& MW, const std::vector<bool>& negligible) {
  const auto b = W.cols();
  Eigen::MatrixXd G = W.transpose() * MW;
  G = (0.5 * (G + G.transpose())).eval();
  Eigen::VectorXd d = Eigen::VectorXd::Zero(b), norm = Eigen::VectorXd::Zero(b);
  for (Eigen::Index j = 0; j < b; ++j) {
    if (!negligible[static_cast<std::size_t>(j)] && G(j, j) > 0.0) {
      norm[j] = std::sqrt(G(j, j));
      d[j] = 1.0 / norm[j];
    }
  }
  const Eigen::MatrixXd S = d.asDiagonal() * G * d.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(S);
  if (es.info() != Eigen::Success) throw std::runtime_error("block Lanczos: the Gram eigensolver failed");
  const Eigen::VectorXd& lambda = es.eigenvalues();
  const double largest = lambda.size() > 0 ? lambda.maxCoeff() : 0.0;
  std::vector<Eigen::Index> keep;
  for (Eigen::Index j = b - 1; j >= 0; --j) {
    if (largest > 0.0 && lambda[j] > dependent_direction * largest) keep.push_back(j);
  }
  const auto kept = static_cast<Eigen::Index>(keep.size());
  Eigen::MatrixXd T(b, kept);
  Eigen::MatrixXd R(kept, b);
  for (Eigen::Index c = 0; c < kept; ++c) {
    const auto j = keep[static_cast<std::size_t>(c)];
    T.col(c) = d.asDiagonal() * es.eigenvectors().col(j) / std::sqrt(lambda[j]);
    R.row(c) = std::sqrt(lambda[j]) * (es.eigenvectors().col(j).transpose() * norm.asDiagonal());
  }
  const double smallest = kept > 0 ? lambda[keep.back()] : largest;
  return {W * T, MW * T, R, largest > 0.0 ? smallest / largest : 1.0};
}

// M-orthonormalises W against the basis and within itself: W = V_basis C + V R. Two Gram-Schmidt passes
// ("twice is enough"), then SVQB; a block left short of orthonormal gets one more round, with M V
// recomputed rather than updated. For a Lanczos step (`krylov`) the first pass is against the last two
// blocks only: in exact arithmetic Op V_j lies in the span of V_j-1, V_j and the next block (H is block
// tridiagonal), so that pass removes nearly all of it, and the full second pass removes what round-off
// left. Streaming the whole basis once instead of twice is what the step costs besides its solve.
struct Expansion {
  Eigen::MatrixXd C;
  Orthonormal next;
};

Expansion expand(Block W, const Basis& basis, const SparseMatrix& M, bool krylov) {
  Expansion e;
  e.C = basis.project_out(W, krylov && basis.V.size() > 2 ? basis.V.size() - 2 : 0);
  Eigen::MatrixXd C = basis.project_out(W);
  e.C += C;
  Block MW = mass_times(M, W);
  // M-norms after the projection, and before the whole of it from Pythagoras: ‖W₀‖² = ‖C‖² + ‖W‖² (V
  // M-orthonormal).
  auto after = [&](Eigen::Index j) { return std::max(W.col(j).dot(MW.col(j)), 0.0); };
  // DGKS (Daniel, Gragg, Kaufman & Stewart 1976): a full pass that removed more than half of a column's
  // squared norm leaves round-off of the removed part behind, a relative error of ε‖removed‖/‖kept‖. In
  // shift-invert that part can be large: a converged mode with a large θ is amplified by every step. So
  // the pass is repeated (twice at most) until no column lost that much. M W is then recomputed, not
  // updated: an update would carry the round-off of the removed part into M V_next, which every later
  // inner product and the next solve use.
  for (int pass = 0; pass < 2; ++pass) {
    bool repeat = false;
    for (Eigen::Index j = 0; j < W.cols() && !repeat; ++j)
      repeat = after(j) < 0.5 * (C.col(j).squaredNorm() + after(j));
    if (!repeat) break;
    C = basis.project_out(W);
    e.C += C;
    MW = mass_times(M, W);
  }
  std::vector<bool> negligible(static_cast<std::size_t>(W.cols()));
  for (Eigen::Index j = 0; j < W.cols(); ++j) {
    const double before = e.C.col(j).squaredNorm() + after(j);
    negligible[static_cast<std::size_t>(j)] = after(j) <= dependent_column * dependent_column * before;
  }
  e.next = svqb(W, MW, negligible);
  const auto kept = e.next.V.cols();
  if (kept == 0 || e.next.conditioning > ill_conditioned) return e;
  const Eigen::MatrixXd G = e.next.V.transpose() * e.next.MV;
  const bool orthonormal =
      (G - Eigen::MatrixXd::Identity(kept, kept)).cwiseAbs().maxCoeff() <= orthonormality &&
      (basis.columns() == 0 || basis.coefficients(e.next.V).cwiseAbs().maxCoeff() <= orthonormality);
  if (orthonormal) return e;
  Block V = e.next.V;
  e.C += basis.project_out(V) * e.next.R;
  const Block MV = mass_times(M, V);
  Orthonormal again = svqb(V, MV, std::vector<bool>(static_cast<std::size_t>(kept), false));
  again.R = (again.R * e.next.R).eval();
  e.next = std::move(again);
  return e;
}

}  // namespace

BlockLanczosResult block_lanczos(const SparseMatrix& M, const CholeskySolver& solver, double sigma, int nev,
                                 const BlockLanczosOptions& options) {
  const Eigen::Index n = M.rows();
  if (M.cols() != n || !M.isCompressed())
    throw std::invalid_argument("block Lanczos: M must be square and compressed");
  if (solver.rows() != n)
    throw std::invalid_argument("block Lanczos: the solver's factor does not match M (" +
                                std::to_string(solver.rows()) + " rows, M has " + std::to_string(n) + ")");
  if (nev < 1 || nev > n)
    throw std::invalid_argument("block Lanczos: " + std::to_string(nev) + " eigenpairs asked of " +
                                std::to_string(n) + " dofs");
  if (options.block_size < 1) throw std::invalid_argument("block Lanczos: block_size must be at least 1");
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
    throw std::invalid_argument("block Lanczos: tolerance must be a positive number");
  if (options.max_basis < 0) throw std::invalid_argument("block Lanczos: max_basis must be >= 0");
  if (!std::isfinite(sigma)) throw std::invalid_argument("block Lanczos: the shift is not finite");

  const Eigen::Index b = std::min<Eigen::Index>(options.block_size, n);
  const Eigen::Index cap = options.max_basis > 0
                               ? std::min<Eigen::Index>(options.max_basis, n)
                               : std::min<Eigen::Index>(n, std::max<Eigen::Index>(8 * nev, nev + 16 * b));
  if (cap < nev)
    throw std::invalid_argument("block Lanczos: max_basis " + std::to_string(cap) + " is below the " +
                                std::to_string(nev) + " eigenpairs asked for");

  Basis basis;
  auto start = [&](std::uint64_t seed) {
    Block X = random_block(n, std::min<Eigen::Index>(b, cap - basis.columns()), seed);
    return expand(std::move(X), basis, M, false).next;
  };
  {
    Orthonormal first = start(0);
    basis.V.push_back(std::move(first.V));
    basis.MV.push_back(std::move(first.MV));
  }
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(cap, cap);
  Eigen::Index k = 0;  // basis columns whose image under Op is in H
  BlockLanczosResult out;
  for (int step = 1;; ++step) {
    if (options.cancelled && options.cancelled())
      throw Cancelled(
          fmt::format("cancelled inside an evaluation, in the modal analysis (block Lanczos step {})", step));
    const Eigen::Index bj = basis.V.back().cols();
    Expansion e = expand(solver.solve(basis.MV.back()), basis, M, true);  // Op V_j = (K - σM)⁻¹ M V_j
    H.block(0, k, k + bj, bj) = e.C;
    k += bj;
    Orthonormal& next = e.next;
    if (next.V.cols() > 0 && k + next.V.cols() <= cap) H.block(k, k - bj, next.V.cols(), bj) = next.R;

    if (k >= nev) {
      const Eigen::MatrixXd Hs = 0.5 * (H.topLeftCorner(k, k) + H.topLeftCorner(k, k).transpose());
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Hs);
      if (es.info() != Eigen::Success) throw std::runtime_error("block Lanczos: the Ritz eigensolver failed");
      bool converged = true;
      const double floor = roundoff_floor * es.eigenvalues()[k - 1];
      for (Eigen::Index i = k - nev; i < k && converged; ++i) {
        const double theta = es.eigenvalues()[i];
        const double residual = next.V.cols() > 0 ? (next.R * es.eigenvectors().col(i).tail(bj)).norm() : 0.0;
        converged = theta > 0.0 && residual <= std::max(options.tolerance * theta, floor);
      }
      if (converged) {
        out.steps = step;
        out.basis = static_cast<int>(k);
        out.values.resize(nev);
        out.vectors = Eigen::MatrixXd::Zero(n, nev);
        // Largest θ first (lowest λ): the last nev Ritz vectors of H in reverse order.
        const Eigen::MatrixXd S = es.eigenvectors().rightCols(nev).rowwise().reverse();
        for (int c = 0; c < nev; ++c) out.values[c] = sigma + 1.0 / es.eigenvalues()[k - 1 - c];
        Eigen::Index row = 0;
        for (const auto& v : basis.V) {
          out.vectors.noalias() += v * S.middleRows(row, v.cols());
          row += v.cols();
        }
        return out;
      }
    }
    // An empty next block means the basis spans an invariant subspace: continue from a fresh random block
    // orthogonal to it (no coupling to the previous block in H).
    if (next.V.cols() == 0 && k < cap) next = start(static_cast<std::uint64_t>(step));
    if (next.V.cols() == 0 || k + next.V.cols() > cap) {
      throw std::runtime_error(fmt::format(
          "block Lanczos: {} eigenpairs did not converge in a basis of {} vectors (block {}, tolerance {:g})",
          nev, k, b, options.tolerance));
    }
    basis.V.push_back(std::move(next.V));
    basis.MV.push_back(std::move(next.MV));
  }
}

}  // namespace seatpan::fe
