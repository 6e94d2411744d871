// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The default solver of systems (3.10)/(3.11): a model of SparseLinearAlgebraWithFactorTraits_d
// that tries a Jacobi-preconditioned Krylov method started from the previous iterate (a few
// iterations on well-shaped meshes; internal/Block_krylov.h). When it stalls (slivers make the
// cotangent Laplacian ill-conditioned), it switches for good to BiCGSTAB preconditioned by an
// incomplete LU factorization, and if that stalls too, to a sparse factorization; the symbolic
// analysis of either is done once.

#ifndef CGAL_FEATURE_LINES_INTERNAL_ADAPTIVE_SOLVER_H
#define CGAL_FEATURE_LINES_INTERNAL_ADAPTIVE_SOLVER_H

#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Eigen_vector.h>
#include <CGAL/Feature_lines/internal/Block_krylov.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <Eigen/IterativeLinearSolvers>

#include <memory>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// Eigen's IncompleteLUT as a preconditioner that is refactorized only when asked (`refresh()`): the
// factors of an earlier matrix of the iterations stay a good preconditioner while the matrices change
// little, and the factorization is most of the cost of a solve.
class Lagged_incomplete_lut
{
public:
  typedef double Scalar;
  template <class M> Lagged_incomplete_lut& analyzePattern(const M& a) { ilu_.analyzePattern(a); return *this; }
  template <class M> Lagged_incomplete_lut& factorize(const M& a)
  {
    fresh_ = refresh_;
    if(refresh_) ilu_.factorize(a);
    refresh_ = false;
    return *this;
  }
  template <class M> Lagged_incomplete_lut& compute(const M& a) { refresh_ = true; analyzePattern(a); return factorize(a); }
  template <class Rhs> auto solve(const Rhs& b) const { return ilu_.solve(b); }
  Eigen::ComputationInfo info() const { return ilu_.info(); }
  /// The next `factorize()` factorizes again.
  void refresh() { refresh_ = true; }
  /// Whether the last `factorize()` factorized its matrix.
  bool fresh() const { return fresh_; }
  Eigen::IncompleteLUT<double>& factors() { return ilu_; }

private:
  Eigen::IncompleteLUT<double> ilu_;
  bool refresh_ = true, fresh_ = false;
};

} // namespace internal

/*!
 * \ingroup PkgFeatureLinesCanyon
 * \brief The default solver of both systems, a model of `SparseLinearAlgebraWithFactorTraits_d`.
 *
 * It solves with conjugate gradients (symmetric systems) or BiCGSTAB (the paper's u-system after its first),
 * preconditioned by the diagonal and started from the previous solution, to a relative residual
 * of `tolerance()` (default \f$10^{-5}\f$); several right-hand sides share each pass over the
 * matrix (`solve_columns()`), and the loops run in parallel with TBB, with results that do not
 * depend on the number of threads. At a tolerance of \f$10^{-6}\f$ or more, the Krylov work
 * vectors are stored in single precision (the vector passes move half the bytes); the solution,
 * the matrix, the products and the sums stay in double precision. If that does not converge within `max_krylov_iterations()`
 * iterations, it switches for the rest of its life to `Eigen::BiCGSTAB` preconditioned by
 * `Eigen::IncompleteLUT` (fill factor 5; on the slivers of refined CAD meshes it converges in 1 to 4
 * iterations where the diagonal needs hundreds; it is refactorized only once a solve takes more than
 * 6 iterations, at once for the right-hand sides left), and if that fails too, to
 * `Eigen::SimplicialLDLT` (symmetric) or `Eigen::SparseLU`, refactorized at each call of `factor()`.
 * Either analyses the sparsity pattern once; both run on one thread, with the same results.
 * Copies share their state, as copies of `CGAL::Eigen_solver_traits` do.
 */
class Adaptive_sparse_solver
{
public:
  typedef double NT;
  typedef CGAL::Eigen_sparse_matrix<double> Matrix;
  typedef CGAL::Eigen_vector<double> Vector;
  typedef Eigen::SparseMatrix<double> EigenType;

