// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Jacobi-preconditioned conjugate gradients and BiCGSTAB on k right-hand sides at once, the
// Krylov path of `Adaptive_sparse_solver`. Why not Eigen's: one pass over the matrix serves every
// channel of u, the vector updates are fused with the products, and the loops run in parallel
// over fixed blocks of rows (TBB when CGAL is linked with it). Every reduction is summed block by
// block in a fixed order, so the result is the same with any number of threads. The work vectors
// are kept in single precision when the tolerance allows it (`single_precision_work_tolerance`);
// the solution, the matrix and every product and sum stay in double.

#ifndef CGAL_FEATURE_LINES_INTERNAL_BLOCK_KRYLOV_H
#define CGAL_FEATURE_LINES_INTERNAL_BLOCK_KRYLOV_H

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <CGAL/Feature_lines/internal/huge_pages.h>
#include <CGAL/Feature_lines/internal/parallel.h>
#include <CGAL/Feature_lines/internal/sorted_lower_bound.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

/// True if every entry of `x` is finite; in parallel blocks.
inline bool all_finite(const Eigen::Ref<const Eigen::MatrixXd>& x)
{
  std::vector<char> finite(std::size_t(number_of_blocks(x.rows())), 1);
  for_each_block(x.rows(), [&](std::ptrdiff_t block, std::ptrdiff_t begin, std::ptrdiff_t end) {
    finite[std::size_t(block)] = x.middleRows(begin, end - begin).allFinite();
  });
  return std::find(finite.begin(), finite.end(), 0) == finite.end();
}

/// The largest |x_i - y_i| (0 if empty), in parallel blocks; the same with any number of threads.
inline double max_abs_difference(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y)
{
  std::vector<double> largest(std::size_t(number_of_blocks(x.size())), 0.);
  for_each_block(x.size(), [&](std::ptrdiff_t block, std::ptrdiff_t begin, std::ptrdiff_t end) {
    largest[std::size_t(block)] = (x.segment(begin, end - begin) - y.segment(begin, end - begin)).cwiseAbs().maxCoeff();
  });
  return largest.empty() ? 0. : *std::max_element(largest.begin(), largest.end());
}

/// A square matrix in compressed sparse rows, with the inverse of its diagonal. Either a copy of a
/// column-major Eigen matrix whose pattern is analysed once (`assign()`), or a view on rows stored
/// elsewhere (`refer()`: the package's systems keep their values by rows in the stiffness pattern).
class Csr_matrix
{
public:
  typedef Eigen::SparseMatrix<double> Csc;

  Csr_matrix() = default;
  Csr_matrix(const Csr_matrix&) = delete; // the pointers may point into this object's arrays
  Csr_matrix& operator=(const Csr_matrix&) = delete;

  /// Takes the values of `a`; rebuilds the row structure only when the pattern changed.
  void assign(const Csc& a)
  {
    if(!a.isCompressed()) { // the positions below index a compressed matrix
      Csc compressed = a;
      compressed.makeCompressed();
      assign(compressed);
      return;
    }
    if(!same_pattern(a)) analyse(a);
    const double* v = a.valuePtr();
    for(std::size_t k = 0; k < own_value_.size(); ++k) own_value_[k] = v[csc_position_[k]];
    n_ = a.rows();
    row_start_ = own_row_start_.data();
    column_ = own_column_.data();
    value_ = own_value_.data();
    invert_diagonal(diagonal_position_.data(), diagonal_row_.data(), diagonal_position_.size());
  }

  /// Refers to the `n` rows given by `row_start` (n + 1 offsets), `column` (increasing in each row) and
  /// `value`, which must outlive their use; `diagonal[i]` is the position of entry (i, i).
  void refer(Eigen::Index n, const int* row_start, const int* column, const double* value, const int* diagonal)
  {
    n_ = n;
    row_start_ = row_start;
    column_ = column;
    value_ = value;
    invert_diagonal(diagonal, nullptr, std::size_t(n));
  }

  typedef Eigen::Ref<const Eigen::MatrixXd> Columns; // a matrix, or a map of one, without a copy

