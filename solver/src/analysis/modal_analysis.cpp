#include "seatpan/fe/analysis/modal_analysis.hpp"

#include <Spectra/SymGEigsShiftSolver.h>
#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "seatpan/fe/analysis/block_lanczos.hpp"
#include "seatpan/fe/analysis/geometric_stiffness.hpp"
#include "seatpan/fe/linear_solver.hpp"
#include "seatpan/fe/parallel_for.hpp"

namespace seatpan::fe {

namespace {

// Below this eigenvalue ((rad/s)², i.e. |f| ≈ 1 mHz) a mode is a rigid-body mode, not a buckling mode:
// Lanczos returns rigid-body eigenvalues as round-off around zero of either sign.
constexpr double rigid_body_eigenvalue = 4e-5;

std::string unstable(const std::string& why) { return "prestress unstable (buckling): " + why; }

// Factorises K - σM on `solver`. K and M share the Assembler's pattern, so K - σM is a value-array
// operation and the symbolic analysis is done once for any shift.
void factorize_shifted(const SparseMatrix& K, const SparseMatrix& M, double sigma, CholeskySolver& solver) {
  SparseMatrix A = K;
  for (Eigen::Index k = 0; k < A.nonZeros(); ++k) A.valuePtr()[k] -= sigma * M.valuePtr()[k];
  try {
    solver.factorize(A, "modal analysis (K - σM)", false);
  } catch (const SingularModelError& e) {
    throw SingularModelError(unstable(std::string("an eigenvalue lies below the shift; ") + e.what()));
  }
}

// y = (K - σM)⁻¹ x with CHOLMOD, for Spectra. `factorised_at`: the shift the solver already holds the
// factor of (NaN: none), so that a fallback after block Lanczos does not factorise again.
class ShiftInvert {
 public:
  using Scalar = double;
  ShiftInvert(const SparseMatrix& K, const SparseMatrix& M, CholeskySolver& solver, double factorised_at)
      : K_(K), M_(M), solver_(solver), factorised_at_(factorised_at) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    if (sigma != factorised_at_) factorize_shifted(K_, M_, sigma, solver_);
    factorised_at_ = sigma;
  }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<Eigen::VectorXd>(y, rows()) =
        solver_.solve(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(x, rows())));
  }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  CholeskySolver& solver_;
  double factorised_at_;
};

// y = M x for Spectra's B-inner products. Its Lanczos step asks for M f twice for the same residual f
// (norm(f), then Vᵀ M f in the orthogonality test, again after each re-orthogonalisation): the last
// product is kept and returned, bit for bit, when the same x comes again. M has both triangles stored,
// so the plain product is used (Spectra's SparseSymMatProd reads one triangle, about twice as slowly).
class MassProduct {
 public:
  using Scalar = double;
  explicit MassProduct(const fe::SparseMatrix& M) : M_(M), last_x_(M.rows()), last_y_(M.rows()) {}
  Eigen::Index rows() const { return M_.rows(); }
  Eigen::Index cols() const { return M_.cols(); }
  void perform_op(const double* x, double* y) const {
    const auto n = static_cast<std::size_t>(rows());
    if (!valid_ || std::memcmp(x, last_x_.data(), n * sizeof(double)) != 0) {
      last_y_.noalias() = M_ * Eigen::Map<const Eigen::VectorXd>(x, rows());
      std::copy(x, x + n, last_x_.data());
      valid_ = true;
    }
    std::copy(last_y_.data(), last_y_.data() + n, y);
  }

 private:
  const fe::SparseMatrix& M_;
  mutable Eigen::VectorXd last_x_, last_y_;
  mutable bool valid_ = false;
};

struct Eigenpairs {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
};

// Dense shift-invert for systems too small for Lanczos: L Lᵀ = K - σM, the symmetric C = L⁻¹ M L⁻ᵀ has
// eigenvalues ν = 1/(λ - σ). Works with a singular M (massless dofs give ν = 0, dropped).
Eigenpairs dense_eigenpairs(const SparseMatrix& K, const SparseMatrix& M, double sigma, int count) {
  const Eigen::MatrixXd Md = Eigen::MatrixXd(M);
  const Eigen::MatrixXd A = Eigen::MatrixXd(K) - sigma * Md;
  const Eigen::LLT<Eigen::MatrixXd> llt(A);
  if (llt.info() != Eigen::Success) throw SingularModelError(unstable("K - σM is not positive definite"));
  const auto L = llt.matrixL();
  Eigen::MatrixXd C = L.solve(Md);
  C = L.solve(C.transpose()).eval();
  C = 0.5 * (C + C.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C);
  if (es.info() != Eigen::Success) throw std::runtime_error("modal analysis: dense eigensolver failed");
  // Largest ν = lowest λ; ν ascending in es, so walk from the end.
  const Eigen::Index n = C.rows();
  const double nu_max = std::max(es.eigenvalues()[n - 1], 0.0);
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = n - 1; i >= 0 && static_cast<int>(keep.size()) < count; --i) {
    if (es.eigenvalues()[i] > 1e-12 * nu_max) keep.push_back(i);
  }
  Eigenpairs p;
  p.values.resize(static_cast<Eigen::Index>(keep.size()));
  p.vectors.resize(n, static_cast<Eigen::Index>(keep.size()));
  for (std::size_t j = 0; j < keep.size(); ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    p.values[jj] = sigma + 1.0 / es.eigenvalues()[keep[j]];
    p.vectors.col(jj) = llt.matrixU().solve(es.eigenvectors().col(keep[j]));
  }
  return p;
}