  Adaptive_sparse_solver() : state_(std::make_shared<State>()) {}

  /// declares the systems to come symmetric (default) or not.
  void set_symmetric(bool symmetric)
  {
    State& s = *state_;
    if(symmetric != s.symmetric) s.ilu.preconditioner().refresh(); // factors of the other kind of system: stale
    s.symmetric = symmetric;
  }
  bool is_symmetric() const { return state_->symmetric; }
  /// true once the solver has switched to a factorization (incomplete or complete).
  bool uses_factorization() const { return state_->mode != JACOBI; }
  /// true once the solver has switched to the complete factorization (the incomplete one stalled too).
  bool uses_direct_solver() const { return state_->mode == DIRECT; }
  /// \cond SKIP_IN_MANUAL
  /// Makes `other` use this solver's Krylov work vectors; for two solvers that never solve at the same
  /// time (those of one `Canyon_function`).
  void share_work_vectors_with(Adaptive_sparse_solver& other) { state_->krylov.share_work_vectors_with(other.state_->krylov); }
  /// \endcond

  /// \return the number of Krylov iterations done so far by this solver and its copies (for the benchmarks)
  std::size_t krylov_iterations() const { return state_->krylov.total_iterations(); }
  void set_tolerance(double t) { state_->tolerance = t; }
  double tolerance() const { return state_->tolerance; }
  void set_max_krylov_iterations(int n) { state_->max_iterations = n; }
  int max_krylov_iterations() const { return state_->max_iterations; }

  bool factor(const Matrix& A, NT& D)
  {
    D = 1;
    State& s = *state_;
    s.matrix = &A.eigen_object();
    if(s.mode != JACOBI) return factorize();
    s.csr.assign(*s.matrix);
    return true;
  }

  /// \cond SKIP_IN_MANUAL
  /// `factor()` for a matrix given by rows (see `internal::Csr_matrix::refer()`), read in place by the
  /// Krylov method; a column-major copy is made only for a factorization.
  bool factor_rows(Eigen::Index n, const int* row_start, const int* column, const double* value, const int* diagonal)
  {
    State& s = *state_;
    s.csr.refer(n, row_start, column, value, diagonal);
    s.matrix = nullptr;
    return s.mode != JACOBI ? factorize() : true;
  }
  /// \endcond

  /// solves with the matrix of the last `factor()`; `X` is the starting guess on input.
  bool linear_solver(const Vector& B, Vector& X)
  {
    Eigen::MatrixXd x = X;
    if(!solve_columns(B, x)) return false;
    X = x.col(0);
    return true;
  }

  /// Solves for each column of `B` with the matrix of the last `factor()`, all columns at once.
  /// \param B the right-hand sides, one per column (a matrix, or an expression evaluated where it is read)
  /// \param X the starting guess on input (same size as `B`), the solutions on output
  /// \return false if even the factorization fails
  template <class RightHandSides>
  bool solve_columns(const Eigen::MatrixBase<RightHandSides>& B, Eigen::MatrixXd& X)
  {
    State& s = *state_;
    if(s.mode == JACOBI) {
      const bool ok = s.symmetric ? s.krylov.conjugate_gradient(s.csr, B, X, s.tolerance, s.max_iterations)
                                  : s.krylov.bicgstab(s.csr, B, X, s.tolerance, s.max_iterations);
      if(ok) return true;
      s.mode = ILU; // stalled: preconditioned by an incomplete factorization from now on
      if(!factorize()) return false;
    }
    if(s.mode == ILU) {
      const Eigen::MatrixXd guess = X;
      for(;;) {
        bool ok = true;
        for(Eigen::Index c = 0; c < B.cols() && ok; ++c) {
          const Eigen::VectorXd b = B.col(c);
          X.col(c) = s.ilu.solveWithGuess(b, guess.col(c));
          ok = s.ilu.info() == Eigen::Success && internal::all_finite(X.col(c));
          // Fresh factors take 1 to 4 iterations: more than 6 says they are stale. The next columns,
          // if any, take this matrix's factors (the first matrices of the iterations change most).
          if(s.ilu.iterations() > 6) {
            const bool stale = !s.ilu.preconditioner().fresh();
            s.ilu.preconditioner().refresh();
            if(stale && ok && c + 1 < B.cols()) ok = s.ilu.factorize(*s.matrix).info() == Eigen::Success;
          }
        }
        if(ok) return true;
        if(s.ilu.preconditioner().fresh()) break;
        s.ilu.preconditioner().refresh(); // the factors of an earlier matrix failed: again with this one's
        s.ilu.factorize(*s.matrix);
        if(s.ilu.info() != Eigen::Success) break;
      }
      s.mode = DIRECT; // stalled again: factorize from now on
      if(!factorize()) return false;
    }
    for(Eigen::Index c = 0; c < B.cols(); ++c) {
      X.col(c) = s.symmetric ? Eigen::VectorXd(s.ldlt.solve(B.col(c))) : Eigen::VectorXd(s.lu.solve(B.col(c)));
      if((s.symmetric ? s.ldlt.info() : s.lu.info()) != Eigen::Success) return false;
    }
    return true;
  }

