// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The semi-implicit scheme of §3.3.3: one iteration solves the u-system (3.10) with z^n,
// then the z-system (3.11) with u^{n+1}. u may have k channels (a vector-valued measure);
// they share the u-matrix and one canyon function z.

#ifndef CGAL_FEATURE_LINES_INTERNAL_AMBROSIO_TORTORELLI_H
#define CGAL_FEATURE_LINES_INTERNAL_AMBROSIO_TORTORELLI_H

#include <CGAL/Feature_lines/Smoothing_discretization.h>
#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/Fixed_pattern_system.h>
#include <CGAL/Feature_lines/internal/huge_pages.h>
#include <CGAL/Feature_lines/internal/parallel.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

struct Canyon_parameters
{
  // Δt = 0.002 with 10 iterations: the pseudo-time of the paper's 20 × 0.001 with half the solves
  // (benchmark/README.md, "Iterations").
  double alpha = 0.2, beta = 0.18, gamma = 0.5, epsilon = 0.5, time_step = 0.002;
  Smoothing_discretization discretization = Smoothing_discretization::PAPER;

  void check() const
  {
    auto positive = [](double x, const char* name) {
      if(!(std::isfinite(x) && x > 0))
        throw std::invalid_argument(std::string("CGAL::Feature_lines: parameter ") + name +
                                    " must be a positive finite number, got " + std::to_string(x));
    };
    positive(alpha, "alpha");
    positive(beta, "beta");
    positive(gamma, "gamma");
    positive(epsilon, "epsilon");
    positive(time_step, "time_step");
  }
};

/// On a graded mesh a jump of u across a face makes a gradient as many times smaller as the face is wider,
/// and |∇u|² as many times smaller as it has more area, so that z would not react to the creases of its
/// coarse parts. Where the faces around a vertex are on average more than this many times the mean face
/// area of the mesh, |∇u|² in (3.11) is multiplied by the ratio of their area to this ratio × the mean
/// area: the jump across them then weighs as across faces of that area.
constexpr double coarse_face_area_ratio = 2.;

/// The factor of |∇u|² in (3.11) at each vertex of g (see `coarse_face_area_ratio`): 1 but in coarse parts.
/// The area around a vertex is the mean face area of its ring averaged over the vertex and its neighbours:
/// noise stretches single faces (after a midpoint subdivision a vertex inside an input edge has the faces of
/// only two input faces around it), and a graded mesh changes its size over several rings.
template <class Geometry>
std::vector<double> coarse_face_gradient_factors(const Geometry& g)
{
  const std::size_t n = g.number_of_vertices();
  std::vector<double> factor(n, 1.);
  double total = 0.;
  for(double a : g.face_area) total += a;
  if(g.face_area.empty() || !(total > 0)) return factor;
  const double coarse_area = coarse_face_area_ratio * total / double(g.face_area.size());
  std::vector<double> ring_mean(n, 0.);
  for(std::size_t i = 0; i < n; ++i)
    if(!g.vertex_faces[i].empty()) ring_mean[i] = g.ring_area[i] / double(g.vertex_faces[i].size());
  for(std::size_t i = 0; i < n; ++i) {
    const Stiffness_column ring = stiffness_column(g, i); // the 1-ring of i and i itself
    double sum = 0.;
    for(int j : ring) sum += ring_mean[std::size_t(j)];
    if(ring.end() > ring.begin()) factor[i] = (std::max)(1., sum / double(ring.end() - ring.begin()) / coarse_area);
  }
  return factor;
}

/// Solvers that can be told whether the system is symmetric (`Adaptive_sparse_solver::set_symmetric()`).
template <class Solver, class = void>
struct Can_declare_symmetry : std::false_type {};
template <class Solver>
struct Can_declare_symmetry<Solver, std::void_t<decltype(std::declval<Solver&>().set_symmetric(true))> >
  : std::true_type {};