  Eigen::Index rows() const { return n_; }
  double inverse_diagonal(Eigen::Index i) const { return inverse_diagonal_[std::size_t(i)]; }

  /// Row i of A times column c of x.
  double row_times(Eigen::Index i, const Columns& x, Eigen::Index c) const
  {
    const double* xc = x.data() + c * x.outerStride();
    double s = 0.;
    for(int k = row_start_[i]; k < row_start_[i + 1]; ++k) s += value_[k] * xc[column_[k]];
    return s;
  }

  /// Row i of A times every column of x, into `out` (x.cols() values): one pass over the row serves all
  /// columns, each summed in the same order as `row_times()`, hence the same bits. `Preconditioned`:
  /// row i of A D^-1 instead (D the diagonal), the product with the Jacobi-preconditioned vector D^-1 x
  /// without storing it; each term is a_ij (d_j^-1 x_j), the bits of the stored vector's product.
  template <bool Preconditioned = false, class Dense> // Dense: a matrix or map of doubles or floats
  void row_times_all(Eigen::Index i, const Dense& x, double* out) const
  {
    switch(x.cols()) {
    case 1: row_times_fixed<1, Preconditioned>(i, x, out); return;
    case 2: row_times_fixed<2, Preconditioned>(i, x, out); return;
    case 3: row_times_fixed<3, Preconditioned>(i, x, out); return;
    default:
      for(Eigen::Index c = 0; c < x.cols(); ++c) {
        const auto* xc = x.data() + c * x.outerStride();
        double s = 0.;
        for(int k = row_start_[i]; k < row_start_[i + 1]; ++k) {
          const double xj = double(xc[column_[k]]);
          s += value_[k] * (Preconditioned ? inverse_diagonal_[std::size_t(column_[k])] * xj : xj);
        }
        out[c] = s;
      }
    }
  }

  /// The same matrix in column-major order (for a factorization).
  Csc column_major() const
  {
    return Csc(Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor> >(n_, n_, row_start_[n_], row_start_,
                                                                               column_, value_));
  }

private:
  template <int K, bool Preconditioned, class Dense>
  void row_times_fixed(Eigen::Index i, const Dense& x, double* out) const
  {
    const auto* x0 = x.data();
    const Eigen::Index n = x.outerStride();
    double s[K] = {};
    for(int k = row_start_[i]; k < row_start_[i + 1]; ++k) {
      const double a = value_[k];
      const auto* xj = x0 + column_[k];
      if constexpr(Preconditioned) {
        const double d = inverse_diagonal_[std::size_t(column_[k])];
        for(int c = 0; c < K; ++c) s[c] += a * (d * double(xj[c * n]));
      } else {
        for(int c = 0; c < K; ++c) s[c] += a * double(xj[c * n]);
      }
    }
    for(int c = 0; c < K; ++c) out[c] = s[c];
  }

  // Eigen's Jacobi: 1 where the diagonal is 0. `row` null: position k is row k's.
  void invert_diagonal(const int* position, const int* row, std::size_t count)
  {
    inverse_diagonal_.assign(std::size_t(n_), 1.);
    for(std::size_t k = 0; k < count; ++k) {
      const double d = value_[position[k]];
      if(d != 0) inverse_diagonal_[row ? std::size_t(row[k]) : k] = 1. / d;
    }
  }

  bool same_pattern(const Csc& a) const
  {
    return a.rows() == Eigen::Index(csc_outer_.size()) - 1 &&
           std::equal(csc_outer_.begin(), csc_outer_.end(), a.outerIndexPtr()) &&
           std::equal(csc_inner_.begin(), csc_inner_.end(), a.innerIndexPtr());
  }

