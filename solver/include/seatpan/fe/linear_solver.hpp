#pragma once
// Sparse direct solvers behind one small interface: analyse the pattern once, factor many times.
//  - CholeskySolver: CHOLMOD supernodal LLᵀ for symmetric positive definite K, K - sigma M (static,
//    shift-invert, residual correction). Failure to factor means the model is singular or unstable;
//    the error names the dof (node and component) where the factorisation broke down.
//  - ComplexLuSolver: UMFPACK LU of complex K + i omega C - omega² M for the direct harmonic solve.
#include <Eigen/Sparse>
#include <complex>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace seatpan::fe {

// Thrown when a matrix that must be positive definite is not: unconstrained rigid-body motion, or a
// buckling prestress. The message says which.
struct SingularModelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CholeskySolver {
 public:
  // describe(i) names dof i of the matrix for error messages (e.g. "node 12 uz"); may be empty.
  explicit CholeskySolver(std::function<std::string(Eigen::Index)> describe = {});
  ~CholeskySolver();
  CholeskySolver(CholeskySolver&&) noexcept;
  CholeskySolver& operator=(CholeskySolver&&) noexcept;

  // Symbolic, once per pattern. The fill-reducing ordering (the better of AMD and nested dissection) is
  // remembered per pattern for the process, so a later analysis of the same pattern - the next angle of a
  // sweep - skips the search and yields the same factor.
  void analyze(const Eigen::SparseMatrix<double>& A);
  // Numeric factorisation; analyzes first if needed. Throws SingularModelError with `context` (e.g.
  // "static analysis") in the message, naming the failing dof, when A is not positive definite, or -
  // with check_conditioning - numerically singular (CHOLMOD rcond, a pivot ratio, below 1e-12; the
  // message then names the dof that moves most freely). Shift-invert operators K - σM are positive
  // definite by construction and skip that check.
  void factorize(const Eigen::SparseMatrix<double>& A, const std::string& context,
                 bool check_conditioning = true);
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
  Eigen::Index rows() const;
  // Entries of the factor L as predicted by the symbolic analysis (CHOLMOD's lnz); 8 bytes each. Lets a
  // caller (the benchmarks) tell how much memory a factorisation will need before it runs. 0 before analyze.
  double factor_nonzeros() const;

  // What this solver has done so far, for the benchmarks' breakdown of an evaluation (wall time, seconds).
  struct Stats {
    int analyses = 0, factorisations = 0, solves = 0;  // a solve with k right-hand sides counts k
    int reused_orderings = 0;                          // analyses that found their ordering remembered
    double analyse_s = 0.0, factorise_s = 0.0, solve_s = 0.0;
  };
  const Stats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class ComplexLuSolver {
 public:
  ComplexLuSolver();
  ~ComplexLuSolver();
  ComplexLuSolver(ComplexLuSolver&&) noexcept;
  ComplexLuSolver& operator=(ComplexLuSolver&&) noexcept;

  void analyze(const Eigen::SparseMatrix<std::complex<double>>& A);
  // Throws SingularModelError with `context` when UMFPACK reports a singular matrix.
  void factorize(const Eigen::SparseMatrix<std::complex<double>>& A, const std::string& context);
  Eigen::VectorXcd solve(const Eigen::VectorXcd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace seatpan::fe