/// Seconds spent in each part of the iterations so far (for the performance benchmark).
struct Step_timings
{
  double u_assembly = 0., u_solve = 0., z_assembly = 0., z_solve = 0.;
};

template <class Geometry, class USolver, class ZSolver>
class Ambrosio_tortorelli
{
  typedef std::chrono::steady_clock Clock;
  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

public:
  typedef Eigen::SparseMatrix<double> Sparse_matrix;

  /// `u0` is n x k (k channels); u starts at u0 and z at 1.
  /// (Taken by value: pass a temporary or `std::move` it, and the measure is not copied.)
  Ambrosio_tortorelli(const Geometry& g, Eigen::MatrixXd u0, const Canyon_parameters& p,
                      const USolver& u_solver, const ZSolver& z_solver)
    : g_(g), gradient_factor_(uneven_factors_or_none(coarse_face_gradient_factors(g))), p_(p), u0_(std::move(u0)), u_(matrix_in_huge_pages(u0_)),
      z_storage_(matrix_in_huge_pages(Eigen::MatrixXd::Ones(Eigen::Index(g.number_of_vertices()), 1))), z_(z_storage_.data(), z_storage_.rows()),
      u_system_(u_solver, g.stiffness, values_, "u-system (3.10)"),
      z_system_(z_solver, g.stiffness, values_, "z-system (3.11)")
  {
    p_.check();
    if(u0_.rows() != Eigen::Index(g.number_of_vertices()) || u0_.cols() < 1)
      throw std::invalid_argument("CGAL::Feature_lines: the measure must have one value per vertex");
    if(!u0_.allFinite())
      throw std::invalid_argument("CGAL::Feature_lines: the measure function has a NaN or infinite value");
    if(p_.discretization == Smoothing_discretization::PAPER && u_system_.stores_lower_triangle_only())
      throw std::invalid_argument("CGAL::Feature_lines: the paper's u-system (3.10) is not symmetric; "
                                  "its solver must not be a symmetric-only solver");
    share_work_vectors(u_system_.solver(), z_system_.solver(), 0); // the systems are solved one after the other
    cache_face_positions();
    if(p_.discretization == Smoothing_discretization::SYMMETRIC) {
      corner_cot_.resize(g.number_of_faces());
      for(std::size_t f = 0; f < corner_cot_.size(); ++f) corner_cot_[f] = g.corner_cotangents(f);
    }
  }

  // The systems and z_ refer to this object's arrays.
  Ambrosio_tortorelli(const Ambrosio_tortorelli&) = delete;
  Ambrosio_tortorelli& operator=(const Ambrosio_tortorelli&) = delete;

  /// One iteration; returns max_i |z_i^{n+1} - z_i^n|.
  double step()
  {
    solve_u();
    solve_z();
    ++iterations_;
    return max_abs_difference(z_, z_prev_.col(0));
  }

  const Eigen::MatrixXd& smoothed() const { return u_; }
  Eigen::Map<const Eigen::VectorXd> canyon() const { return {z_storage_.data(), z_storage_.rows()}; }
  const Eigen::MatrixXd& measure() const { return u0_; }
  std::size_t number_of_iterations() const { return iterations_; }
  /// The matrices of (3.10) and (3.11) for the current u and z, in the 1-ring pattern (for tests and
  /// diagnostics; the iterations assemble them in one shared array).
  Sparse_matrix u_matrix() const
  {
    std::vector<double> a(values_.size());
    assemble_u(a.data());
    return u_system_.matrix(a.data());
  }
  Sparse_matrix z_matrix() const
  {
    std::vector<double> a(values_.size());
    assemble_z(a.data());
    return z_system_.matrix(a.data());
  }
  const Canyon_parameters& parameters() const { return p_; }
  const Step_timings& timings() const { return timings_; }

private:
  double inverse(double a) const { return a > 0 ? 1. / a : 0.; }

