// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The surface the canyon function is computed on, with the transfers of per-vertex values between it
// and the input: the input itself (`Input_surface`), or the input refined by midpoint subdivision
// (`Refined_surface`). On a coarse mesh nearly every vertex touches a crease, so a per-vertex z cannot
// say which edges are creases; splitting every triangle in four (the surface is unchanged) until the
// features are several edges apart fixes that.

#ifndef CGAL_FEATURE_LINES_INTERNAL_REFINED_SURFACE_H
#define CGAL_FEATURE_LINES_INTERNAL_REFINED_SURFACE_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Core>

#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

typedef CGAL::Simple_cartesian<double> Refined_kernel;
typedef CGAL::Surface_mesh<Refined_kernel::Point_3> Refined_mesh;

/// The input's own geometry as the surface of the canyon function: the transfers are identities.
class Input_surface
{
public:
  static constexpr bool is_refined = false;
  explicit Input_surface(const Surface_geometry& g) : g_(g) {}
  const Surface_geometry& geometry() const { return g_; }
  int levels() const { return 0; }
  /// Values per input vertex (rows in the input's index order) on this surface's vertices.
  const Eigen::MatrixXd& to_fine(const Eigen::MatrixXd& at_input) const { return at_input; }
  /// Values per vertex of this surface at the input vertices (both in the input's index order).
  const Eigen::MatrixXd& to_input(const Eigen::MatrixXd& at_fine) const { return at_fine; }

private:
  const Surface_geometry& g_;
};

/// The input refined `levels` times by midpoint subdivision, its geometry, and the support of each of
/// its vertices on the input: an input vertex, the inside of an input edge, or the inside of a face.
/// Made by `refine_surface()`; not copied or moved (its geometry refers to its mesh).
class Refined_surface
{
public:
  static constexpr bool is_refined = true;
  /// Input vertex u is (u, u), the inside of input edge (u < v) is (u, v), the inside of a face (-1, -1).
  typedef std::pair<long, long> Support;

  Refined_surface(const Refined_surface&) = delete;
  Refined_surface& operator=(const Refined_surface&) = delete;

  const Surface_geometry& geometry() const { return *geometry_; }
  int levels() const { return levels_; }
  std::size_t number_of_input_vertices() const { return input_vertices_; }
  /// The support of each refined vertex, in the order of `vertices(mesh)` (input vertices first).
  const std::vector<Support>& support() const { return support_; }

  /// Values at the input vertices (rows in the input's index order) carried to every refined vertex
  /// by linear interpolation, in the refined geometry's index order.
  Eigen::MatrixXd to_fine(const Eigen::MatrixXd& at_input) const
  {
    Eigen::MatrixXd out(Eigen::Index(input_vertices_ + parents_.size()), at_input.cols());
    out.topRows(at_input.rows()) = at_input;
    for(std::size_t k = 0; k < parents_.size(); ++k)
      out.row(Eigen::Index(input_vertices_ + k)) =
          0.5 * (out.row(Eigen::Index(parents_[k].first)) + out.row(Eigen::Index(parents_[k].second)));
    return geometry_->rows_from_mesh_order(out);
  }
  /// Values at the refined vertices (the geometry's index order) at the input vertices (the input's
  /// index order, which the refined mesh keeps for them, first).
  Eigen::MatrixXd to_input(const Eigen::MatrixXd& at_fine) const
  {
    return geometry_->rows_in_mesh_order(at_fine).topRows(Eigen::Index(input_vertices_));
  }
  /// The mean of `at_fine` (the geometry's index order) over the refined vertices inside each input
  /// edge (u < v).
  std::map<Support, double> mean_inside_input_edges(const std::vector<double>& at_fine) const
  {
    std::map<Support, std::pair<double, int> > sums;
    std::size_t k = 0;
    for(auto v : vertices(mesh_)) {
      const Support& s = support_[k++];
      if(s.first >= 0 && s.first != s.second) {
        auto& e = sums[s];
        e.first += at_fine[geometry_->index(v)];
        ++e.second;
      }
    }
    std::map<Support, double> means;
    for(const auto& e : sums) means.emplace_hint(means.end(), e.first, e.second.first / e.second.second);
    return means;
  }

  template <class T>
  friend std::unique_ptr<const Refined_surface> refine_surface(const Basic_surface_geometry<T>&, int, double);

private:
  Refined_surface() = default;

  // The support of the midpoint of two vertices of supports a and b.
  static Support midpoint_support(const Support& a, const Support& b)
  {
    auto is_vertex = [](const Support& s) { return s.first >= 0 && s.first == s.second; };
    if(is_vertex(a) && is_vertex(b)) return {(std::min)(a.first, b.first), (std::max)(a.first, b.first)};
    if(is_vertex(a) && b.first >= 0 && (a.first == b.first || a.first == b.second)) return b;
    if(is_vertex(b) && a.first >= 0 && (b.first == a.first || b.first == a.second)) return a;
    if(a.first >= 0 && a == b) return a;
    return {-1, -1};
  }

  Refined_mesh mesh_;
  std::optional<Discrete_geometry<Refined_mesh> > geometry_;
  std::size_t input_vertices_ = 0;
  int levels_ = 0;
  std::vector<std::pair<std::size_t, std::size_t> > parents_; // vertex n + k is the midpoint of parents_[k]
  std::vector<Support> support_;
};

/// Splits every face of the input of geometry `g` in four, `levels` times, and computes the geometry
/// of the result (`unit` as in `Discrete_geometry`). Null where the faces do not make a valid
/// Surface_mesh (non-manifold input): the caller then works on the input.
template <class T>
std::unique_ptr<const Refined_surface> refine_surface(const Basic_surface_geometry<T>& g, int levels, double unit)
{
  std::unique_ptr<Refined_surface> r(new Refined_surface());
  r->levels_ = levels;
  r->input_vertices_ = g.number_of_vertices();
  std::vector<Vec3> points = g.input_points;
  for(std::size_t i = 0; i < r->input_vertices_; ++i) r->support_.push_back({long(i), long(i)});
  std::vector<std::array<std::size_t, 3> > faces;
  for(const auto& t : g.faces) faces.push_back({t[0], t[1], t[2]});
  for(int level = 0; level < levels; ++level) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> midpoint_of;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
      const auto found = midpoint_of.find(key);
      if(found != midpoint_of.end()) return found->second;
      points.push_back(0.5 * points[a] + 0.5 * points[b]); // no overflow near DBL_MAX
      r->parents_.push_back(key);
      r->support_.push_back(Refined_surface::midpoint_support(r->support_[a], r->support_[b]));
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
  Refined_mesh& m = r->mesh_;
  m.reserve(points.size(), 3 * faces.size() / 2 + points.size(), faces.size());
  for(const Vec3& p : points) m.add_vertex(Refined_kernel::Point_3(p.x(), p.y(), p.z()));
  for(const auto& t : faces) {
    typedef Refined_mesh::Vertex_index V;
    if(m.add_face(V(Refined_mesh::size_type(t[0])), V(Refined_mesh::size_type(t[1])),
                  V(Refined_mesh::size_type(t[2]))) == Refined_mesh::null_face())
      return nullptr;
  }
  r->geometry_.emplace(m, get(CGAL::vertex_point, m), unit);
  return r;
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_REFINED_SURFACE_H
