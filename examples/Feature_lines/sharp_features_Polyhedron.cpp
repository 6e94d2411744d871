// Sharp features of a CAD mesh stored in a CGAL::Polyhedron_3: any model of FaceListGraph and
// HalfedgeListGraph works, and the outputs go to property maps of any kind.
//
//   sharp_features_Polyhedron [INPUT]   (default: CGAL's meshes/fandisk.off)
//
// Writes the feature lines to fandisk_polyhedron.polylines.txt.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Feature_lines/IO/polylines.h>
#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#ifndef FEATURE_LINES_DATA_DIR
#define FEATURE_LINES_DATA_DIR "" // set by CMake to the folder of CGAL's data set
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;
typedef std::vector<K::Point_3> Polyline;
namespace FL = CGAL::Feature_lines;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : std::string(FEATURE_LINES_DATA_DIR) + "/meshes/fandisk.off";

  Polyhedron poly;
  if(!CGAL::IO::read_polygon_mesh(filename, poly) || !CGAL::is_triangle_mesh(poly)) {
    std::cerr << "sharp_features_Polyhedron: cannot read a triangle mesh from '" << filename << "'\n";
    return 1;
  }

  // Polyhedron_3 has no built-in property maps: a dynamic one receives the canyon function z
  // (close to 0 on the features, 1 elsewhere).
  auto z = get(CGAL::dynamic_vertex_property_t<double>(), poly);

  std::vector<Polyline> lines;
  FL::detect_feature_lines(poly, std::back_inserter(lines), FL::parameters::vertex_canyon_map(z));

  std::size_t on_features = 0; // vertices in the region of interest z < 0.15 of the valley extraction
  for(vertex_descriptor v : vertices(poly))
    if(get(z, v) < 0.15) ++on_features;

  if(!FL::IO::write_polylines("fandisk_polyhedron.polylines.txt", lines)) {
    std::cerr << "sharp_features_Polyhedron: cannot write fandisk_polyhedron.polylines.txt\n";
    return 1;
  }
  std::cout << filename << ": " << num_vertices(poly) << " vertices, " << on_features << " with z < 0.15, "
            << lines.size() << " feature lines written to fandisk_polyhedron.polylines.txt\n";
  return 0;
}
