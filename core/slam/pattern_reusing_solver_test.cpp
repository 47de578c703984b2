#include "core/slam/pattern_reusing_solver.h"

#include <gtest/gtest.h>

#include <vector>

namespace slamr {
namespace {

// A symmetric positive-definite tridiagonal matrix with an extra coupling (0, n-1) when `closed`.
Eigen::SparseMatrix<double> chain(int n, double diagonal, double coupling, bool closed) {
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < n; ++k) {
    t.emplace_back(k, k, diagonal + 0.1 * k);
    if (k + 1 < n) {
      t.emplace_back(k, k + 1, coupling);
      t.emplace_back(k + 1, k, coupling);
    }
  }
  if (closed) {
    t.emplace_back(0, n - 1, 0.5 * coupling);
    t.emplace_back(n - 1, 0, 0.5 * coupling);
  }
  Eigen::SparseMatrix<double> m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

Eigen::VectorXd rhs(int n) {
  Eigen::VectorXd b(n);
  for (int k = 0; k < n; ++k) b[k] = 1.0 + 0.37 * k;
  return b;
}

// What the pose graph did before: a full compute (analysis + factorisation) for every system.
Eigen::VectorXd freshSolve(const Eigen::SparseMatrix<double>& m, const Eigen::VectorXd& b) {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.compute(m);
  return solver.solve(b);
}

TEST(PatternReusingSolver, SamePatternNewValuesGivesTheFreshSolutionBitForBit) {
  const int n = 40;
  PatternReusingSolver solver;
  Eigen::SparseMatrix<double> first = chain(n, 4.0, -1.0, true);
  ASSERT_TRUE(solver.factorize(first));
  Eigen::SparseMatrix<double> second = chain(n, 7.5, -2.25, true);  // same pattern, other values
  ASSERT_TRUE(solver.factorize(second));
  EXPECT_EQ(solver.analyses(), 1);
  const Eigen::VectorXd reused = solver.solve(rhs(n));
  const Eigen::VectorXd fresh = freshSolve(second, rhs(n));
  for (int k = 0; k < n; ++k) EXPECT_EQ(reused[k], fresh[k]) << k;
}

TEST(PatternReusingSolver, ANewPatternIsAnalysedAgain) {
  const int n = 30;
  PatternReusingSolver solver;
  Eigen::SparseMatrix<double> open_chain = chain(n, 4.0, -1.0, false);
  ASSERT_TRUE(solver.factorize(open_chain));
  Eigen::SparseMatrix<double> closed_chain = chain(n, 4.0, -1.0, true);  // one more coupling: another pattern
  ASSERT_TRUE(solver.factorize(closed_chain));
  EXPECT_EQ(solver.analyses(), 2);
  const Eigen::VectorXd reused = solver.solve(rhs(n));
  const Eigen::VectorXd fresh = freshSolve(closed_chain, rhs(n));
  for (int k = 0; k < n; ++k) EXPECT_EQ(reused[k], fresh[k]) << k;
  Eigen::SparseMatrix<double> bigger = chain(n + 1, 4.0, -1.0, true);
  ASSERT_TRUE(solver.factorize(bigger));
  EXPECT_EQ(solver.analyses(), 3);
}

// A pose-graph-shaped pattern: 3×3 blocks along a chain, plus loop-closure blocks between distant nodes.
Eigen::SparseMatrix<double> poseGraphPattern(int nodes) {
  std::vector<Eigen::Triplet<double>> t;
  auto block = [&t](int a, int b) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) t.emplace_back(3 * a + r, 3 * b + c, 1.0 + r + c);
    }
  };
  for (int k = 0; k < nodes; ++k) block(k, k);
  for (int k = 0; k + 1 < nodes; ++k) {
    block(k, k + 1);
    block(k + 1, k);
  }
  for (int k = 0; k + 17 < nodes; k += 7) {
    block(k, k + 17);
    block(k + 17, k);
  }
  Eigen::SparseMatrix<double> m(3 * nodes, 3 * nodes);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

TEST(SymmetricAmdOrdering, GivesEigensAmdPermutation) {
  for (const int nodes : {2, 10, 60, 250}) {
    const Eigen::SparseMatrix<double> m = poseGraphPattern(nodes);
    Eigen::SparseMatrix<double> full;
    full = m.selfadjointView<Eigen::Lower>();  // what SimplicialLDLT hands its ordering
    Eigen::AMDOrdering<int>::PermutationType expected, ours;
    Eigen::AMDOrdering<int>()(full, expected);
    SymmetricAmdOrdering<int>()(full, ours);
    ASSERT_EQ(ours.size(), expected.size());
    for (int k = 0; k < ours.size(); ++k) EXPECT_EQ(ours.indices()[k], expected.indices()[k]) << nodes << " " << k;
  }
}

TEST(PatternReusingSolver, ReportsAFailedFactorisation) {
  PatternReusingSolver solver;
  Eigen::SparseMatrix<double> singular(2, 2);  // structurally empty: LDLT finds a zero pivot
  singular.insert(0, 0) = 1.0;
  singular.insert(1, 1) = 0.0;
  EXPECT_FALSE(solver.factorize(singular));
}

}  // namespace
}  // namespace slamr
