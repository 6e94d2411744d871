// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The quadratic fit (4.1) of z at each ROI vertex and its eigen-decomposition (4.2), μ1 ← μ1/(2λ1).

#ifndef CGAL_FEATURE_LINES_INTERNAL_VALLEY_FIT_H
#define CGAL_FEATURE_LINES_INTERNAL_VALLEY_FIT_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/parallel.h>
#include <CGAL/Feature_lines/internal/valley_roi.h>
#include <CGAL/Feature_lines/internal/valley_tuning.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// Least squares (4.1) over `ring`; false if the 5x5 normal system is rank-deficient.
template <class Geometry, class Ring>
bool fit_quadratic(const Geometry& g, const std::vector<double>& z, std::size_t i,
                   const Ring& ring, const Vec3& t1, const Vec3& t2,
                   double h, Eigen::Matrix<double, 5, 1>& a)
{
  if(ring.size() < 5) return false;
  Eigen::MatrixXd m(ring.size(), 5);
  Eigen::VectorXd rhs(ring.size());
  Eigen::Index r = 0;
  for(std::size_t j : ring) {
    const Vec3 d = (g.point(j) - g.point(i)) / h; // ξ, η in mean edge lengths
    const double xi = d.dot(t1), eta = d.dot(t2);
    m.row(r) << xi * xi, 2 * xi * eta, eta * eta, xi, eta;
    rhs[r++] = z[j] - z[i]; // z̄_j = z_j - z_i
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  qr.setThreshold(Valley_tuning::fit_relative_rank_tolerance);
  if(qr.rank() < 5) return false;
  a = qr.solve(rhs);
  return a.allFinite();
}

// The frame of ROI vertex i: ẽ1 across the valley, λ1 and μ1/(2λ1) (`h`: the mean edge length in g.point() units).
template <class Geometry>
Valley_frame fit_valley_frame(const Geometry& g, const Valley_roi& t, const std::vector<double>& z,
                              std::size_t i, double h)
{
  Valley_frame f;
  const Vec3 n = g.vertex_normal(i);
  if(n.squaredNorm() < 0.5) return f; // no normal, no tangent plane
  const Vec3 axis = std::abs(n[0]) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  f.t1 = n.cross(axis).normalized();
  f.t2 = n.cross(f.t1);
  Eigen::Matrix<double, 5, 1> a;
  // 1-ring first; the 2-ring where the 1-ring has fewer than the 5 points (4.1) needs or is degenerate.
  if(!fit_quadratic(g, z, i, t.neighbours(i), f.t1, f.t2, h, a) &&
     !fit_quadratic(g, z, i, two_ring(g, t, i), f.t1, f.t2, h, a))
    return f;
  Eigen::Matrix2d A;
  A << a[0], a[1], a[1], a[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(A); // ascending eigenvalues
  f.lambda1 = eig.eigenvalues()[1];
  f.lambda2 = eig.eigenvalues()[0];
  const Eigen::Vector2d u1 = eig.eigenvectors().col(1); // μ2 (along u2) is not needed
  double mu1 = u1.dot(Eigen::Vector2d(a[3], a[4])); // (μ1 μ2) = (u1 u2)^-1 (a1 a2), U orthonormal
  f.e1 = u1[0] * f.t1 + u1[1] * f.t2;
  // A fixed generic reference orients ẽ1 (and μ1 with it) the same way at neighbouring
  // vertices; the edge tests still flip per edge, the vertex tracing uses it to break ties.
  const double* reference = Valley_tuning::e1_reference_direction;
  if(f.e1.dot(Vec3(reference[0], reference[1], reference[2])) < 0) { f.e1 = -f.e1; mu1 = -mu1; }
  // λ1 ≈ 0 means no valley across (and μ1/(2λ1) would blow up): not a candidate.
  if(!(f.lambda1 > Valley_tuning::min_lambda1_per_edge2)) return f;
  f.mu1 = mu1 / (2 * f.lambda1); // μ1 ← μ1/(2λ1)
  f.valid = std::isfinite(f.mu1);
  if(f.valid) f.along = n.cross(f.e1);
  return f;
}

// The frames of all ROI vertices (`h`: the mean edge length in g.point() units). Each fit reads the
// mesh and writes its own frame: the same with any number of threads.
template <class Geometry>
void fit_valley_frames(const Geometry& g, Valley_roi& t, const std::vector<double>& z, double h)
{
  t.frames.resize(t.vertices.size());
  parallel_for_each_index(std::ptrdiff_t(t.vertices.size()), [&](std::ptrdiff_t a) {
    t.frames[std::size_t(a)] = fit_valley_frame(g, t, z, t.vertices[std::size_t(a)], h);
  });
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_VALLEY_FIT_H
