// The CAD-exact cases written by cad_cases.py: NAME-MESHING.off and NAME-MESHING.creases (one crease
// edge "i j" per line, in the OFF's vertex indices), the creases of the OpenCASCADE solid.
#ifndef FEATURE_LINES_BENCHMARK_CAD_CASE_FILES_H
#define FEATURE_LINES_BENCHMARK_CAD_CASE_FILES_H

#include "quality_metrics.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cad_case_files {

template <class Mesh>
struct Cad_case
{
  std::string name;     // the solid
  std::string meshing;  // uniform, graded or coarse
  Mesh mesh;
  quality::Vertex_chains truth;
};

// The cases of `directory`, sorted by name; throws where a file cannot be read.
template <class Mesh>
std::vector<Cad_case<Mesh> > read_cases(const std::string& directory)
{
  std::vector<std::string> stems;
  for(const auto& entry : std::filesystem::directory_iterator(directory))
    if(entry.path().extension() == ".creases") stems.push_back((entry.path().parent_path() / entry.path().stem()).string());
  std::sort(stems.begin(), stems.end());
  std::vector<Cad_case<Mesh> > cases;
  for(const std::string& stem : stems) {
    Cad_case<Mesh> c;
    const std::string base = std::filesystem::path(stem).filename().string();
    const std::size_t dash = base.rfind('-');
    c.name = base.substr(0, dash);
    c.meshing = dash == std::string::npos ? "" : base.substr(dash + 1);
    std::ifstream off(stem + ".off");
    std::string header;
    std::size_t vertices = 0;
    off >> header >> vertices;
    // the truth's indices hold only where the reader keeps the file's vertex order
    if(!CGAL::IO::read_polygon_mesh(stem + ".off", c.mesh) || !CGAL::is_triangle_mesh(c.mesh) ||
       num_vertices(c.mesh) != vertices)
      throw std::runtime_error("cannot read a triangle mesh in file order from " + stem + ".off");
    std::ifstream in(stem + ".creases");
    std::vector<quality::Vertex_pair> edges;
    std::size_t i, j;
    while(in >> i >> j) {
      if(i >= num_vertices(c.mesh) || j >= num_vertices(c.mesh)) throw std::runtime_error("bad vertex index in " + stem + ".creases");
      edges.emplace_back(i, j);
    }
    c.truth = quality::chain_edges(edges, num_vertices(c.mesh));
    cases.push_back(std::move(c));
  }
  return cases;
}

} // namespace cad_case_files

#endif
