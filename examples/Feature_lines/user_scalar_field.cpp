// The feature lines of a user scalar field u0, given through `vertex_measure_map`: here a 0/1
// field whose jump runs along a wavy line around the mesh.
//
//   user_scalar_field [INPUT]   (default: an icosphere generated in code)
//
// Writes user_field.polylines.txt.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>

#include <CGAL/Feature_lines/IO/polylines.h>
#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <cmath>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef std::vector<K::Point_3> Polyline;
namespace FL = CGAL::Feature_lines;

// A unit sphere: an icosahedron, Loop-subdivided 4 times (2,562 vertices), projected back on the sphere.
Mesh icosphere()
{
  Mesh mesh;
  CGAL::make_icosahedron(mesh, K::Point_3(0, 0, 0), 1.);
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(4));
  for(Vertex v : mesh.vertices())
    mesh.point(v) = CGAL::ORIGIN + (mesh.point(v) - CGAL::ORIGIN) / std::sqrt((mesh.point(v) - CGAL::ORIGIN).squared_length());
  return mesh;
}

int main(int argc, char* argv[])
{
  Mesh mesh;
  const std::string name = (argc > 1) ? argv[1] : "icosphere";
  if(argc > 1) {
    if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh)) {
      std::cerr << "user_scalar_field: cannot read a triangle mesh from '" << argv[1] << "'\n";
      return 1;
    }
  } else {
    mesh = icosphere();
  }

  // u0 = 1 above the wavy "equator" z = 0.25 R sin(3 phi) around the centre of the bounding box, 0 below.
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double cx = 0.5 * (box.xmin() + box.xmax()), cy = 0.5 * (box.ymin() + box.ymax()),
               cz = 0.5 * (box.zmin() + box.zmax()), radius = 0.5 * (box.zmax() - box.zmin());
  Mesh::Property_map<Vertex, double> u0 = mesh.add_property_map<Vertex, double>("v:u0", 0.).first;
  for(Vertex v : mesh.vertices()) {
    const K::Point_3& p = mesh.point(v);
    const double phi = std::atan2(p.y() - cy, p.x() - cx);
    u0[v] = (p.z() - cz > 0.25 * radius * std::sin(3 * phi)) ? 1. : 0.;
  }

  // Why a scale: the mesh is scaled internally to a mean edge length of `edge_length_unit` (0.07), and the
  // parameters α, β, γ, ε are tuned for the built-in measures in those units. A crease of one radian has a
  // mean curvature of about 1/0.07 ≈ 14 there, and jumps of u0 of that order are what z reacts to. A user map
  // is taken as it is (`measure_scale` 1 by default), so a 0/1 jump is 14 times too weak: z barely leaves 1
  // and no line is found. Multiplying u0 by 1/edge_length_unit ≈ 14 makes the jump act like a 1 rad crease.
  const double scale = 1. / FL::default_edge_length_unit;

  std::vector<Polyline> unscaled, lines;
  FL::detect_feature_lines(mesh, std::back_inserter(unscaled), FL::parameters::vertex_measure_map(u0));
  FL::detect_feature_lines(mesh, std::back_inserter(lines),
                           FL::parameters::vertex_measure_map(u0).measure_scale(scale));

  if(lines.empty() || !FL::IO::write_polylines("user_field.polylines.txt", lines)) {
    std::cerr << "user_scalar_field: no line found or cannot write user_field.polylines.txt\n";
    return 1;
  }
  std::cout << name << ": " << num_vertices(mesh) << " vertices, 0/1 field: " << unscaled.size()
            << " lines with measure_scale 1, " << lines.size() << " with measure_scale " << scale
            << "; wrote user_field.polylines.txt\n";
  return 0;
}
