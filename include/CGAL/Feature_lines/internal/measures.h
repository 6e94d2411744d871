// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Built-in measure functions u0 (§5.1) on a Discrete_geometry, as plain vectors.

#ifndef CGAL_FEATURE_LINES_INTERNAL_MEASURES_H
#define CGAL_FEATURE_LINES_INTERNAL_MEASURES_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

/// Unit view direction v̂ = (c - p)/|c - p| at each vertex, for a camera at `camera`
/// (in input coordinates); 0 where the camera sits on the vertex.
template <class Geometry>
std::vector<double> view_alignment(const Geometry& g, const Vec3& camera)
{
  std::vector<double> a(g.number_of_vertices(), 0.);
  for(std::size_t i = 0; i < a.size(); ++i) {
    const Vec3 v = camera - g.input_points[i];
    const double l = v.norm();
    a[i] = l > 0 ? g.vertex_normal[i].dot(v) / l : 0.;
  }
  return a;
}

/// (5.1): 1 where |n·v̂| < delta, 0 elsewhere.
template <class Geometry>
std::vector<double> contour_intensity(const Geometry& g, const Vec3& camera, double delta)
{
  std::vector<double> c = view_alignment(g, camera);
  for(double& x : c) x = std::abs(x) < delta ? 1. : 0.;
  return c;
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
