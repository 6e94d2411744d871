// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Dihedral angles of mesh edges and their median over the mesh, the noise floor.

#ifndef CGAL_FEATURE_LINES_INTERNAL_DIHEDRAL_ANGLES_H
#define CGAL_FEATURE_LINES_INTERNAL_DIHEDRAL_ANGLES_H

#include <CGAL/Feature_lines/internal/huge_pages.h>
#include <CGAL/Feature_lines/internal/parallel.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// The faces of edge (i, j), into `face`: returns their number if at most 2, else 3.
template <class Geometry>
int edge_faces(const Geometry& g, std::size_t i, std::size_t j, std::size_t (&face)[2])
{
  int k = 0;
  for(std::size_t f : g.vertex_faces[i]) {
    const auto& c = g.faces[f];
    if(c[0] != j && c[1] != j && c[2] != j) continue;
    if(k == 2) return 3;
    face[k++] = f;
  }
  return k;
}

// Cosine of the dihedral angle of mesh edge (i, j), in [-1, 1] (1: flat); 1 on a border or non-manifold edge.
template <class Geometry>
double edge_dihedral_cosine(const Geometry& g, std::size_t i, std::size_t j)
{
  std::size_t face[2];
  if(edge_faces(g, i, j, face) != 2) return 1.;
  return (std::max)(-1., (std::min)(1., g.face_normal(face[0]).dot(g.face_normal(face[1]))));
}

// Unsigned dihedral angle of mesh edge (i, j) in radians (0: flat); 0 on a border or non-manifold edge.
template <class Geometry>
double edge_dihedral_angle(const Geometry& g, std::size_t i, std::size_t j)
{
  return std::acos(edge_dihedral_cosine(g, i, j));
}

// `value(i, j)` for the edges (i, j) of every `stride`-th face of g, three per face, in parallel.
template <class Geometry, class EdgeValue>
std::vector<double> sampled_face_edge_values(const Geometry& g, std::size_t stride, const EdgeValue& value)
{
  const std::size_t n = (g.faces.size() + stride - 1) / stride;
  std::vector<double> v;
  assign_in_huge_pages(v, 3 * n);
  parallel_for_each_index(std::ptrdiff_t(n), [&](std::ptrdiff_t k) {
    const auto& t = g.faces[std::size_t(k) * stride];
    for(int c = 0; c < 3; ++c) v[3 * std::size_t(k) + std::size_t(c)] = value(t[c], t[(c + 1) % 3]);
  });
  return v;
}

// The noise floor: the median dihedral angle over the edges of g (about 0 on a clean CAD mesh, whose
// flat parts dominate; tens of degrees under vertex noise). The arc cosine decreases, so the median
// angle is that of the median cosine: one arc cosine, not one per edge. Each edge is taken from the
// face where it runs from its lower to its higher index.
template <class Geometry>
double median_dihedral_angle(const Geometry& g)
{
  std::vector<double> c = sampled_face_edge_values(g, 1, [&](std::size_t i, std::size_t j) {
    return i < j ? edge_dihedral_cosine(g, i, j) : std::numeric_limits<double>::quiet_NaN();
  });
  c.erase(std::remove_if(c.begin(), c.end(), [](double x) { return std::isnan(x); }), c.end());
  if(c.empty()) return 0.;
  const std::size_t m = c.size() - 1 - c.size() / 2; // the (size / 2)-th smallest angle's cosine, from below
  std::nth_element(c.begin(), c.begin() + std::ptrdiff_t(m), c.end());
  return std::acos(c[m]);
}

// The share of the interior edges of g flatter than `degrees` (0 without interior edges): about half on
// a clean CAD tessellation, whose planar faces are split into exactly coplanar triangles; about 0 on
// scans and smooth or noisy surfaces. Estimated from the edges of at most `max_faces` faces evenly
// spread over the mesh (a share of tens of percent does not need every edge). An edge counts from both
// sides where both its faces are sampled: no bias.
template <class Geometry>
double flat_edge_share(const Geometry& g, double degrees, std::size_t max_faces = 50000)
{
  const double flat_cosine = std::cos(degrees * CGAL_PI / 180.);
  const std::size_t stride = (std::max)(std::size_t(1), g.faces.size() / max_faces);
  const std::vector<double> c = sampled_face_edge_values(g, stride, [&](std::size_t i, std::size_t j) {
    std::size_t face[2];
    return edge_faces(g, i, j, face) == 2 ? g.face_normal(face[0]).dot(g.face_normal(face[1]))
                                          : std::numeric_limits<double>::quiet_NaN(); // border: not counted
  });
  const auto counted = std::count_if(c.begin(), c.end(), [](double x) { return !std::isnan(x); });
  return counted == 0 ? 0. : double(std::count_if(c.begin(), c.end(), [&](double x) { return x > flat_cosine; })) /
                             double(counted);
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_DIHEDRAL_ANGLES_H