  // Σ_channels |∇u_c(v_i)|² with the vertex gradients (3.5): the sums of `vertex_gradient()` per
  // channel, in one pass over the faces of i for up to `max_fused` channels.
  double squared_gradient_norm(std::size_t i, const Eigen::MatrixXd& u) const
  {
    constexpr Eigen::Index max_fused = 4;
    const Eigen::Index k = u.cols();
    double sum = 0.;
    if(k > max_fused) {
      for(Eigen::Index c = 0; c < k; ++c) sum += g_.vertex_gradient(i, u.col(c)).squaredNorm();
      return sum;
    }
    Vec3 grad[max_fused];
    for(Eigen::Index c = 0; c < k; ++c) grad[c].setZero();
    for(std::size_t f : g_.vertex_faces[i]) {
      const auto& t = g_.faces[f];
      const auto& h = g_.hat_gradient[f];
      for(Eigen::Index c = 0; c < k; ++c) {
        const double u2 = u(Eigen::Index(t[2]), c);
        grad[c] += g_.face_area[f] * ((u(Eigen::Index(t[0]), c) - u2) * h[0] + (u(Eigen::Index(t[1]), c) - u2) * h[1]);
      }
    }
    const double a = g_.ring_area[i];
    for(Eigen::Index c = 0; c < k; ++c) sum += (a > 0 ? Vec3(grad[c] / a) : Vec3::Zero()).squaredNorm();
    return sum;
  }

  // The factors of coarse_face_gradient_factors(), or none where all are 1 (a mesh of even faces).
  static std::vector<double> uneven_factors_or_none(std::vector<double> factor)
  {
    if(std::all_of(factor.begin(), factor.end(), [](double f) { return f == 1.; })) factor = {};
    return factor;
  }

  // x holds x^n; makes it the Krylov solver's starting guess for x^{n+1}: x^n + (x^n - x^{n-1}) after the
  // first iteration (the solution moves smoothly in pseudo-time, so this saves Krylov iterations), and
  // stores x^n in `previous`.
  template <class M>
  void start_from_extrapolation(M& x, Eigen::MatrixXd& previous) const
  {
    if(iterations_ == 0) {
      previous = matrix_in_huge_pages(x);
      return;
    }
    parallel_for_each_index(x.rows(), [&](std::ptrdiff_t i) {
      for(Eigen::Index c = 0; c < x.cols(); ++c) {
        const double current = x(i, c);
        x(i, c) = 2. * current - previous(i, c);
        previous(i, c) = current;
      }
    });
  }

  template <class Solver>
  static void declare_symmetry(Solver& s, bool symmetric)
  {
    if constexpr(Can_declare_symmetry<Solver>::value) s.set_symmetric(symmetric);
  }

  template <class A, class B> // solvers that can share their work vectors (such as the two default ones)
  static auto share_work_vectors(A& a, B& b, int) -> decltype(a.share_work_vectors_with(b), void())
  { a.share_work_vectors_with(b); }
  template <class A, class B>
  static void share_work_vectors(A&, B&, long) {}

