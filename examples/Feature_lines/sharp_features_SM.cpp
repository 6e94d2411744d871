// Sharp features of a CAD mesh stored in a CGAL::Surface_mesh.
//
//   sharp_features_SM [INPUT]   (default: CGAL's meshes/fandisk.off)
//
// Writes the feature lines to fandisk.polylines.txt in CGAL's polylines format.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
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
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef std::vector<K::Point_3> Polyline;
namespace FL = CGAL::Feature_lines;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : std::string(FEATURE_LINES_DATA_DIR) + "/meshes/fandisk.off";

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "sharp_features_SM: cannot read a triangle mesh from '" << filename << "'\n";
    return 1;
  }

  // The defaults target creases: the measure u0 is the normal field (Measure::NORMALS) and the mesh is
  // refined internally so that narrow faces of CAD meshes do not break the lines.
  std::vector<Polyline> lines;
  FL::detect_feature_lines(mesh, std::back_inserter(lines));

  if(!FL::IO::write_polylines("fandisk.polylines.txt", lines)) {
    std::cerr << "sharp_features_SM: cannot write fandisk.polylines.txt\n";
    return 1;
  }
  std::cout << filename << ": " << num_vertices(mesh) << " vertices, " << lines.size()
            << " feature lines written to fandisk.polylines.txt\n";
  return 0;
}