  /// Solves A X = B at once.
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    return factor(A, D) && linear_solver(B, X);
  }

private:
  bool factorize()
  {
    State& s = *state_;
    if(!s.matrix) { // given by rows
      s.copy = s.csr.column_major();
      s.matrix = &s.copy;
    }
    if(s.mode == ILU) {
      s.ilu.setTolerance(s.tolerance).setMaxIterations(s.max_iterations);
      if(s.ilu_analysed_nonzeros != s.matrix->nonZeros() || s.ilu_analysed_size != s.matrix->rows()) {
        s.ilu.preconditioner().factors().setFillfactor(5); // below Eigen's default 10: faster on refined CAD meshes (benchmark/README.md)
        s.ilu.analyzePattern(*s.matrix);
        s.ilu_analysed_nonzeros = s.matrix->nonZeros();
        s.ilu_analysed_size = s.matrix->rows();
      }
      s.ilu.factorize(*s.matrix);
      if(s.ilu.info() == Eigen::Success) return true;
      s.mode = DIRECT;
    }
    if(s.analysed_nonzeros != s.matrix->nonZeros() || s.analysed_size != s.matrix->rows() ||
       s.analysed_symmetric != s.symmetric) {
      if(s.symmetric) s.ldlt.analyzePattern(*s.matrix);
      else s.lu.analyzePattern(*s.matrix);
      s.analysed_nonzeros = s.matrix->nonZeros();
      s.analysed_size = s.matrix->rows();
      s.analysed_symmetric = s.symmetric;
    }
    if(s.symmetric) {
      s.ldlt.factorize(*s.matrix);
      return s.ldlt.info() == Eigen::Success;
    }
    s.lu.factorize(*s.matrix);
    return s.lu.info() == Eigen::Success;
  }

  enum Mode { JACOBI, ILU, DIRECT };
  struct State
  {
    bool symmetric = true;
    Mode mode = JACOBI;
    // Relative residual: two orders below the change of u and z per iteration (1e-3 to 1e-2); the
    // default u-solver (`Default_smoothing_solver`) takes 1e-4 (benchmark/README.md).
    double tolerance = 1e-5;
    int max_iterations = 200;
    const EigenType* matrix = nullptr; // the matrix to factorize: the caller's, or `copy`
    EigenType copy;
    Eigen::Index analysed_nonzeros = -1, analysed_size = -1, ilu_analysed_nonzeros = -1, ilu_analysed_size = -1;
    bool analysed_symmetric = true; // the kind of factorization (LDLT or LU) the analysis is for
    internal::Csr_matrix csr;
    internal::Block_krylov krylov;
    Eigen::SimplicialLDLT<EigenType> ldlt;
    Eigen::SparseLU<EigenType, Eigen::COLAMDOrdering<int> > lu;
    Eigen::BiCGSTAB<EigenType, internal::Lagged_incomplete_lut> ilu; // its matrix is always the current one
  };
  std::shared_ptr<State> state_;
};

} // namespace Feature_lines
} // namespace CGAL

#endif
