// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The geometry of §3.3 (`Surface_geometry`) read from a triangle mesh, with the mesh's vertex handles:
// the one part of the geometry that depends on the mesh type.

#ifndef CGAL_FEATURE_LINES_INTERNAL_DISCRETE_GEOMETRY_H
#define CGAL_FEATURE_LINES_INTERNAL_DISCRETE_GEOMETRY_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Feature_lines/internal/Surface_geometry.h>
#include <CGAL/Feature_lines/internal/huge_pages.h>
#include <CGAL/Feature_lines/internal/parallel.h>
#include <CGAL/number_utils.h>

#include <array>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

/// Throws `std::invalid_argument` unless `tm` is a triangle mesh with finite coordinates.
template <class TriangleMesh>
void check_triangle_mesh(const TriangleMesh& tm, const char* function)
{
  if(!CGAL::is_triangle_mesh(tm))
    throw std::invalid_argument(std::string("CGAL::Feature_lines::") + function +
                                ": the mesh has non-triangle faces (CGAL::is_triangle_mesh() is false);"
                                " triangulate it first, e.g. with PMP::triangulate_faces()");
}

// Unqualified calls, resolved by ADL when instantiated (the class below has a member `faces`).
template <class TriangleMesh>
auto face_range(const TriangleMesh& tm) { return faces(tm); }
template <class TriangleMesh>
auto vertex_range(const TriangleMesh& tm) { return vertices(tm); }

/// The geometry of a triangle mesh, safe for meshes with removed elements, and the handle of each vertex
/// (`vertex_handles[i]` is vertex i, `index(v)` the index of vertex v).
template <class TriangleMesh>
class Discrete_geometry : public Surface_geometry
{
public:
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef typename boost::property_map<TriangleMesh,
            CGAL::dynamic_vertex_property_t<std::size_t> >::const_type Vertex_index_map;

  /// `unit_edge_length > 0` scales the mesh so that its mean edge length becomes that value;
  /// 0 keeps the input coordinates.
  template <class VertexPointMap>
  Discrete_geometry(const TriangleMesh& tm, VertexPointMap vpm, double unit_edge_length = 0.)
    : vertex_index(get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm))
  {
    check_triangle_mesh(tm, "Discrete_geometry");
    read_mesh(tm, vpm);
    compute(unit_edge_length);
  }

  std::size_t index(vertex_descriptor v) const { return get(vertex_index, v); }

  std::vector<vertex_descriptor> vertex_handles;
  Vertex_index_map vertex_index;

private:
  template <class VertexPointMap>
  void read_mesh(const TriangleMesh& tm, VertexPointMap vpm)
  {
    std::vector<vertex_descriptor> handles;
    std::vector<Vec3> points_in_mesh_order;
    // int sparse-matrix indices (each vertex's row has itself and up to 6 entries per face, counted
    // twice) bound the sizes; the 32-bit face and vertex indices then fit too.
    if(double(vertex_range(tm).size()) + 6. * double(face_range(tm).size()) > double(INT_MAX))
      throw std::length_error("CGAL::Feature_lines: the mesh is too large for int sparse-matrix indices");
    reserve_in_huge_pages(handles, vertex_range(tm).size());
    reserve_in_huge_pages(points_in_mesh_order, handles.capacity());
    for(vertex_descriptor v : vertex_range(tm)) {
      const auto& p = get(vpm, v);
      const Vec3 q(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      if(!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
        throw std::invalid_argument("CGAL::Feature_lines: the mesh has a vertex with a NaN or infinite coordinate");
      handles.push_back(v);
      points_in_mesh_order.push_back(q);
    }
    {
      const std::vector<std::size_t> order = hilbert_order(points_in_mesh_order);
      reserve_in_huge_pages(mesh_position, order.size());
      mesh_position.assign(order.begin(), order.end());
    }
    // In the mesh's order, which keeps its connectivity in cache (4x faster than in ours at 600K vertices).
    std::vector<char> border(handles.size());
    parallel_for_each_index(std::ptrdiff_t(handles.size()), [&](std::ptrdiff_t k) {
      border[std::size_t(k)] = CGAL::is_border(handles[std::size_t(k)], tm) != boost::none;
    });
    reserve_in_huge_pages(vertex_handles, handles.size());
    reserve_in_huge_pages(input_points, handles.size());
    reserve_in_huge_pages(vertex_is_border, handles.size());
    for(std::size_t k : mesh_position) {
      put(vertex_index, handles[k], vertex_handles.size());
      vertex_handles.push_back(handles[k]);
      input_points.push_back(points_in_mesh_order[k]);
      vertex_is_border.push_back(border[k]);
    }
    std::vector<std::array<Index_lists::Index, 3> > in_mesh_order;
    reserve_in_huge_pages(in_mesh_order, face_range(tm).size());
    for(face_descriptor f : face_range(tm)) {
      std::array<Index_lists::Index, 3> t;
      int c = 0;
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm)) t[c++] = Index_lists::Index(get(vertex_index, v));
      in_mesh_order.push_back(t);
    }
    set_faces(in_mesh_order);
  }
};

/// The geometry of `tm` with the `vertex_point_map` of the named parameters `np`.
template <class TriangleMesh, class NP>
Discrete_geometry<TriangleMesh> geometry_from_parameters(const TriangleMesh& tm, const NP& np, double unit = 0.)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NP>::const_type VPM;
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                             get_const_property_map(CGAL::vertex_point, tm));
  return Discrete_geometry<TriangleMesh>(tm, vpm, unit);
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_DISCRETE_GEOMETRY_H