  void analyse(const Csc& a)
  {
    const Eigen::Index n = a.rows();
    const std::size_t nnz = std::size_t(a.nonZeros());
    csc_outer_.assign(a.outerIndexPtr(), a.outerIndexPtr() + n + 1);
    csc_inner_.assign(a.innerIndexPtr(), a.innerIndexPtr() + nnz);
    own_row_start_.assign(std::size_t(n) + 1, 0);
    for(int i : csc_inner_) ++own_row_start_[std::size_t(i) + 1];
    for(std::size_t i = 0; i < std::size_t(n); ++i) own_row_start_[i + 1] += own_row_start_[i];
    std::vector<int> next(own_row_start_.begin(), own_row_start_.end() - 1);
    own_column_.resize(nnz);
    csc_position_.resize(nnz);
    diagonal_position_.clear();
    diagonal_row_.clear();
    for(int j = 0; j < int(n); ++j)
      for(int k = csc_outer_[std::size_t(j)]; k < csc_outer_[std::size_t(j) + 1]; ++k) {
        const int i = csc_inner_[std::size_t(k)], slot = next[std::size_t(i)]++;
        own_column_[std::size_t(slot)] = j;
        csc_position_[std::size_t(slot)] = k;
        if(i == j) { diagonal_position_.push_back(slot); diagonal_row_.push_back(i); }
      }
    own_value_.resize(nnz);
  }

  Eigen::Index n_ = 0;
  const int* row_start_ = nullptr; // the rows read by the solvers: this object's arrays or another's
  const int* column_ = nullptr;
  const double* value_ = nullptr;
  std::vector<double> inverse_diagonal_;
  // assign() only: the analysed pattern, the rows, and where each value comes from
  std::vector<int> csc_outer_, csc_inner_;
  std::vector<int> own_row_start_, own_column_, csc_position_;
  std::vector<int> diagonal_position_, diagonal_row_;
  std::vector<double> own_value_;
};

/// Relative residuals of at least this are reached with the Krylov work vectors in single precision:
/// it is 16 times float's unit roundoff (2^-24), the relative error of a stored entry. The vector
/// passes then move half the bytes; the solution, the matrix and every product and sum stay double.
constexpr double single_precision_work_tolerance = 1e-6;

/// Reusable vectors and per-block partial sums of the Krylov iterations.
class Block_krylov
{
public:
  /// Relative residual |b - A x| <= tolerance |b| for every column, within `max_iterations`.
  /// `x` holds the starting guess. Returns false if a column does not converge or breaks down.
  template <class RightHandSides> // a matrix or an expression
  bool conjugate_gradient(const Csr_matrix& A, const RightHandSides& b, Eigen::MatrixXd& x, double tolerance,
                          int max_iterations)
  {
    return tolerance >= single_precision_work_tolerance
               ? conjugate_gradient_with<float>(A, b, x, tolerance, max_iterations)
               : conjugate_gradient_with<double>(A, b, x, tolerance, max_iterations);
  }

  /// The same contract for a general (non-symmetric) matrix, with BiCGSTAB.
  template <class RightHandSides> // a matrix or an expression
  bool bicgstab(const Csr_matrix& A, const RightHandSides& b, Eigen::MatrixXd& x, double tolerance,
                int max_iterations)
  {
    return tolerance >= single_precision_work_tolerance ? bicgstab_with<float>(A, b, x, tolerance, max_iterations)
                                                        : bicgstab_with<double>(A, b, x, tolerance, max_iterations);
  }

  /// Krylov iterations done so far, all calls together (for the benchmarks).
  std::size_t total_iterations() const { return iterations_; }

