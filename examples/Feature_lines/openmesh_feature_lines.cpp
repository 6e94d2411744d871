// Feature lines of an OpenMesh triangle mesh, through CGAL's graph traits for OpenMesh. OpenMesh
// stores float vectors; CGAL shows them as Epick points, and geom_traits names that kernel.
//
//   openmesh_feature_lines [INPUT]   (default: CGAL's meshes/fandisk.off)
//
// Writes the feature lines to fandisk_openmesh.polylines.txt. Built when OpenMesh is found
// (Debian: libopenmesh-dev).
#include <OpenMesh/Core/IO/MeshIO.hh> // before the mesh kernel, as OpenMesh requires
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>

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
typedef OpenMesh::TriMesh_ArrayKernelT<> Mesh;
typedef std::vector<K::Point_3> Polyline;
namespace FL = CGAL::Feature_lines;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : std::string(FEATURE_LINES_DATA_DIR) + "/meshes/fandisk.off";
  Mesh mesh;
  if(!OpenMesh::IO::read_mesh(mesh, filename) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "openmesh_feature_lines: cannot read a triangle mesh from '" << filename << "'\n";
    return 1;
  }

  std::vector<Polyline> lines;
  FL::detect_feature_lines(mesh, std::back_inserter(lines), FL::parameters::geom_traits(K()));

  if(!FL::IO::write_polylines("fandisk_openmesh.polylines.txt", lines)) {
    std::cerr << "openmesh_feature_lines: cannot write fandisk_openmesh.polylines.txt\n";
    return 1;
  }
  std::cout << filename << ": " << mesh.n_vertices() << " vertices, " << lines.size()
            << " feature lines written to fandisk_openmesh.polylines.txt\n";
  return lines.empty() ? 1 : 0;
}
