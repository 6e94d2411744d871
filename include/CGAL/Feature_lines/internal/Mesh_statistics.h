// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Statistics of a mesh that decide how it is processed (Input_analysis.h) and that the stages read:
// per-edge fold and per-face quality, and, cached once asked, the dihedral angles of the interior
// edges, their median (the noise floor), the first quartile of the face qualities and the median fold.

#ifndef CGAL_FEATURE_LINES_INTERNAL_MESH_STATISTICS_H
#define CGAL_FEATURE_LINES_INTERNAL_MESH_STATISTICS_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/dihedral_angles.h>
#include <CGAL/Feature_lines/internal/order_statistics.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

/// The fold of interior edge (i, j) of two faces: the larger of the distances of each face's far
/// corner from the other face's plane, in input units; max(h1, h2) sin θ for faces of heights h1, h2
/// meeting at the angle θ. Vertex noise of deviation σ turns the normal of a triangle of height h by
/// about σ/h: between the thin triangles of a CAD tessellation it makes dihedral angles of tens of
/// degrees, but a fold no larger than their heights.
template <class Geometry>
double edge_fold(const Geometry& g, std::size_t i, std::size_t j, const std::size_t (&face)[2])
{
  auto far_corner = [&](std::size_t f) {
    const auto& c = g.faces[f];
    return c[0] != i && c[0] != j ? c[0] : c[1] != i && c[1] != j ? c[1] : c[2];
  };
  double fold = 0.;
  for(int a = 0; a < 2; ++a) // a unit normal (or 0 for a degenerate face), so the distance is in input units
    fold = (std::max)(fold, std::abs(g.face_normal(face[a]).dot(g.input_points[far_corner(face[1 - a])] - g.input_points[i])));
  return fold;
}

/// The fold of edge (i, j); 0 on a border or non-manifold edge.
template <class Geometry>
double edge_fold(const Geometry& g, std::size_t i, std::size_t j)
{
  std::size_t face[2];
  return edge_faces(g, i, j, face) == 2 ? edge_fold(g, i, j, face) : 0.;
}

/// The shape quality of face f of g: 4√3 area / (sum of squared edge lengths), 1 for an equilateral
/// triangle, 0 for a degenerate one.
template <class Geometry>
double face_quality(const Geometry& g, std::size_t f)
{
  const auto& t = g.faces[f];
  const Vec3 &a = g.input_points[t[0]], &b = g.input_points[t[1]], &c = g.input_points[t[2]];
  const double squares = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return squares > 0 ? 2. * std::sqrt(3.) * (b - a).cross(c - a).norm() / squares : 0.;
}

/// Calls `f(i, j, face)` once for each interior edge (i, j) of g, i < j, with its two faces.
template <class Geometry, class F>
void for_each_interior_edge(const Geometry& g, const F& f)
{
  std::size_t face[2];
  for(const auto& t : g.faces)
    for(int k = 0; k < 3; ++k) {
      const std::size_t i = t[k], j = t[(k + 1) % 3];
      if(i < j && edge_faces(g, i, j, face) == 2) f(i, j, face);
    }
}

/// The statistics of one geometry, each computed on first request and kept (not thread-safe: ask
/// from one thread). The geometry must outlive this object.
template <class Geometry>
class Mesh_statistics
{
public:
  explicit Mesh_statistics(const Geometry& g) : g_(g) {}

  const Geometry& geometry() const { return g_; }

  /// The noise floor: the median dihedral angle over the edges, in radians (about 0 on a clean CAD
  /// mesh, whose flat parts dominate; tens of degrees under vertex noise).
  double median_dihedral_angle_radians() const
  {
    if(!median_angle_) median_angle_ = median_dihedral_angle(g_);
    return *median_angle_;
  }

  /// The share of the interior edges flatter than `degrees` (not cached: asked once, with one angle).
  double flat_edge_share(double degrees) const { return internal::flat_edge_share(g_, degrees); }

  /// The dihedral angles of the interior edges, in degrees.
  const std::vector<double>& interior_dihedral_angles_degrees() const
  {
    if(!angles_) {
      angles_.emplace();
      for_each_interior_edge(g_, [&](std::size_t i, std::size_t j, const std::size_t (&)[2]) {
        angles_->push_back(edge_dihedral_angle(g_, i, j) * 180. / CGAL_PI);
      });
    }
    return *angles_;
  }

  /// The first quartile of the face qualities (1 without faces): low on CAD tessellations made of
  /// long thin triangles, high on well-shaped meshes.
  double first_quartile_face_quality() const
  {
    if(!quality_quartile_) {
      std::vector<double> q(g_.faces.size());
      for(std::size_t f = 0; f < q.size(); ++f) q[f] = face_quality(g_, f);
      quality_quartile_ = q.empty() ? 1. : kth_smallest(q, q.size() / 4);
    }
    return *quality_quartile_;
  }

  /// The median fold over the interior edges (0 if none), in input units: the scale of the noise
  /// where most edges are flat.
  double median_edge_fold() const
  {
    if(!median_fold_) {
      std::vector<double> folds;
      for_each_interior_edge(g_, [&](std::size_t i, std::size_t j, const std::size_t (&face)[2]) {
        folds.push_back(edge_fold(g_, i, j, face));
      });
      median_fold_ = median_in_place(folds);
    }
    return *median_fold_;
  }

  /// The median length of the face edges (0 without faces), in input units; on a uniform mesh about the
  /// mean edge length, under noise too, and smaller than it on a graded mesh.
  double median_edge_length() const
  {
    if(!median_edge_) {
      std::vector<double> lengths;
      lengths.reserve(3 * g_.faces.size());
      for(const auto& t : g_.faces)
        for(int c = 0; c < 3; ++c) lengths.push_back((g_.input_points[t[c]] - g_.input_points[t[(c + 1) % 3]]).stableNorm());
      median_edge_ = median_in_place(lengths);
    }
    return *median_edge_;
  }

private:
  const Geometry& g_;
  mutable std::optional<double> median_angle_, quality_quartile_, median_fold_, median_edge_;
  mutable std::optional<std::vector<double> > angles_;
};

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_MESH_STATISTICS_H