  /// Makes `other` use this object's work vectors: for solvers that never run at the same time, such
  /// as those of the u- and z-systems (the z-system's 3 vectors then cost nothing).
  void share_work_vectors_with(Block_krylov& other) { other.work_ = work_; }

private:
  // W: the scalar of the work vectors. Each entry is rounded to W where it is stored and read back
  // as a double, so the arithmetic is that of doubles on the stored values.
  template <class W, class RightHandSides>
  bool conjugate_gradient_with(const Csr_matrix& A, const RightHandSides& b, Eigen::MatrixXd& x, double tolerance,
                               int max_iterations)
  {
    const Eigen::Index n = A.rows(), k = b.cols();
    resize<W>(n, k, 3, 3);
    // The preconditioned residual z = D^-1 r is formed where it is read, not stored.
    auto r = work<W>(0), p = work<W>(1), q = work<W>(2);
    // r = b - A x, p = z; sums (r, z), (r, r), (b, b)
    run_product(A, x, 3, [&](Eigen::Index i, Eigen::Index c, double ax, double* s) {
      const double bi = b(i, c); // read once: b may be an expression
      const double ri = r(i, c) = W(bi - ax);
      const double z = A.inverse_diagonal(i) * ri;
      p(i, c) = W(z);
      s[0] += ri * z;
      s[1] += ri * ri;
      s[2] += bi * bi;
    });
    std::vector<double> rz = column_sums(0), bound = column_sums(2);
    std::vector<char> active = not_converged(column_sums(1), scaled(bound, tolerance * tolerance));
    zero_trivial_columns(bound, x, active);
    for(double& t : bound) t *= tolerance * tolerance;
    for(int it = 0; it < max_iterations && any(active); ++it, ++iterations_) {
      run_product(A, p, 1, [&](Eigen::Index i, Eigen::Index c, double ap, double* s) { // q = A p, (p, q)
        const double qi = q(i, c) = W(ap);
        s[0] += double(p(i, c)) * qi;
      }, active);
      const std::vector<double> pq = column_sums(0);
      std::vector<double> alpha(std::size_t(k), 0.);
      for(std::size_t c = 0; c < std::size_t(k); ++c)
        if(active[c]) {
          if(!(pq[c] > 0)) return false; // not positive definite
          alpha[c] = rz[c] / pq[c];
        }
      run(n, k, 2, [&](Eigen::Index i, Eigen::Index c, double* s) {
        x(i, c) += alpha[std::size_t(c)] * double(p(i, c));
        const double ri = r(i, c) = W(double(r(i, c)) - alpha[std::size_t(c)] * double(q(i, c)));
        s[0] += ri * (A.inverse_diagonal(i) * ri);
        s[1] += ri * ri;
      }, active);
      const std::vector<double> rz_new = column_sums(0);
      const std::vector<char> still = not_converged(column_sums(1), bound);
      std::vector<double> beta(std::size_t(k), 0.);
      for(std::size_t c = 0; c < std::size_t(k); ++c) {
        if(active[c]) beta[c] = rz_new[c] / rz[c];
        active[c] = active[c] && still[c];
      }
      rz = rz_new;
      run(n, k, 0, [&](Eigen::Index i, Eigen::Index c, double*) {
        p(i, c) = W(A.inverse_diagonal(i) * double(r(i, c)) + beta[std::size_t(c)] * double(p(i, c)));
      }, active);
    }
    return !any(active) && all_finite(x);
  }

