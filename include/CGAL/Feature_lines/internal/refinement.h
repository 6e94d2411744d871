// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Internal midpoint subdivision (DESIGN §4.7). On a coarse mesh nearly every vertex touches a
// crease, so a per-vertex z cannot say which edges are creases; splitting every triangle in
// four (the surface is unchanged) until the features are several edges apart fixes that.

#ifndef CGAL_FEATURE_LINES_INTERNAL_REFINEMENT_H
#define CGAL_FEATURE_LINES_INTERNAL_REFINEMENT_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

typedef CGAL::Simple_cartesian<double> Refined_kernel;
typedef CGAL::Surface_mesh<Refined_kernel::Point_3> Refined_mesh;

/// Refinement stops before the mesh would exceed this many faces.
constexpr std::size_t max_refined_faces = 250000;

/// The refined mesh; vertex i < n of the input keeps index i, every other vertex is the midpoint
/// of `parents[i - n]` (indices of earlier vertices).
struct Refinement
{
  Refined_mesh mesh;
  std::size_t input_vertices = 0;
  std::vector<std::pair<std::size_t, std::size_t> > parents;

  /// Values at the input vertices carried to every refined vertex by linear interpolation.
  Eigen::MatrixXd interpolate(const Eigen::MatrixXd& input) const
  {
    Eigen::MatrixXd out(Eigen::Index(input_vertices + parents.size()), input.cols());
    out.topRows(input.rows()) = input;
    for(std::size_t k = 0; k < parents.size(); ++k)
      out.row(Eigen::Index(input_vertices + k)) =
          0.5 * (out.row(Eigen::Index(parents[k].first)) + out.row(Eigen::Index(parents[k].second)));
    return out;
  }
};

/// Number of midpoint subdivisions that bring the mean edge length to at most
/// `relative_edge_length` times the bbox diagonal, without exceeding `max_faces` faces.
template <class Geometry>
int refinement_levels(const Geometry& g, double relative_edge_length, std::size_t max_faces)
{
  if(!(relative_edge_length > 0) || g.bbox_diagonal <= 0) return 0;
  int levels = 0;
  double edge = g.mean_edge_length;
  std::size_t faces = g.number_of_faces();
  while(edge > relative_edge_length * g.bbox_diagonal && 4 * faces <= max_faces) {
    edge *= 0.5;
    faces *= 4;
    ++levels;
  }
  return levels;
}

/// Splits every face of `g` in four, `levels` times. Returns nothing where the soup does not
/// make a valid Surface_mesh (non-manifold input): the caller then works on the input.
template <class Geometry>
std::optional<Refinement> refine(const Geometry& g, int levels)
{
  Refinement r;
  r.input_vertices = g.number_of_vertices();
  std::vector<Vec3> points = g.input_points;
  std::vector<std::array<std::size_t, 3> > faces;
  for(const auto& t : g.faces) faces.push_back({t[0], t[1], t[2]});
  for(int level = 0; level < levels; ++level) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> midpoint_of;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
      const auto found = midpoint_of.find(key);
      if(found != midpoint_of.end()) return found->second;
      points.push_back(0.5 * points[a] + 0.5 * points[b]); // no overflow near DBL_MAX
      r.parents.push_back(key);
      return midpoint_of[key] = points.size() - 1;
    };
    std::vector<std::array<std::size_t, 3> > finer;
    finer.reserve(4 * faces.size());
    for(const auto& t : faces) {
      const std::size_t a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      finer.push_back({t[0], a, c});
      finer.push_back({t[1], b, a});
      finer.push_back({t[2], c, b});
      finer.push_back({a, b, c});
    }
    faces.swap(finer);
  }
  r.mesh.reserve(points.size(), 3 * faces.size() / 2 + points.size(), faces.size());
  for(const Vec3& p : points) r.mesh.add_vertex(Refined_kernel::Point_3(p.x(), p.y(), p.z()));
  for(const auto& t : faces) {
    typedef Refined_mesh::Vertex_index V;
    if(r.mesh.add_face(V(Refined_mesh::size_type(t[0])), V(Refined_mesh::size_type(t[1])),
                       V(Refined_mesh::size_type(t[2]))) == Refined_mesh::null_face())
      return std::nullopt;
  }
  return r;
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
