// The mesh types of test_generic_meshes.cpp: each case builds the test's cube in one graph type
// and says which named parameters the call needs and which creases the lines must follow.
//
// A case has `Graph`, `graph()`, `parameters()` (a CGAL pack, extended by the tests) and
// `creases()` (quality::Polylines). The cube is cad_meshes::irregular_cube(): rotated, 12 creases
// of length 2.
#ifndef FEATURE_LINES_TEST_GENERIC_MESH_CASES_H
#define FEATURE_LINES_TEST_GENERIC_MESH_CASES_H

#include "cad_meshes.h"
#include "quality_metrics.h"
#include "test_meshes.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Linear_cell_complex_for_combinatorial_map.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/graph_traits_Linear_cell_complex_for_combinatorial_map.h>
#ifdef FEATURE_LINES_WITH_OPENMESH
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#endif

#include <array>
#include <cmath>
#include <vector>

namespace generic_mesh_cases {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;

// Any kernel's point in double coordinates.
template <class P>
quality::Point to_point(const P& p)
{
  return quality::Point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// The unit sum of the (area-weighted) normals of the faces around v.
template <class Graph, class VertexPointMap>
std::array<double, 3> area_weighted_normal(const Graph& g, VertexPointMap vpm,
                                           typename boost::graph_traits<Graph>::vertex_descriptor v)
{
  quality::Vector n = CGAL::NULL_VECTOR;
  for(auto f : CGAL::faces_around_target(halfedge(v, g), g)) {
    if(f == boost::graph_traits<Graph>::null_face()) continue;
    const auto h = halfedge(f, g);
    const quality::Point a = to_point(get(vpm, source(h, g))), b = to_point(get(vpm, target(h, g))),
                         c = to_point(get(vpm, target(next(h, g), g)));
    n = n + CGAL::cross_product(b - a, c - a);
  }
  n = n / std::sqrt(n.squared_length());
  return {n.x(), n.y(), n.z()};
}

// The cube of every case: about 1K vertices, refined by the detector.
inline const cad_meshes::Cad_mesh& cube()
{
  static const cad_meshes::Cad_mesh c = cad_meshes::irregular_cube(14);
  return c;
}

// A mesh type that CGAL's BGL adapts, built from the cube's soup, default named parameters.
template <class Mesh>
struct Plain_mesh
{
  typedef Mesh Graph;
  static const char* name();
  Mesh mesh = test_meshes::to_mesh<Mesh>(cube().soup);
  const Graph& graph() const { return mesh; }
  auto parameters() const { return CGAL::parameters::default_values(); }
  const quality::Polylines& creases() const { return cube().creases; }
};

typedef Plain_mesh<CGAL::Surface_mesh<Epick::Point_3> > Surface_mesh_epick;
template <> inline const char* Surface_mesh_epick::name() { return "Surface_mesh_Epick"; }
typedef Plain_mesh<CGAL::Polyhedron_3<CGAL::Exact_predicates_exact_constructions_kernel> > Polyhedron_epeck;
template <> inline const char* Polyhedron_epeck::name() { return "Polyhedron_3_Epeck"; }
typedef Plain_mesh<CGAL::Linear_cell_complex_for_bgl_combinatorial_map_helper<2, 3>::type> Linear_cell_complex;
template <> inline const char* Linear_cell_complex::name() { return "Linear_cell_complex_2_3"; }

// Float coordinates; the items carry ids, set as a user of this type would.
struct Polyhedron_float_with_ids : Plain_mesh<CGAL::Polyhedron_3<CGAL::Simple_cartesian<float>, CGAL::Polyhedron_items_with_id_3> >
{
  static const char* name() { return "Polyhedron_3_float_with_ids"; }
  Polyhedron_float_with_ids() { CGAL::set_halfedgeds_items_id(mesh); }
};

#ifdef FEATURE_LINES_WITH_OPENMESH
// OpenMesh stores Vec3f; CGAL's graph traits show them as Epick points, and geom_traits says so.
struct OpenMesh_trimesh : Plain_mesh<OpenMesh::TriMesh_ArrayKernelT<> >
{
  static const char* name() { return "OpenMesh_TriMesh_ArrayKernelT"; }
  auto parameters() const { return CGAL::parameters::geom_traits(Epick()); }
};
#endif

// The points come from a user vertex_point_map; the mesh's own points are a cube 10 times as large
// elsewhere, so lines on them would miss the creases.
struct Custom_vertex_point_map
{
  typedef CGAL::Surface_mesh<Epick::Point_3> Graph;
  typedef Graph::Property_map<Graph::Vertex_index, Epick::Point_3> Point_map;
  static const char* name() { return "Custom_vertex_point_map"; }
  Graph mesh = test_meshes::to_mesh<Graph>(cube().soup);
  Point_map points = mesh.add_property_map<Graph::Vertex_index, Epick::Point_3>("v:user_point").first;

  Custom_vertex_point_map()
  {
    for(Graph::Vertex_index v : mesh.vertices()) {
      points[v] = mesh.point(v);
      mesh.point(v) = CGAL::ORIGIN + 10. * (mesh.point(v) - CGAL::ORIGIN) + Epick::Vector_3(50., 0., 0.);
    }
  }
  const Graph& graph() const { return mesh; }
  auto parameters() const { return CGAL::parameters::vertex_point_map(points); }
  const quality::Polylines& creases() const { return cube().creases; }
};

// The part of segment [a, b] where (p - O) . n > 0; empty when none.
inline quality::Polyline clip_to_half_space(const quality::Point& a, const quality::Point& b, const quality::Vector& n)
{
  const double da = (a - CGAL::ORIGIN) * n, db = (b - CGAL::ORIGIN) * n;
  if(da <= 0 && db <= 0) return {};
  if(da > 0 && db > 0) return {a, b};
  const quality::Point cut = a + (da / (da - db)) * (b - a);
  return da > 0 ? quality::Polyline{a, cut} : quality::Polyline{cut, b};
}

// The faces of the upper half of the cube (centroid above the plane through its centre normal to
// the rotated z axis): its top face and half of each side. Creases: the 4 top edges (length 2) and
// the upper halves of the 4 vertical edges (length 1); the bottom of the selection is its border.
struct Upper_half_selection
{
  typedef CGAL::Surface_mesh<Epick::Point_3> Mesh;
  typedef CGAL::Face_filtered_graph<Mesh> Graph;
  static const char* name() { return "Face_filtered_graph"; }
  Mesh mesh = test_meshes::to_mesh<Mesh>(cube().soup);
  quality::Vector up = up_axis();
  Graph filtered{mesh, upper_faces(mesh, up)};
  quality::Polylines inside;

  Upper_half_selection()
  {
    for(const quality::Polyline& c : cube().creases) {
      quality::Polyline part = clip_to_half_space(c.front(), c.back(), up);
      if(!part.empty()) inside.push_back(part);
    }
  }
  const Graph& graph() const { return filtered; }
  auto parameters() const { return CGAL::parameters::default_values(); }
  const quality::Polylines& creases() const { return inside; }

  static quality::Vector up_axis()
  {
    const auto z = cad_meshes::internal::rotate({0., 0., 1.});
    return quality::Vector(z[0], z[1], z[2]);
  }
  static std::vector<Mesh::Face_index> upper_faces(const Mesh& m, const quality::Vector& up)
  {
    std::vector<Mesh::Face_index> selected;
    for(Mesh::Face_index f : m.faces()) {
      quality::Vector centroid = CGAL::NULL_VECTOR;
      for(Mesh::Vertex_index v : vertices_around_face(m.halfedge(f), m)) centroid = centroid + (m.point(v) - CGAL::ORIGIN);
      if(centroid * up > 0) selected.push_back(f);
    }
    return selected;
  }
};

} // namespace generic_mesh_cases

#endif