  template <class W, class RightHandSides>
  bool bicgstab_with(const Csr_matrix& A, const RightHandSides& b, Eigen::MatrixXd& x, double tolerance,
                     int max_iterations)
  {
    const Eigen::Index n = A.rows(), k = b.cols();
    resize<W>(n, k, 3, 5);
    // Right-preconditioned by D: the vectors D^-1 p and D^-1 s are formed inside the passes that read
    // them, not stored.
    auto r = work<W>(0), r_hat = work<W>(1), p = work<W>(2), v = work<W>(3), t = work<W>(4);
    // r = r_hat = p = b - A x: the first iteration's p = r + β(p - ωv) with p = v = 0, without that pass
    run_product(A, x, 3, [&](Eigen::Index i, Eigen::Index c, double ax, double* s) {
      const double bi = b(i, c); // read once: b may be an expression
      const double ri = r(i, c) = r_hat(i, c) = p(i, c) = W(bi - ax);
      s[0] += ri * ri;
      s[1] += bi * bi;
    });
    std::vector<double> rho = column_sums(0), bound = column_sums(1);
    std::vector<char> active = not_converged(rho, scaled(bound, tolerance * tolerance));
    zero_trivial_columns(bound, x, active);
    for(double& s : bound) s *= tolerance * tolerance;
    const std::size_t kk = std::size_t(k);
    std::vector<double> rho_old(kk, 1.), alpha(kk, 1.), omega(kk, 1.), beta(kk, 0.);
    for(int it = 0; it < max_iterations && any(active); ++it, ++iterations_) {
      for(std::size_t c = 0; c < kk; ++c)
        if(active[c]) {
          if(!(std::abs(rho[c]) > 0) || !(omega[c] != 0)) return false; // breakdown: the caller factorizes
          beta[c] = (rho[c] / rho_old[c]) * (alpha[c] / omega[c]);
        }
      if(it > 0)
        run(n, k, 0, [&](Eigen::Index i, Eigen::Index c, double*) { // p = r + β(p - ωv)
          p(i, c) = W(double(r(i, c)) + beta[std::size_t(c)] * (double(p(i, c)) - omega[std::size_t(c)] * double(v(i, c))));
        }, active);
      run_product(A, p, 1, [&](Eigen::Index i, Eigen::Index c, double ay, double* s) { // v = A D^-1 p, (r_hat, v)
        const double vi = v(i, c) = W(ay);
        s[0] += double(r_hat(i, c)) * vi;
      }, active, true);
      const std::vector<double> rv = column_sums(0);
      for(std::size_t c = 0; c < kk; ++c)
        if(active[c]) {
          if(!(std::abs(rv[c]) > 0)) return false;
          alpha[c] = rho[c] / rv[c];
        }
      run(n, k, 0, [&](Eigen::Index i, Eigen::Index c, double*) { // s = r - αv (in r)
        r(i, c) = W(double(r(i, c)) - alpha[std::size_t(c)] * double(v(i, c)));
      }, active);
      run_product(A, r, 2, [&](Eigen::Index i, Eigen::Index c, double az, double* s) { // t = A D^-1 s, (t, s), (t, t)
        const double ti = t(i, c) = W(az);
        s[0] += ti * double(r(i, c));
        s[1] += ti * ti;
      }, active, true);
      const std::vector<double> ts = column_sums(0), tt = column_sums(1);
      for(std::size_t c = 0; c < kk; ++c) omega[c] = tt[c] > 0 ? ts[c] / tt[c] : 0.;
      run(n, k, 2, [&](Eigen::Index i, Eigen::Index c, double* s) { // x += α D^-1 p + ω D^-1 s, r = s - ωt
        const double d = A.inverse_diagonal(i), si = double(r(i, c));
        x(i, c) += alpha[std::size_t(c)] * (d * double(p(i, c))) + omega[std::size_t(c)] * (d * si);
        const double ri = r(i, c) = W(si - omega[std::size_t(c)] * double(t(i, c)));
        s[0] += ri * ri;
        s[1] += double(r_hat(i, c)) * ri;
      }, active);
      const std::vector<char> still = not_converged(column_sums(0), bound);
      const std::vector<double> rho_new = column_sums(1);
      for(std::size_t c = 0; c < kk; ++c)
        if(active[c]) {
          rho_old[c] = rho[c];
          rho[c] = rho_new[c];
          active[c] = still[c];
        }
    }
    return !any(active) && all_finite(x);
  }

  static std::vector<double> scaled(std::vector<double> v, double f)
  {
    for(double& t : v) t *= f;
    return v;
  }
  static bool any(const std::vector<char>& a) { return std::find(a.begin(), a.end(), 1) != a.end(); }
  static std::vector<char> not_converged(const std::vector<double>& rr, const std::vector<double>& bound)
  {
    std::vector<char> a(rr.size());
    for(std::size_t c = 0; c < rr.size(); ++c) a[c] = !(rr[c] <= bound[c]);
    return a;
  }

  // Up to 5 work vectors of each precision, shared by the solvers of one `Canyon_function`. A solve
  // uses those of one precision; the others stay empty unless a solver sharing them has a tolerance
  // on the other side of `single_precision_work_tolerance`.
  struct Work_vectors
  {
    std::array<std::vector<float>, 5> single;
    std::array<std::vector<double>, 5> full;
  };
  template <class W> std::array<std::vector<W>, 5>& buffers()
  {
    if constexpr(std::is_same<W, float>::value) return work_->single;
    else return work_->full;
  }