Eigenpairs lanczos_eigenpairs(const SparseMatrix& K, const SparseMatrix& M, CholeskySolver& solver,
                              const ModalOptions& o, int nev,
                              double factorised_at = std::numeric_limits<double>::quiet_NaN()) {
  const auto n = K.rows();
  const auto ncv = static_cast<Eigen::Index>(std::min<Eigen::Index>(n, std::max(2 * nev + 1, nev + 20)));
  ShiftInvert op(K, M, solver, factorised_at);
  MassProduct Bop(M);
  Spectra::SymGEigsShiftSolver<ShiftInvert, MassProduct, Spectra::GEigsMode::ShiftInvert> es(op, Bop, nev,
                                                                                             ncv, o.shift);
  es.init();
  const auto converged = es.compute(Spectra::SortRule::LargestMagn, o.max_iterations, o.tolerance,
                                    Spectra::SortRule::SmallestAlge);
  if (es.info() != Spectra::CompInfo::Successful) {
    throw std::runtime_error("modal analysis: Lanczos converged " + std::to_string(converged) + " of " +
                             std::to_string(nev) + " eigenpairs in " + std::to_string(o.max_iterations) +
                             " iterations (tolerance " + fmt::format("{:g}", o.tolerance) + ")");
  }
  return {es.eigenvalues(), es.eigenvectors()};
}

Eigenpairs block_eigenpairs(const SparseMatrix& K, const SparseMatrix& M, CholeskySolver& solver,
                            const ModalOptions& o, int nev) {
  factorize_shifted(K, M, o.shift, solver);
  auto r = block_lanczos(M, solver, o.shift, nev,
                         {.block_size = o.block_size, .tolerance = o.tolerance, .cancelled = o.cancelled});
  return {std::move(r.values), std::move(r.vectors)};
}

// Mass-normalises the modes (largest component positive, a deterministic sign) and checks each pair's
// residual; returns the frequencies. Throws SingularModelError for a clearly negative eigenvalue (buckling)
// and std::runtime_error for a pair that did not converge.
std::vector<double> normalise_and_check(const Eigen::VectorXd& eigenvalues, Eigen::MatrixXd& modes,
                                        const SparseMatrix& K, const SparseMatrix& M) {
  double stiffness_scale = 0.0;
  for (Eigen::Index c = 0; c < K.outerSize(); ++c)
    stiffness_scale = std::max(stiffness_scale, std::abs(K.coeff(c, c)));
  // M Φ and K Φ for all modes in one pass over each matrix (a product per mode would stream the 45 MB
  // matrices 2m times at the default mesh), the two products on two threads (each product runs on one
  // thread, so its result does not depend on which).
  Eigen::MatrixXd MPhi, KPhi;
  parallel_for(
      2,
      [&](std::size_t i) {
        if (i == 0)
          MPhi = M * modes;
        else
          KPhi = K * modes;
      },
      2, 1);
  std::vector<double> frequencies_hz;
  for (Eigen::Index j = 0; j < modes.cols(); ++j) {
    const double lambda = eigenvalues[j];
    if (lambda < -rigid_body_eigenvalue) {
      throw SingularModelError(unstable("mode " + std::to_string(j + 1) + " has the negative eigenvalue " +
                                        std::to_string(lambda) + " (rad/s)²"));
    }
    auto phi = modes.col(j);
    const double mass = phi.dot(MPhi.col(j));
    if (!(mass > 0.0) || !std::isfinite(mass)) {
      throw std::runtime_error("modal analysis: mode " + std::to_string(j + 1) + " has no mass");
    }
    double scale = 1.0 / std::sqrt(mass);
    Eigen::Index imax = 0;
    phi.cwiseAbs().maxCoeff(&imax);
    if (phi[imax] < 0) scale = -scale;
    phi *= scale;
    // Residual check guards the eigensolvers (Spectra 1.0.1 has known restart issues, spectra#159):
    // relative to the mode's own forces, or - for rigid-body modes, whose forces are round-off - to
    // the stiffness scale of the model.
    const Eigen::VectorXd Mphi = scale * MPhi.col(j);
    const Eigen::VectorXd Kphi = scale * KPhi.col(j);
    const double residual = (Kphi - lambda * Mphi).norm();
    const double own = std::max(Kphi.norm(), std::abs(lambda) * Mphi.norm());
    if (residual > 1e-6 * own && residual > 1e-10 * stiffness_scale * phi.norm()) {
      throw std::runtime_error("modal analysis: mode " + std::to_string(j + 1) +
                               " did not converge (residual " +
                               std::to_string(residual / std::max(own, 1e-300)) + ")");
    }
    frequencies_hz.push_back(std::sqrt(std::max(lambda, 0.0)) / (2.0 * std::numbers::pi));
  }
  return frequencies_hz;
}

}  // namespace