  void cache_face_positions()
  {
    // Both systems have the stiffness pattern, so one table of positions serves both. Each is kept as
    // its offset in its row, in 16 bits (a third of the memory of int positions); a mesh with a
    // vertex of valence above 65534 keeps int positions instead.
    const auto& F = g_.faces;
    const int* row_start = g_.stiffness.outerIndexPtr();
    bool short_rows = true;
    for(Eigen::Index i = 0; i < g_.stiffness.outerSize(); ++i)
      short_rows = short_rows && row_start[i + 1] - row_start[i] <= 65535;
    if(short_rows) assign_in_huge_pages(face_offset_, F.size());
    else assign_in_huge_pages(face_position_, F.size());
    parallel_for_each_index(std::ptrdiff_t(F.size()), [&](std::ptrdiff_t f) {
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b) {
          if(a == b) continue;
          const std::size_t i = F[std::size_t(f)][a];
          const Eigen::Index k = u_system_.position(Eigen::Index(i), Eigen::Index(F[std::size_t(f)][b]));
          if(short_rows) face_offset_[std::size_t(f)][slot(a, b)] = std::uint16_t(k - row_start[i]);
          else face_position_[std::size_t(f)][slot(a, b)] = int(k);
        }
    });
  }

  // Where the entry (corner a, corner b != a) of a face is kept in `face_offset_` or `face_position_`
  // (the diagonal entries are at `diagonal_position()`).
  static int slot(int a, int b) { return 2 * a + (b > a ? b - 1 : b); }

  // The position of entry (F[f][a], F[f][b]), a != b, in the value array; `row_begin` is where row F[f][a] starts.
  Eigen::Index value_position(std::size_t f, int a, int b, Eigen::Index row_begin) const
  {
    return face_position_.empty() ? row_begin + face_offset_[f][slot(a, b)] : face_position_[f][slot(a, b)];
  }

  void solve_u()
  {
    auto start = Clock::now();
    const bool first_symmetric = first_u_system_is_symmetric();
    if(first_symmetric) assemble_first_u(u_system_.values());
    else assemble_u(u_system_.values());
    // Told before each solve: copies of one solver given for both systems share what they are told.
    declare_symmetry(u_system_.solver(), first_symmetric || p_.discretization == Smoothing_discretization::SYMMETRIC);
    timings_.u_assembly += seconds_since(start);
    start = Clock::now();
    start_from_extrapolation(u_, u_prev_);
    // The right-hand side u^n + γΔt u0 (times A_M in SYMMETRIC and in the first system) is evaluated
    // where the solver reads it, u^n being in u_prev_ now: not stored, an n x k array less.
    const double gt = p_.gamma * p_.time_step;
    const bool lumped_mass = first_symmetric || p_.discretization == Smoothing_discretization::SYMMETRIC;
    u_system_.solve(Eigen::MatrixXd::NullaryExpr(u_.rows(), u_.cols(), [this, gt, lumped_mass](Eigen::Index i, Eigen::Index c) {
      const double b = u_prev_(i, c) + gt * u0_(i, c);
      const double m = g_.mixed_area[std::size_t(i)];
      return lumped_mass && m > 0 ? b * m : b;
    }), u_);
    timings_.u_solve += seconds_since(start);
  }

  // z starts at 1, so that the first system (3.10) has no coupling term and its rows times A_M make the
  // symmetric positive definite A_M (1 + γΔt) + βΔt K, the same solution: a solver that can be told so
  // then takes conjugate gradients (one product per iteration, against BiCGSTAB's two). Every vertex
  // needs an area for it (a vertex without one keeps the identity row of (3.10)).
  bool first_u_system_is_symmetric() const
  {
    return iterations_ == 0 && p_.discretization == Smoothing_discretization::PAPER &&
           Can_declare_symmetry<USolver>::value &&
           std::all_of(g_.mixed_area.begin(), g_.mixed_area.end(), [](double m) { return m > 0; });
  }

  // The first system of (3.10) times A_M (see `first_u_system_is_symmetric()`), into A.
  void assemble_first_u(double* A) const
  {
    const double gt = p_.gamma * p_.time_step;
    assemble_scaled_stiffness(A, p_.beta * p_.time_step, u_system_,
                              [&](std::size_t i) { return g_.mixed_area[i] * (1. + gt); });
  }

  // c K plus `diagonal(i)` on each diagonal entry, into A laid out as `system`'s values (a gather by rows).
  template <class System, class Diagonal>
  void assemble_scaled_stiffness(double* A, double c, const System& system, const Diagonal& diagonal) const
  {
    const Sparse_matrix& K = g_.stiffness;
    parallel_for_each_index(z_.size(), [&](std::ptrdiff_t i) {
      for(Eigen::Index k = K.outerIndexPtr()[i]; k < K.outerIndexPtr()[i + 1]; ++k) A[k] = c * K.valuePtr()[k];
      A[system.diagonal_position(i)] += diagonal(std::size_t(i));
    });
  }

  // The matrix of (3.10) with the current z, into A.
  void assemble_u(double* A) const
  {
    const double bt = p_.beta * p_.time_step, gt = p_.gamma * p_.time_step;
    if(p_.discretization == Smoothing_discretization::PAPER) {
      assemble_paper_u(A, bt, 1. + gt);
    } else {
      assemble_symmetric_u(A, bt);
      parallel_for_each_index(z_.size(), [&](std::ptrdiff_t i) {
        const double m = g_.mixed_area[std::size_t(i)];
        A[u_system_.diagonal_position(i)] += (m > 0 ? m : 1.) * (1. + gt); // a vertex without area keeps (3.10)'s identity row
      });
    }
  }

  // Every loop below is a gather: vertex i writes only the entries of row i (A's values are kept
  // by rows in the stiffness pattern, whose column i lists the j of the 1-ring), hence parallel and
  // deterministic.

  // (3.10): a_ij = δ_ij(1 + γΔt) + βΔt [ z_i²/A_M(i) K_ij - 2 z_i/A(i)² ⟨G_z(i), Σ_{T∋i,j} |T| ∇φ_jT⟩ ],
  // with K the cotangent stiffness (K_ii = Σ w_ij, K_ij = -w_ij) and G_z(i) = Σ_{T∋i} |T| ∇z|_T.
  void assemble_paper_u(double* A, double bt, double diagonal) const
  {
    // K is symmetric bit for bit, so its value k in column i is K_ij as well as K_ji.
    const Sparse_matrix& K = g_.stiffness;
    parallel_for_each_index(z_.size(), [&](std::ptrdiff_t i) {
      for(Eigen::Index k = K.outerIndexPtr()[i]; k < K.outerIndexPtr()[i + 1]; ++k)
        A[k] = K.valuePtr()[k] * bt * z_[i] * z_[i] * inverse(g_.mixed_area[std::size_t(i)]);
      // G_z(i) / A(i)^2 = ∇z(v_i) / A(i), with the vertex gradient (3.5) (0 where A(i) = 0)
      const Vec3 grad_z = g_.vertex_gradient(std::size_t(i), z_);
      const double coupling = bt * 2. * z_[i] * inverse(g_.ring_area[std::size_t(i)]);
      const Eigen::Index row_begin = K.outerIndexPtr()[i], diagonal_position = u_system_.diagonal_position(i);
      for(std::size_t f : g_.vertex_faces[std::size_t(i)]) {
        const int a = g_.corner_of(f, std::size_t(i));
        const double d0 = grad_z.dot(g_.hat_gradient[f][0]), d1 = grad_z.dot(g_.hat_gradient[f][1]);
        const double dot[3] = {d0, d1, -(d0 + d1)}; // ⟨∇z, ∇φ_b⟩, the three ∇φ summing to 0
        const double w = coupling * g_.face_area[f];
        A[diagonal_position] -= w * dot[a];
        for(int b : {(a + 1) % 3, (a + 2) % 3}) A[value_position(f, a, b, row_begin)] -= w * dot[b];
      }
      A[diagonal_position] += diagonal;
    });
  }

  // Symmetric variant: βΔt K(z²) with K(z²)_ij = Σ_T z̄_T² |T| ∇φ_i·∇φ_j (z̄_T² = mean of z² on T),
  // i.e. the cotangent stiffness with per-face weights; the mass is lumped (diag A_M).
  void assemble_symmetric_u(double* A, double bt) const
  {
    std::fill(A, A + g_.stiffness.nonZeros(), 0.);
    parallel_for_each_index(z_.size(), [&](std::ptrdiff_t i) {
      const Eigen::Index row_begin = g_.stiffness.outerIndexPtr()[i], diagonal_position = u_system_.diagonal_position(i);
      for(std::size_t f : g_.vertex_faces[std::size_t(i)]) {
        const auto& t = g_.faces[f];
        double z2 = 0.;
        for(std::size_t v : t) z2 += z_[Eigen::Index(v)] * z_[Eigen::Index(v)] / 3.;
        // Row i of the face's stiffness: the edge (a, b) weighs the cotangent of the corner opposite it.
        const int a = g_.corner_of(f, std::size_t(i));
        for(int b : {(a + 1) % 3, (a + 2) % 3}) {
          const double e = 0.5 * bt * z2 * corner_cot_[f][3 - a - b];
          A[value_position(f, a, b, row_begin)] -= e;
          A[diagonal_position] += e;
        }
      }
    });
  }

  // (3.11) multiplied by A_M(i), which makes it symmetric positive definite:
  // [A_M (1 + αΔt/ε + βΔt f|∇u|²)]_ii + εαΔt K, right-hand side A_M (z^n + αΔt/ε), with f the factor of
  // coarse faces (coarse_face_gradient_factors(); 1 on a mesh of even faces).
  void solve_z()
  {
    auto start = Clock::now();
    assemble_z(z_system_.values());
    timings_.z_assembly += seconds_since(start);
    start = Clock::now();
    start_from_extrapolation(z_storage_, z_prev_);
    declare_symmetry(z_system_.solver(), true);
    const double at = p_.alpha * p_.time_step;
    z_system_.solve(Eigen::MatrixXd::NullaryExpr(z_.size(), 1, [this, at](Eigen::Index i, Eigen::Index) { // z^n is in z_prev_
      const double m = g_.mixed_area[std::size_t(i)];
      return (m > 0 ? m : 1.) * (z_prev_(i, 0) + at / p_.epsilon);
    }), z_storage_);
    timings_.z_solve += seconds_since(start);
  }

  // The matrix of (3.11) with the current u and z, into A.
  void assemble_z(double* A) const
  {
    const double at = p_.alpha * p_.time_step, bt = p_.beta * p_.time_step;
    assemble_scaled_stiffness(A, p_.epsilon * at, z_system_, [&](std::size_t i) {
      const double m = g_.mixed_area[i];
      const double w = m > 0 ? m : 1.; // a vertex without area keeps the unscaled row of (3.11)
      const double f = gradient_factor_.empty() ? 1. : gradient_factor_[i];
      return w * (1. + at / p_.epsilon + (m > 0 ? bt * f * squared_gradient_norm(i, u_) : 0.));
    });
  }

  const Geometry& g_;
  const std::vector<double> gradient_factor_; // of |∇u|² in (3.11), coarse_face_gradient_factors(); empty if all 1
  Canyon_parameters p_;
  Eigen::MatrixXd u0_, u_;
  Eigen::MatrixXd z_storage_;     // z, as the n x 1 matrix the solver writes in place
  Eigen::Map<Eigen::VectorXd> z_; // ... seen as a vector
  Eigen::MatrixXd u_prev_, z_prev_;          // u^{n-1} and z^{n-1} during an iteration, u^n and z^n after it
  std::vector<double> values_; // the matrix of the system being solved: u's, then z's
  Fixed_pattern_system<USolver> u_system_;
  Fixed_pattern_system<ZSolver> z_system_;
  std::vector<std::array<std::uint16_t, 6> > face_offset_; // (corner a, corner b != a) -> offset in row a's values,
  std::vector<std::array<int, 6> > face_position_;         // or the value's index (rows longer than 65535)
  std::vector<std::array<double, 3> > corner_cot_; // SYMMETRIC only: the cotangents of each face
  std::size_t iterations_ = 0;
  Step_timings timings_;
};

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
