// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A sparse linear system whose matrix keeps the 1-ring pattern across iterations: the
// pattern is built once, values are refilled in place, and the system is solved through a
// model of CGAL's `SparseLinearAlgebraWithFactorTraits_d` (e.g. `CGAL::Eigen_solver_traits`),
// starting from the previous solution when the Eigen solver is iterative.

#ifndef CGAL_FEATURE_LINES_INTERNAL_FIXED_PATTERN_SYSTEM_H
#define CGAL_FEATURE_LINES_INTERNAL_FIXED_PATTERN_SYSTEM_H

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

template <class Solver>
class Fixed_pattern_system
{
  typedef typename Solver::Matrix Matrix;
  typedef typename Solver::Vector Vector;

public:
  typedef Eigen::SparseMatrix<double> Sparse_matrix;

  Fixed_pattern_system(const Solver& solver, const Sparse_matrix& pattern, const char* name)
    : solver_(solver), name_(name), values_(pattern)
  {
    const int n = int(pattern.rows());
    matrix_ = Matrix(n, n);
    for(int c = 0; c < pattern.outerSize(); ++c)
      for(Sparse_matrix::InnerIterator it(pattern, c); it; ++it) matrix_.add_coef(it.row(), it.col(), 1.);
    const auto& stored = matrix_.eigen_object(); // builds the solver's matrix once
    for(int c = 0; c < stored.outerSize(); ++c)
      for(typename std::decay_t<decltype(stored)>::InnerIterator it(stored, c); it; ++it)
        source_.push_back(position(it.row(), it.col()));
    lower_only_ = Eigen::Index(source_.size()) < values_.nonZeros();
  }

  /// The matrix in the pattern given at construction: write its values, then call `solve()`.
  Sparse_matrix& matrix() { return values_; }
  const Sparse_matrix& matrix() const { return values_; }
  /// Where entry (i, j) lives in `matrix().valuePtr()`.
  Eigen::Index position(Eigen::Index i, Eigen::Index j) const
  {
    const auto* begin = values_.innerIndexPtr() + values_.outerIndexPtr()[j];
    const auto* end = values_.innerIndexPtr() + values_.outerIndexPtr()[j + 1];
    const auto* it = std::lower_bound(begin, end, i);
    if(it == end || *it != i) throw std::logic_error("Fixed_pattern_system: entry outside the pattern");
    return Eigen::Index(it - values_.innerIndexPtr());
  }
  /// True if the solver's matrix type stores only the lower triangle (a symmetric solver).
  bool stores_lower_triangle_only() const { return lower_only_; }

  /// Solves `matrix() x = b` for each column of `b`; `x` holds the previous solution on input.
  void solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& x)
  {
    auto& stored = matrix_.eigen_object();
    for(std::size_t k = 0; k < source_.size(); ++k) stored.valuePtr()[k] = values_.valuePtr()[source_[k]];
    typename Solver::NT d;
    if(!solver_.factor(matrix_, d)) fail("factorization");
    if constexpr(Has_solve_columns<Solver>::value) {
      if(!solver_.solve_columns(b, x)) fail("solve");
      if(!x.allFinite()) fail("solve (non-finite solution)");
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
  Sparse_matrix values_;
  Matrix matrix_{1, 1};
  std::vector<Eigen::Index> source_; // storage index in the solver's matrix -> in values_
  bool lower_only_ = false;
};

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
