// The fill-reducing ordering that CholeskySolver remembers per pattern (linear_solver.cpp, OrderingMemo):
// a second analysis of the same pattern reuses it, and the factor - so every solution - is the one the
// search would have given, bit for bit; another pattern of the same size is not handed the ordering.
#include <gtest/gtest.h>

#include <Eigen/Sparse>
#include <thread>
#include <vector>

#include "seatpan/fe/linear_solver.hpp"

namespace {

using seatpan::fe::CholeskySolver;
using SparseMatrix = Eigen::SparseMatrix<double>;

// A grounded nx × ny × nz grid Laplacian with a few long-range couplings (`extra`, unique to each test,
// so no other test in this process has analysed the same pattern). `scale` changes the values only.
SparseMatrix grid(int nx, int ny, int nz, const std::vector<std::pair<int, int>>& extra, double scale) {
  const int n = nx * ny * nz;
  auto id = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };
  std::vector<Eigen::Triplet<double>> t;
  auto spring = [&](int a, int b, double c) {
    t.emplace_back(a, a, c);
    t.emplace_back(b, b, c);
    t.emplace_back(a, b, -c);
    t.emplace_back(b, a, -c);
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int a = id(i, j, k);
        const double c = scale * (1.0 + 0.01 * (a % 7));
        if (i + 1 < nx) spring(a, id(i + 1, j, k), c);
        if (j + 1 < ny) spring(a, id(i, j + 1, k), c);
        if (k + 1 < nz) spring(a, id(i, j, k + 1), c);
        t.emplace_back(a, a, 1e-3 * scale);  // grounded: positive definite
      }
  for (const auto& [a, b] : extra) spring(a, b, 0.5 * scale);
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

Eigen::VectorXd load(Eigen::Index n) {
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) b[i] = 1.0 + 0.37 * static_cast<double>(i % 11) - 0.05 * (i % 3);
  return b;
}

TEST(CholeskyOrdering, ASecondAnalysisOfThePatternReusesTheOrderingAndGivesTheSameFactorBitForBit) {
  struct Grid {
    int nx, ny, nz;
    std::vector<std::pair<int, int>> extra;
  };
  // A 3-D and a 2-D grid, each with its own long-range couplings.
  for (const Grid& g : {Grid{14, 12, 10, {{3, 1601}, {17, 999}}}, Grid{61, 53, 1, {{5, 3000}}}}) {
    const SparseMatrix A = grid(g.nx, g.ny, g.nz, g.extra, 1.0);
    const Eigen::VectorXd b = load(A.rows());
    CholeskySolver first;
    first.factorize(A, "first");
    EXPECT_EQ(first.stats().reused_orderings, 0);  // the pattern is new to the process: a search
    const Eigen::VectorXd x1 = first.solve(b);

    // A second solver on the same matrix finds the ordering remembered; its factor is the one the
    // search gave. Then new values on the same pattern, as at the next angle of a sweep.
    CholeskySolver second;
    second.factorize(A, "second");
    EXPECT_EQ(second.stats().reused_orderings, 1);
    const Eigen::VectorXd x2 = second.solve(b);
    ASSERT_EQ(x1.size(), x2.size());
    for (Eigen::Index i = 0; i < x1.size(); ++i) ASSERT_EQ(x1[i], x2[i]) << "entry " << i;
    EXPECT_LT((A * x2 - b).norm(), 1e-10 * b.norm());
    EXPECT_EQ(first.factor_nonzeros(), second.factor_nonzeros());

    const SparseMatrix A2 = grid(g.nx, g.ny, g.nz, g.extra, 2.0);
    second.factorize(A2, "second, new values");  // already analysed: no second analysis
    EXPECT_EQ(second.stats().analyses, 1);
    EXPECT_LT((A2 * second.solve(b) - b).norm(), 1e-10 * b.norm());
  }
}

TEST(CholeskyOrdering, SolversOnSeveralThreadsShareTheMemoAndAgreeBitForBit) {
  // A service runs one evaluation per worker thread; they analyse the same pattern at about the same
  // time. Whichever searches and whichever reuses, every factor is the same one.
  const SparseMatrix A = grid(13, 11, 9, {{4, 1200}, {30, 777}}, 1.0);
  const Eigen::VectorXd b = load(A.rows());
  constexpr int threads = 4;
  std::vector<Eigen::VectorXd> x(threads);
  std::vector<int> reused(threads, -1);
  {
    std::vector<std::jthread> pool;
    for (int t = 0; t < threads; ++t) {
      pool.emplace_back([&, t] {
        CholeskySolver s;
        s.factorize(A, "thread");
        x[static_cast<std::size_t>(t)] = s.solve(b);
        reused[static_cast<std::size_t>(t)] = s.stats().reused_orderings;
      });
    }
  }
  int searches = 0;
  for (int t = 0; t < threads; ++t) {
    searches += reused[static_cast<std::size_t>(t)] == 0 ? 1 : 0;
    ASSERT_EQ(x[static_cast<std::size_t>(t)].size(), A.rows());
    for (Eigen::Index i = 0; i < A.rows(); ++i) ASSERT_EQ(x[static_cast<std::size_t>(t)][i], x[0][i]) << t;
  }
  EXPECT_GE(searches, 1);  // the pattern was new: at least one thread searched
  CholeskySolver after;
  after.factorize(A, "after");
  EXPECT_EQ(after.stats().reused_orderings, 1);
}

TEST(CholeskyOrdering, AnotherPatternOfTheSameSizeSearchesAgain) {
  const SparseMatrix A = grid(9, 8, 7, {{1, 400}}, 1.0);
  const SparseMatrix B = grid(9, 8, 7, {{2, 401}}, 1.0);  // same n, one coupling moved
  ASSERT_EQ(A.rows(), B.rows());
  CholeskySolver a, b;
  a.factorize(A, "A");
  b.factorize(B, "B");
  EXPECT_EQ(a.stats().reused_orderings, 0);
  EXPECT_EQ(b.stats().reused_orderings, 0);
  const Eigen::VectorXd f = load(B.rows());
  EXPECT_LT((B * b.solve(f) - f).norm(), 1e-10 * f.norm());
}

TEST(CholeskyOrdering, AnUncompressedMatrixIsAnalysedWithoutTheMemo) {
  SparseMatrix A = grid(7, 6, 5, {{0, 200}}, 1.0);
  A.coeffRef(0, 0) += 1.0;  // still compressed (an existing entry)
  SparseMatrix U = A;
  U.uncompress();
  CholeskySolver c;
  c.factorize(A, "compressed");  // the pattern's ordering is now remembered
  CholeskySolver u;
  u.factorize(U, "uncompressed");
  EXPECT_EQ(u.stats().reused_orderings, 0);
  const Eigen::VectorXd b = load(A.rows());
  EXPECT_LT((A * u.solve(b) - b).norm(), 1e-10 * b.norm());
}

}  // namespace
