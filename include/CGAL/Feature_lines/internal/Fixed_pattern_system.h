// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A sparse linear system whose matrix keeps the 1-ring pattern across iterations: the
// pattern is built once, values are refilled in place, and the system is solved through a
// model of CGAL's `SparseLinearAlgebraWithFactorTraits_d` (e.g. `CGAL::Eigen_solver_traits`),
// starting from the previous solution when the Eigen solver is iterative. The values are kept by
// rows in the pattern of the stiffness matrix (no copy of it), in an array that systems solved one
// after the other can share; the package's own solver reads them there, and any other solver gets
// its own matrix, refreshed before each solve.

#ifndef CGAL_FEATURE_LINES_INTERNAL_FIXED_PATTERN_SYSTEM_H
#define CGAL_FEATURE_LINES_INTERNAL_FIXED_PATTERN_SYSTEM_H

#include <CGAL/Feature_lines/internal/Block_krylov.h>
#include <CGAL/Feature_lines/internal/huge_pages.h>

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

template <class S, class = void>
struct Has_solve_with_guess : std::false_type {};
template <class S>
struct Has_solve_with_guess<S, std::void_t<decltype(std::declval<S&>().solver().solveWithGuess(
                                   std::declval<const Eigen::VectorXd&>(), std::declval<const Eigen::VectorXd&>()))> >
  : std::true_type {};

// Solvers that take all right-hand sides at once (`Adaptive_sparse_solver::solve_columns`).
template <class S, class = void>
struct Has_solve_columns : std::false_type {};
template <class S>
struct Has_solve_columns<S, std::void_t<decltype(std::declval<S&>().solve_columns(
                                std::declval<const Eigen::MatrixXd&>(), std::declval<Eigen::MatrixXd&>()))> >
  : std::true_type {};

// Solvers that read the rows in place (`Adaptive_sparse_solver::factor_rows`).
template <class S, class = void>
struct Has_factor_rows : std::false_type {};
template <class S>
struct Has_factor_rows<S, std::void_t<decltype(std::declval<S&>().factor_rows(
                              Eigen::Index(), std::declval<const int*>(), std::declval<const int*>(),
                              std::declval<const double*>(), std::declval<const int*>()))> > : std::true_type {};

template <class Solver>
class Fixed_pattern_system
{
  typedef typename Solver::Matrix Matrix;
  typedef typename Solver::Vector Vector;

public:
  typedef Eigen::SparseMatrix<double> Sparse_matrix;

  /// `pattern`: compressed, structurally symmetric, with every diagonal entry. `values`: the matrix's
  /// values, written before each `solve()` (resized here). Both must outlive the system.
  Fixed_pattern_system(const Solver& solver, const Sparse_matrix& pattern, std::vector<double>& values,
                       const char* name)
    : solver_(solver), name_(name), pattern_(pattern), values_(values), diagonal_(std::size_t(pattern.rows()))
  {
    if(values_.size() != std::size_t(pattern.nonZeros())) assign_in_huge_pages(values_, std::size_t(pattern.nonZeros()), 0.);
    for(Eigen::Index i = 0; i < pattern.rows(); ++i) diagonal_[std::size_t(i)] = int(position(i, i));
    if constexpr(!Has_factor_rows<Solver>::value) {
      const int n = int(pattern.rows());
      matrix_ = Matrix(n, n);
      for(int c = 0; c < pattern.outerSize(); ++c)
        for(Sparse_matrix::InnerIterator it(pattern, c); it; ++it) matrix_.add_coef(it.row(), it.col(), 1.);
      const auto& stored = matrix_.eigen_object(); // builds the solver's matrix once
      for(int c = 0; c < stored.outerSize(); ++c)
        for(typename std::decay_t<decltype(stored)>::InnerIterator it(stored, c); it; ++it)
          source_.push_back(int(position(it.row(), it.col())));
      lower_only_ = Eigen::Index(source_.size()) < pattern.nonZeros();
    }
  }