ModalAnalysis::ModalAnalysis(const Model& model) : system_(std::make_shared<const System>(model)) {}
ModalAnalysis::ModalAnalysis(std::shared_ptr<const System> system) : system_(std::move(system)) {
  if (!system_) throw std::invalid_argument("ModalAnalysis: null system");
}

ModalResult ModalAnalysis::solve(const ModalOptions& options, const StaticResult* prestress,
                                 std::shared_ptr<CholeskySolver> solver) const {
  const System& system = *system_;
  if (options.count < 1) throw std::invalid_argument("modal analysis: count must be at least 1");
  if (!(options.shift < 0.0) || !std::isfinite(options.shift)) {
    throw std::invalid_argument("modal analysis: the shift must be negative (below every eigenvalue)");
  }
  const auto n = static_cast<Eigen::Index>(system.size());
  if (n == 0) throw SingularModelError("modal analysis: the model has no free dofs");

  throw_if_cancelled(options.cancelled, "before the modal analysis");
  auto K = std::make_shared<const SparseMatrix>(effective_stiffness(system, prestress));
  throw_if_cancelled(options.cancelled, "in the modal analysis (after the geometric stiffness)");
  const SparseMatrix& M = system.M();
  const int count = static_cast<int>(std::min<Eigen::Index>(options.count, n));
  const int wanted = count + std::max(options.extra, 0);

  const bool dense = n <= 2 * static_cast<Eigen::Index>(wanted) + 1;
  if (!dense && !solver)
    solver = std::make_shared<CholeskySolver>([sys = system_](Eigen::Index q) { return sys->describe_q(q); });
  ModalResult r;
  r.dofs = system.size();
  r.prestressed = prestress != nullptr;
  r.stiffness = K;
  const auto finish = [&](Eigenpairs pairs, std::string eigensolver) {
    throw_if_cancelled(options.cancelled, "in the modal analysis (before the mode checks)");
    const auto m = std::min<Eigen::Index>(count, pairs.values.size());
    r.eigenvalues = pairs.values.head(m);
    r.modes = pairs.vectors.leftCols(m);
    r.frequencies_hz = normalise_and_check(r.eigenvalues, r.modes, *K, M);
    r.eigensolver = std::move(eigensolver);
  };
  if (dense) {
    finish(dense_eigenpairs(*K, M, options.shift, count), "dense");
  } else if (options.eigensolver == Eigensolver::lanczos) {
    finish(lanczos_eigenpairs(*K, M, *solver, options, wanted), "lanczos");
  } else {
    // Block Lanczos certifies its own convergence and the residual check below verifies every pair; if
    // either fails (so far only seen on small free-floating test bodies, whose rigid-body modes at
    // θ = 1/|σ| dwarf the elastic ones), Spectra's Lanczos takes over on the same factor. Buckling
    // (SingularModelError) is a verdict on the model, not a convergence failure: it is not retried.
    try {
      finish(block_eigenpairs(*K, M, *solver, options, wanted), "block-lanczos");
    } catch (const SingularModelError&) {
      throw;
    } catch (const Cancelled&) {
      throw;  // not a convergence failure either
    } catch (const std::runtime_error& e) {
      finish(lanczos_eigenpairs(*K, M, *solver, options, wanted, options.shift),
             std::string("lanczos (block Lanczos: ") + e.what() + ")");
    }
  }
  if (!dense) r.solver = std::move(solver);
  const auto m = r.modes.cols();

  r.participation.resize(m, 3);
  r.effective_mass.resize(m, 3);
  for (int d = 0; d < 3; ++d) {
    const Eigen::VectorXd Mr = M * system.rigid_translation(Vec3::Unit(d));
    r.participation.col(d) = r.modes.transpose() * Mr;
    r.effective_mass.col(d) = r.participation.col(d).cwiseAbs2();
    r.total_mass[d] = system.rigid_translation(Vec3::Unit(d)).dot(Mr);
  }
  if (options.shapes) {
    r.shapes.resize(3 * static_cast<Eigen::Index>(system.dofs().node_count()), m);
    for (Eigen::Index j = 0; j < m; ++j)
      r.shapes.col(j) = system.nodal_translations(system.expand(Eigen::VectorXd(r.modes.col(j))));
  }
  return r;
}

}  // namespace seatpan::fe
