#pragma once
// A sparse LDLT solver that keeps its symbolic analysis while the matrix's sparsity pattern stays the same.
#include <Eigen/OrderingMethods>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <vector>

namespace slamr {

// Eigen's AMDOrdering, minus a redundant step. SimplicialLDLT hands the ordering the full symmetric matrix, and
// AMDOrdering then symmetrises it again (A + Aᵀ: a transpose, a sparse sum and their allocations, most of the
// ordering's cost). For a symmetric matrix Aᵀ has the same pattern as A + Aᵀ, sorted the same way, so the
// minimum-degree routine sees the same input and returns the same permutation (tested against AMDOrdering).
template <typename StorageIndex>
struct SymmetricAmdOrdering {
  using PermutationType = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, StorageIndex>;

  template <typename MatrixType>
  void operator()(const MatrixType& symmetric, PermutationType& perm) const {
    Eigen::SparseMatrix<typename MatrixType::Scalar, Eigen::ColMajor, StorageIndex> pattern;
    pattern = symmetric.transpose();  // the transpose sorts each column's indices
    Eigen::internal::minimum_degree_ordering(pattern, perm);
  }
};

using SymmetricLdlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, SymmetricAmdOrdering<int>>;

// The fill-reducing ordering (AMD) is the costliest part of a sparse solve, and within one optimisation every
// damped system has the same pattern (the same edges): it is analysed once and only refactorised afterwards.
class PatternReusingSolver {
 public:
  // Compresses m, analyses it if its pattern differs from the last one analysed, and factorises it.
  // Returns false when the factorisation failed. The factors are the ones SimplicialLDLT::compute(m) gives.
  bool factorize(Eigen::SparseMatrix<double>& m) {
    m.makeCompressed();
    if (!samePattern(m)) {
      m_solver.analyzePattern(m);
      ++m_analyses;
      m_outer.assign(m.outerIndexPtr(), m.outerIndexPtr() + m.outerSize() + 1);
      m_inner.assign(m.innerIndexPtr(), m.innerIndexPtr() + m.nonZeros());
    }
    m_solver.factorize(m);
    return m_solver.info() == Eigen::Success;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const { return m_solver.solve(rhs); }
  int analyses() const { return m_analyses; }  // how often the pattern had to be analysed

 private:
  bool samePattern(const Eigen::SparseMatrix<double>& m) const {
    return static_cast<std::size_t>(m.outerSize() + 1) == m_outer.size() &&
           static_cast<std::size_t>(m.nonZeros()) == m_inner.size() &&
           std::equal(m_outer.begin(), m_outer.end(), m.outerIndexPtr()) &&
           std::equal(m_inner.begin(), m_inner.end(), m.innerIndexPtr());
  }

  SymmetricLdlt m_solver;
  std::vector<int> m_outer;
  std::vector<int> m_inner;
  int m_analyses = 0;
};

}  // namespace slamr