  /// The values of the matrix, by rows: write them (entry (i, j) at `position(i, j)`), then call `solve()`.
  double* values() { return values_.data(); }
  const double* values() const { return values_.data(); }
  /// Where entry (i, j) lives in `values()`: row i holds the entries of the pattern's column i.
  Eigen::Index position(Eigen::Index i, Eigen::Index j) const
  {
    const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[i];
    const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[i + 1];
    const int* it = sorted_lower_bound(begin, end, int(j));
    if(it == end || *it != j) throw std::logic_error("Fixed_pattern_system: entry outside the pattern");
    return Eigen::Index(it - pattern_.innerIndexPtr());
  }
  Eigen::Index diagonal_position(Eigen::Index i) const { return diagonal_[std::size_t(i)]; }
  /// The matrix with the values `values` (laid out as `values()`), column-major (for tests and diagnostics).
  Sparse_matrix matrix(const double* values) const
  {
    return Sparse_matrix(Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor> >(
        pattern_.rows(), pattern_.cols(), pattern_.nonZeros(), pattern_.outerIndexPtr(), pattern_.innerIndexPtr(),
        values));
  }
  /// True if the solver's matrix type stores only the lower triangle (a symmetric solver).
  bool stores_lower_triangle_only() const { return lower_only_; }

  /// Solves A x = b, A with the values in `values()`, for each column of `b`; `x` holds the previous solution on input.
  /// `b` may be an expression, evaluated where the solver reads it.
  template <class RightHandSide>
  void solve(const Eigen::MatrixBase<RightHandSide>& b, Eigen::MatrixXd& x)
  {
    if constexpr(Has_factor_rows<Solver>::value) {
      if(!solver_.factor_rows(pattern_.rows(), pattern_.outerIndexPtr(), pattern_.innerIndexPtr(), values_.data(),
                              diagonal_.data()))
        fail("factorization");
    } else {
      auto& stored = matrix_.eigen_object();
      for(std::size_t k = 0; k < source_.size(); ++k) stored.valuePtr()[k] = values_[std::size_t(source_[k])];
      typename Solver::NT d;
      if(!solver_.factor(matrix_, d)) fail("factorization");
    }
    if constexpr(Has_solve_columns<Solver>::value) {
      if(!solver_.solve_columns(b, x)) fail("solve");
      if(!all_finite(x)) fail("solve (non-finite solution)");
      return;
    }
    for(Eigen::Index c = 0; c < b.cols(); ++c) {
      Vector rhs(b.rows()), sol(b.rows());
      for(Eigen::Index i = 0; i < b.rows(); ++i) { rhs[i] = b(i, c); sol[i] = x(i, c); }
      if(!solve_one(rhs, sol, Has_solve_with_guess<Solver>())) fail("solve");
      for(Eigen::Index i = 0; i < b.rows(); ++i) {
        if(!std::isfinite(double(sol[i]))) fail("solve (non-finite solution)");
        x(i, c) = sol[i];
      }
    }
  }

  Solver& solver() { return solver_; }

private:
  bool solve_one(const Vector& b, Vector& x, std::true_type) // iterative: start from x
  {
    const Eigen::VectorXd guess = x;
    x = solver_.solver().solveWithGuess(b, guess);
    return solver_.solver().info() == Eigen::Success;
  }
  bool solve_one(const Vector& b, Vector& x, std::false_type) { return solver_.linear_solver(b, x); }

  [[noreturn]] void fail(const char* what) const
  {
    throw std::runtime_error(std::string("CGAL::Feature_lines: the sparse linear solver failed (") + what +
                             ") on the " + name_);
  }

  Solver solver_;
  std::string name_;
  const Sparse_matrix& pattern_;
  std::vector<double>& values_;
  std::vector<int> diagonal_;       // position of (i, i) in values_
  Matrix matrix_{1, 1};             // other solvers only: their own matrix,
  std::vector<int> source_;         // and for each of its stored values, its position in values_
  bool lower_only_ = false;
};

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
