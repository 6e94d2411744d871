// The command-line tool. For now: reads a mesh and summarizes its measure functions.
#include <CGAL/Feature_lines/measure_functions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char** argv)
{
  if(argc < 2) { std::cerr << "usage: feature_lines INPUT\n"; return 2; }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || mesh.is_empty()) {
    std::cerr << "feature_lines: cannot read a mesh from '" << argv[1] << "'\n";
    return 1;
  }
  auto h = mesh.add_property_map<Mesh::Vertex_index, double>("v:mean_curvature", 0.).first;
  try {
    CGAL::Feature_lines::compute_mean_curvature(mesh, h);
  } catch(const std::exception& e) {
    std::cerr << "feature_lines: " << e.what() << "\n";
    return 1;
  }
  double lo = 1e300, hi = -1e300;
  for(auto v : mesh.vertices()) { lo = (std::min)(lo, h[v]); hi = (std::max)(hi, h[v]); }
  std::cout << mesh.number_of_vertices() << " vertices, " << mesh.number_of_faces()
            << " faces, mean curvature in [" << lo << ", " << hi << "]\n";
  return 0;
}
