// Ridges_3 timing (issue 5): CGAL's crest lines with jet fitting (ridges_baseline.h) on the meshes
// of the performance benchmark, kept apart from performance_benchmark so that both can change
// independently. Up to ~200K vertices, as the issue asks (larger meshes are skipped).
//
// Usage: ridges_timing [--loop K] MESH ...   (each mesh, then K Loop subdivisions of it)
#include "ridges_baseline.h"

#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <string>
#include <vector>

typedef ridges_baseline::Mesh Mesh;

namespace {

const std::size_t max_vertices = 250000;  // "up to ~200K": bunny00 + 1 Loop (151K) is in, +2 Loop is out

void run(const std::string& name, const Mesh& m)
{
  if(m.number_of_vertices() > max_vertices) {
    std::printf("%-22s %8zu  skipped (> %zu vertices)\n", name.c_str(), std::size_t(m.number_of_vertices()),
                max_vertices);
    return;
  }
  const ridges_baseline::Result r = ridges_baseline::crest_ridges(m);
  std::printf("%-22s %8zu %8zu | %8.3f %8.3f %8.3f | %7zu %7zu | %6zu\n", name.c_str(),
              std::size_t(m.number_of_vertices()), std::size_t(m.number_of_faces()), r.seconds_fitting,
              r.seconds_ridges, r.seconds_fitting + r.seconds_ridges, r.lines.size(),
              ridges_baseline::strong_ridges(r, 0.1).size(), r.failed_vertices);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  int loops = 0;
  std::vector<std::string> paths;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--loop" && i + 1 < argc) loops = std::stoi(argv[++i]);
    else paths.push_back(a);
  }
  std::printf("%-22s %8s %8s | %8s %8s %8s | %7s %7s | %6s\n", "mesh", "|V|", "|F|", "jet s", "ridges s", "total s",
              "#lines", ">=.1max", "failed");
  for(const std::string& path : paths) {
    Mesh m;
    if(!CGAL::IO::read_polygon_mesh(path, m) || !CGAL::is_triangle_mesh(m)) {
      std::fprintf(stderr, "ridges_timing: cannot read a triangle mesh from %s\n", path.c_str());
      return 1;
    }
    const std::string name = path.substr(path.find_last_of('/') + 1);
    run(name, m);
    for(int k = 1; k <= loops; ++k) {
      CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
      run(name + " +loop" + std::to_string(k), m);
    }
  }
  return 0;
}