  // The first `vectors` work vectors, n x k (conjugate gradients use 3 of them, BiCGSTAB 5). Their
  // buffers only grow, so that a shared one serves both systems without an allocation per solve.
  template <class W>
  void resize(Eigen::Index n, Eigen::Index k, int sums, std::size_t vectors)
  {
    for(std::size_t v = 0; v < vectors; ++v) {
      std::vector<W>& buffer = buffers<W>()[v];
      if(buffer.size() < std::size_t(n * k)) assign_in_huge_pages(buffer, std::size_t(n * k));
    }
    n_ = n;
    blocks_ = number_of_blocks(n);
    k_ = k;
    partial_.reserve(std::size_t(blocks_ * k * sums));
  }

  // Work vector q as an n x k matrix (after `resize()`).
  template <class W>
  Eigen::Map<Eigen::Matrix<W, Eigen::Dynamic, Eigen::Dynamic> > work(std::size_t q)
  {
    return {buffers<W>()[q].data(), n_, k_};
  }

  // Columns with b = 0 have the solution 0 (a relative residual is undefined there).
  static void zero_trivial_columns(const std::vector<double>& bb, Eigen::MatrixXd& x, std::vector<char>& active)
  {
    for(std::size_t c = 0; c < bb.size(); ++c)
      if(bb[c] == 0) {
        x.col(Eigen::Index(c)).setZero();
        active[c] = 0;
      }
  }

  // Applies f(i, c, sums of block) to every row i and active column c; `sums` quantities per
  // block and column are accumulated, then `column_sums(q)` adds them block by block in order.
  template <class F>
  void run(Eigen::Index n, Eigen::Index k, int sums, const F& f, const std::vector<char>& active = {})
  {
    sums_ = sums;
    partial_.assign(std::size_t(blocks_ * k * (std::max)(sums, 1)), 0.);
    for_each_block(n, [&](std::ptrdiff_t block, std::ptrdiff_t begin, std::ptrdiff_t end) {
      for(Eigen::Index c = 0; c < k; ++c) {
        if(!active.empty() && !active[std::size_t(c)]) continue;
        double s[3] = {0., 0., 0.};
        for(Eigen::Index i = begin; i < end; ++i) f(i, c, s);
        for(int q = 0; q < sums; ++q) partial_[std::size_t((block * k + c) * sums + q)] = s[q];
      }
    });
  }

  // `run()` for a pass that needs A x: row by row, f(i, c, (A x)(i, c), sums of block) for each active
  // column c, with the row read once for all columns. Each column's sums add up in row order, as in `run()`.
  template <class Dense, class F>
  void run_product(const Csr_matrix& A, const Dense& x, int sums, const F& f,
                   const std::vector<char>& active = {}, bool preconditioned = false)
  {
    const Eigen::Index k = x.cols();
    sums_ = sums;
    partial_.assign(std::size_t(blocks_ * k * (std::max)(sums, 1)), 0.);
    for_each_block(x.rows(), [&](std::ptrdiff_t block, std::ptrdiff_t begin, std::ptrdiff_t end) {
      std::vector<double> ax(static_cast<std::size_t>(k)), s(static_cast<std::size_t>(3 * k), 0.);
      for(Eigen::Index i = begin; i < end; ++i) {
        if(preconditioned) A.row_times_all<true>(i, x, ax.data());
        else A.row_times_all(i, x, ax.data());
        for(Eigen::Index c = 0; c < k; ++c)
          if(active.empty() || active[std::size_t(c)]) f(i, c, ax[std::size_t(c)], &s[std::size_t(3 * c)]);
      }
      for(Eigen::Index c = 0; c < k; ++c)
        for(int q = 0; q < sums; ++q) partial_[std::size_t((block * k + c) * sums + q)] = s[std::size_t(3 * c + q)];
    });
  }

  std::vector<double> column_sums(int q) const
  {
    std::vector<double> total(std::size_t(k_), 0.);
    for(Eigen::Index block = 0; block < blocks_; ++block)
      for(Eigen::Index c = 0; c < k_; ++c) total[std::size_t(c)] += partial_[std::size_t((block * k_ + c) * sums_ + q)];
    return total;
  }

  std::shared_ptr<Work_vectors> work_ = std::make_shared<Work_vectors>();
  std::vector<double> partial_;
  Eigen::Index n_ = 0, blocks_ = 0, k_ = 0;
  int sums_ = 0;
  std::size_t iterations_ = 0;
};

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
