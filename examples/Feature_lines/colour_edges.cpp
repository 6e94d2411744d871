// Colour edges: the feature lines of the CIE lightness L* of per-vertex colours (Measure::LIGHTNESS),
// read from a PLY file into the "v:color" map of a Surface_mesh.
//
//   colour_edges [INPUT.ply]   (default: a two-coloured sphere generated in code and written to painted_sphere.ply)
//
// Writes colour_edges.polylines.txt.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <CGAL/Feature_lines/IO/polylines.h>
#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <tuple>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef std::vector<K::Point_3> Polyline;
namespace FL = CGAL::Feature_lines;

// A unit icosphere painted dark blue on a cap around the north pole, light yellow elsewhere.
bool write_painted_sphere(const std::string& filename)
{
  Mesh mesh;
  CGAL::make_icosahedron(mesh, K::Point_3(0, 0, 0), 1.);
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(4));
  Mesh::Property_map<Vertex, CGAL::IO::Color> color = mesh.add_property_map<Vertex, CGAL::IO::Color>("v:color").first;
  for(Vertex v : mesh.vertices()) {
    const K::Vector_3 n = mesh.point(v) - CGAL::ORIGIN;
    mesh.point(v) = CGAL::ORIGIN + n / std::sqrt(n.squared_length());
    color[v] = (mesh.point(v).z() > 0.3) ? CGAL::IO::Color(30, 60, 160) : CGAL::IO::Color(240, 220, 120);
  }
  std::ofstream os(filename, std::ios::binary);
  return CGAL::IO::write_PLY(os, mesh) && os.flush();
}

int main(int argc, char* argv[])
{
  std::string filename = (argc > 1) ? argv[1] : "painted_sphere.ply";
  if(argc == 1 && !write_painted_sphere(filename)) {
    std::cerr << "colour_edges: cannot write " << filename << "\n";
    return 1;
  }

  // The stream overload of read_PLY for Surface_mesh keeps the vertex properties of the file, among them
  // the colours as "v:color" (the generic read_PLY(filename, mesh) of BGL does not).
  Mesh mesh;
  std::ifstream is(filename, std::ios::binary);
  if(!is || !CGAL::IO::read_PLY(is, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "colour_edges: cannot read a triangle mesh from '" << filename << "'\n";
    return 1;
  }
  Mesh::Property_map<Vertex, CGAL::IO::Color> color;
  bool has_colors = false;
  std::tie(color, has_colors) = mesh.property_map<Vertex, CGAL::IO::Color>("v:color");
  if(!has_colors) {
    std::cerr << "colour_edges: '" << filename << "' has no vertex colours\n";
    return 1;
  }

  // u0 is L* in [0, 100]; the default measure_scale makes a jump of 25 L* act like a crease of 1 radian.
  std::vector<Polyline> lines;
  FL::detect_feature_lines(mesh, std::back_inserter(lines),
                           FL::parameters::measure(FL::Measure::LIGHTNESS).vertex_color_map(color));

  if(!FL::IO::write_polylines("colour_edges.polylines.txt", lines)) {
    std::cerr << "colour_edges: cannot write colour_edges.polylines.txt\n";
    return 1;
  }
  std::cout << filename << ": " << num_vertices(mesh) << " vertices, " << lines.size()
            << " colour edges written to colour_edges.polylines.txt\n";
  return 0;
}
