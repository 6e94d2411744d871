// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Built-in measure functions u0 (§5.1) on a Discrete_geometry, as plain vectors.

#ifndef CGAL_FEATURE_LINES_INTERNAL_MEASURES_H
#define CGAL_FEATURE_LINES_INTERNAL_MEASURES_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/order_statistics.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

/// (3.7): κ_H(v_i) = 1/A_M Σ_j (cot α_ij + cot β_ij)/4 (v_i - v_j)·n_i, in the normalized units of `g`
/// (multiply by `g.scale` for input units). Positive on convex parts of a mesh with outward normals; 0
/// where A_M = 0.
template <class Geometry>
std::vector<double> mean_curvature(const Geometry& g)
{
  const std::size_t n = g.number_of_vertices();
  std::vector<double> h(n, 0.);
  const std::vector<Vec3> normal = g.vertex_normals();
  for(int axis = 0; axis < 3; ++axis) {
    Eigen::VectorXd x(n);
    for(std::size_t i = 0; i < n; ++i) x[Eigen::Index(i)] = g.point(i)[axis];
    const Eigen::VectorXd kx = g.stiffness * x; // Σ_j w_ij (x_i - x_j)
    for(std::size_t i = 0; i < n; ++i) h[i] += 0.5 * kx[Eigen::Index(i)] * normal[i][axis];
  }
  for(std::size_t i = 0; i < n; ++i) h[i] = g.mixed_area[i] > 0 ? h[i] / g.mixed_area[i] : 0.;
  return h;
}

/// The angle defect of each vertex of `g`: 2π - Σθ inside, π - Σθ on the border.
template <class Geometry>
std::vector<double> angle_defect(const Geometry& g)
{
  std::vector<double> d(g.number_of_vertices());
  for(std::size_t i = 0; i < d.size(); ++i) d[i] = g.vertex_is_border[i] ? CGAL_PI : 2 * CGAL_PI;
  for(std::size_t f = 0; f < g.faces.size(); ++f) {
    const std::array<double, 3> angle = g.corner_angles(f);
    for(int c = 0; c < 3; ++c) d[g.faces[f][c]] -= angle[c];
  }
  return d;
}

/// The Gaussian curvature: the angle defect divided by A_M; 0 where A_M = 0.
template <class Geometry>
std::vector<double> gaussian_curvature(const Geometry& g)
{
  std::vector<double> k(angle_defect(g));
  for(std::size_t i = 0; i < k.size(); ++i) k[i] = g.mixed_area[i] > 0 ? k[i] / g.mixed_area[i] : 0.;
  return k;
}

/// n·v̂ with v̂ = (c - p)/|c - p| the unit view direction at each vertex, for a camera at `camera` (in
/// input coordinates) and the given unit vertex normals; 0 where the camera sits on the vertex.
template <class Geometry>
std::vector<double> view_alignment(const Geometry& g, const Vec3& camera, const std::vector<Vec3>& normals)
{
  std::vector<double> a(g.number_of_vertices(), 0.);
  for(std::size_t i = 0; i < a.size(); ++i) {
    const Vec3 v = camera - g.input_points[i];
    const double l = v.norm();
    a[i] = l > 0 ? normals[i].dot(v) / l : 0.;
  }
  return a;
}

/// (5.2) with the mesh's vertex normals.
template <class Geometry>
std::vector<double> view_alignment(const Geometry& g, const Vec3& camera)
{
  return view_alignment(g, camera, g.vertex_normals());
}

/// The vertex normals after `passes` passes of averaging: each vertex takes the area-weighted sum of the
/// mean normal of its faces, normalized (kept where that sum vanishes). Vertex noise of σ edge lengths
/// tilts a normal by about σ radians; six passes spread the average over roughly six rings.
template <class Geometry>
std::vector<Vec3> smoothed_vertex_normals(const Geometry& g, int passes)
{
  std::vector<Vec3> n = g.vertex_normals();
  std::vector<Vec3> sum(n.size());
  for(int pass = 0; pass < passes; ++pass) {
    std::fill(sum.begin(), sum.end(), Vec3::Zero());
    for(std::size_t f = 0; f < g.faces.size(); ++f) {
      const auto& t = g.faces[f];
      const Vec3 face_mean = g.face_area[f] * (n[t[0]] + n[t[1]] + n[t[2]]);
      for(std::size_t k = 0; k < 3; ++k) sum[t[k]] += face_mean;
    }
    for(std::size_t i = 0; i < n.size(); ++i) {
      const double l = sum[i].norm();
      if(l > 0 && std::isfinite(l)) n[i] = sum[i] / l;
    }
  }
  return n;
}

/// Averaging passes on the normals of `Measure::CONTOUR`, which keep vertex noise from breaking the
/// contour into pieces; chosen on the quality benchmark (benchmark/README.md).
constexpr int contour_normal_smoothing_passes = 6;

/// (5.1) from the view alignment `a` = n·v̂: 1 where |a| < delta, 0 elsewhere.
inline std::vector<double> grazing_band(std::vector<double> a, double delta)
{
  for(double& x : a) x = std::abs(x) < delta ? 1. : 0.;
  return a;
}

/// (5.1): 1 where |n·v̂| < delta, 0 elsewhere.
template <class Geometry>
std::vector<double> contour_intensity(const Geometry& g, const Vec3& camera, double delta)
{
  return grazing_band(view_alignment(g, camera), delta);
}

/// The contour generator n·v̂ = 0 as the jump of u0, from the view alignment `a` = n·v̂ on the vertices of
/// `g`: 0 on back-facing vertices, 1 on front-facing ones, with a linear ramp across the zero of about one
/// edge (half width w = half the median change of n·v̂ along the face edges where it changes sign). The
/// ramp puts the jump, and so the valley of z, where n·v̂ vanishes rather than at edge midpoints; being
/// measured on the mesh, it needs no scale.
template <class Geometry>
std::vector<double> front_facing_ramp(const Geometry& g, std::vector<double> a)
{
  std::vector<double> crossing_steps;
  for(const auto& f : g.faces)
    for(int k = 0; k < 3; ++k) {
      const double x = a[f[k]], y = a[f[(k + 1) % 3]];
      if((x > 0) != (y > 0)) crossing_steps.push_back(std::abs(x - y));
    }
  const double w = 0.5 * median_in_place(crossing_steps);
  for(double& x : a) x = w > 0 ? std::clamp(0.5 + x / (2. * w), 0., 1.) : (x > 0 ? 1. : 0.);
  return a;
}

/// CIE L* (D65, 0..100) of an sRGB colour with channels in [0, 1].
inline double cie_lightness(double r, double g, double b)
{
  auto linear = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  const double y = 0.2126 * linear(r) + 0.7152 * linear(g) + 0.0722 * linear(b);
  const double d = 6. / 29.;
  const double f = y > d * d * d ? std::cbrt(y) : y / (3 * d * d) + 4. / 29.;
  return 116. * f - 16.;
}

/// The default contour threshold δ = cos(3π/8) of (5.1).
inline double default_contour_threshold() { return std::cos(3. * CGAL_PI / 8.); }

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
