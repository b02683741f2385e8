// Block shift-invert Lanczos (block_lanczos.hpp) against closed forms, repeated eigenvalues, the
// single-vector Lanczos path, and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "hex_models.hpp"
#include "models.hpp"
#include "seatpan/fe/analysis/block_lanczos.hpp"
#include "seatpan/fe/analysis/modal_analysis.hpp"
#include "seatpan/fe/linear_solver.hpp"

using namespace seatpan::fe;
using namespace seatpan::fe::test;

namespace {

// `copies` uncoupled fixed-free chains of n unit masses on unit springs, as one block-diagonal problem:
// every chain eigenvalue (models.hpp, chain_omega) has multiplicity `copies`.
struct Chains {
  SparseMatrix K, M;
};

Chains chains(int n, int copies, double k, double m) {
  std::vector<Eigen::Triplet<double>> tk, tm;
  for (int c = 0; c < copies; ++c) {
    for (int i = 0; i < n; ++i) {
      const int d = c * n + i;
      tk.emplace_back(d, d, i + 1 < n ? 2 * k : k);  // the last mass hangs on one spring only
      if (i + 1 < n) {
        tk.emplace_back(d, d + 1, -k);
        tk.emplace_back(d + 1, d, -k);
      }
      tm.emplace_back(d, d, m);
    }
  }
  Chains s{SparseMatrix(n * copies, n * copies), SparseMatrix(n * copies, n * copies)};
  s.K.setFromTriplets(tk.begin(), tk.end());
  s.M.setFromTriplets(tm.begin(), tm.end());
  s.K.makeCompressed();
  s.M.makeCompressed();
  return s;
}

CholeskySolver factorised(const SparseMatrix& K, const SparseMatrix& M, double sigma) {
  CholeskySolver solver;
  solver.factorize(SparseMatrix(K - sigma * M), "test", false);
  return solver;
}

}  // namespace

// One chain of 400 masses: the lowest 20 eigenvalues against the closed form, 1e-9 relative, for block
// sizes from 1 (plain Lanczos with full re-orthogonalisation) to 16; the vectors M-orthonormal to 1e-10.
TEST(BlockLanczos, ChainMatchesClosedFormForEveryBlockSize) {
  const double k = 50.0, m = 0.01;
  const int n = 400, nev = 20;
  const Chains s = chains(n, 1, k, m);
  const double sigma = -1.0;
  const CholeskySolver solver = factorised(s.K, s.M, sigma);
  for (const int b : {1, 3, 8, 16}) {
    const BlockLanczosResult r = block_lanczos(s.M, solver, sigma, nev, {.block_size = b});
    ASSERT_EQ(r.values.size(), nev) << "block " << b;
    for (int j = 0; j < nev; ++j) {
      const double exact = std::pow(chain_omega(j + 1, n, k, m), 2);
      EXPECT_NEAR(r.values[j], exact, 1e-9 * exact) << "block " << b << ", mode " << j + 1;
    }
    const Eigen::MatrixXd G = r.vectors.transpose() * s.M * r.vectors;
    EXPECT_LT((G - Eigen::MatrixXd::Identity(nev, nev)).cwiseAbs().maxCoeff(), 1e-10) << "block " << b;
    EXPECT_EQ(r.basis % b == 0 || r.basis == n, true);
  }
}

// Three identical uncoupled chains: every eigenvalue is triple (an exact multiplicity, as symmetric
// models have). A block of 4 finds all three copies of each, and each vector is an eigenvector:
// K x = λ M x to 1e-9 of ‖K x‖. (With a block of 1 the same test passes too, after more steps: round-off
// seeds the other copies, and full re-orthogonalisation keeps them.)
TEST(BlockLanczos, TripleEigenvaluesAreAllFound) {
  const double k = 2.0, m = 1.0;
  const int n = 150, copies = 3, distinct = 5;
  const Chains s = chains(n, copies, k, m);
  const double sigma = -1e-3;
  const CholeskySolver solver = factorised(s.K, s.M, sigma);
  const BlockLanczosResult r = block_lanczos(s.M, solver, sigma, copies * distinct, {.block_size = 4});
  for (int j = 0; j < copies * distinct; ++j) {
    const double exact = std::pow(chain_omega(j / copies + 1, n, k, m), 2);
    EXPECT_NEAR(r.values[j], exact, 1e-9 * exact) << "eigenvalue " << j + 1;
    const Eigen::VectorXd x = r.vectors.col(j);
    const Eigen::VectorXd Kx = s.K * x;
    EXPECT_LT((Kx - r.values[j] * (s.M * x)).norm(), 1e-9 * Kx.norm()) << "eigenvalue " << j + 1;
  }
}

// The same result on every run: the start block comes from a fixed-seed generator.
TEST(BlockLanczos, Deterministic) {
  const Chains s = chains(200, 1, 1.0, 1.0);
  const CholeskySolver solver = factorised(s.K, s.M, -1e-3);
  const auto a = block_lanczos(s.M, solver, -1e-3, 6, {.block_size = 4});
  const auto b = block_lanczos(s.M, solver, -1e-3, 6, {.block_size = 4});
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.vectors, b.vectors);
}

TEST(BlockLanczos, RejectsBadInputAndReportsACapReached) {
  const Chains s = chains(100, 1, 1.0, 1.0);
  const CholeskySolver solver = factorised(s.K, s.M, -1e-3);
  EXPECT_THROW(block_lanczos(s.M, solver, -1e-3, 0), std::invalid_argument);
  EXPECT_THROW(block_lanczos(s.M, solver, -1e-3, 101), std::invalid_argument);
  EXPECT_THROW(block_lanczos(s.M, solver, -1e-3, 4, {.block_size = 0}), std::invalid_argument);
  EXPECT_THROW(block_lanczos(s.M, solver, -1e-3, 4, {.tolerance = 0.0}), std::invalid_argument);
  EXPECT_THROW(block_lanczos(s.M, solver, -1e-3, 4, {.max_basis = 3}), std::invalid_argument);
  const Chains other = chains(50, 1, 1.0, 1.0);
  EXPECT_THROW(block_lanczos(other.M, solver, -1e-3, 4), std::invalid_argument);
  try {
    block_lanczos(s.M, solver, -1e-3, 10, {.block_size = 2, .max_basis = 12});
    FAIL() << "a basis of 12 cannot hold 10 converged pairs of a 100-mass chain";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos) << e.what();
  }
}

// ModalAnalysis: block Lanczos (the default) and Spectra's Lanczos give the same modes of a 300-mass
// chain model (frequencies 1e-10, effective masses 1e-8), and the result says which one ran.
TEST(BlockLanczos, ModalAnalysisAgreesWithSpectra) {
  const Model model = spring_chain(300, 50.0, 0.01);
  const ModalResult block = ModalAnalysis(model).solve({.count = 12});
  const ModalResult single = ModalAnalysis(model).solve({.count = 12, .eigensolver = Eigensolver::lanczos});
  EXPECT_EQ(block.eigensolver, "block-lanczos");
  EXPECT_EQ(single.eigensolver, "lanczos");
  ASSERT_EQ(block.frequencies_hz.size(), single.frequencies_hz.size());
  for (std::size_t j = 0; j < block.frequencies_hz.size(); ++j) {
    EXPECT_NEAR(block.frequencies_hz[j], single.frequencies_hz[j], 1e-10 * single.frequencies_hz[j]);
    const auto r = static_cast<Eigen::Index>(j);
    EXPECT_NEAR(block.effective_mass(r, 2), single.effective_mass(r, 2), 1e-8 * single.total_mass.z());
  }
}

// A free body has six rigid-body modes at θ = 1/|σ| far above its elastic ones; block Lanczos cannot
// certify the elastic pairs there (block_lanczos.cpp, roundoff_floor) and the modal analysis falls back
// to Spectra on the same factor. The result is still right, and says so.
TEST(BlockLanczos, FallbackToSpectraIsReported) {
  const Model model = box(3, 2, 2, 30.0, 20.0, 20.0, Material::isotropic("m", 1000.0, 0.3, 1e-9));
  const ModalResult r = ModalAnalysis(model).solve({.count = 8});
  EXPECT_EQ(r.eigensolver.rfind("lanczos (block Lanczos: ", 0), 0u) << r.eigensolver;
  for (int j = 0; j < 6; ++j) EXPECT_LT(std::abs(r.eigenvalues[j]), 1e-8 * r.eigenvalues[6]);
}

// Cancellation: the check is polled at every block step, so block Lanczos stops at the step where it first
// returns true; ModalAnalysis lets that Cancelled through (it is not a convergence failure, so Spectra
// does not take over) and, polled before its factorisation, stops there when cancelled from the start.
TEST(BlockLanczos, CancelCheckStopsAtTheNextBlockStep) {
  const double k = 50.0, m = 0.01;
  const Chains s = chains(400, 1, k, m);
  const CholeskySolver solver = factorised(s.K, s.M, -1.0);
  int polls = 0;
  const BlockLanczosResult full =
      block_lanczos(s.M, solver, -1.0, 20, {.block_size = 4, .cancelled = [&] { return ++polls < 0; }});
  EXPECT_EQ(polls, full.steps);  // one poll per block step
  ASSERT_GE(full.steps, 3);
  polls = 0;
  try {
    block_lanczos(s.M, solver, -1.0, 20, {.block_size = 4, .cancelled = [&] { return ++polls == 3; }});
    FAIL() << "expected Cancelled";
  } catch (const Cancelled& e) {
    EXPECT_EQ(polls, 3);
    EXPECT_NE(std::string(e.what()).find("block Lanczos step 3"), std::string::npos) << e.what();
  }

  const Model model = spring_chain(300, 50.0, 0.01);
  int modal_polls = 0;
  const auto at = [&](int n) { return [&modal_polls, n] { return ++modal_polls == n; }; };
  ModalAnalysis(model).solve({.count = 12, .cancelled = [&] { return ++modal_polls < 0; }});
  const int total = modal_polls;
  ASSERT_GE(total, 4);  // before, after K_G, the block steps, before the mode checks
  for (const int n : {1, 2, total / 2, total}) {
    modal_polls = 0;
    EXPECT_THROW(ModalAnalysis(model).solve({.count = 12, .cancelled = at(n)}), Cancelled) << "poll " << n;
    EXPECT_EQ(modal_polls, n);
  }
}
