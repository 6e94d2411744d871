// libFuzzer target (issue #8): mutated OFF/PLY bytes through the reading of the feature_lines tool
// (the same CGAL calls, on a temporary file) and the whole pipeline. Run with scripts/fuzz.sh.
//
// Reading and triangulating are the tool's part: any std::exception there is the tool's one-line
// error. From detect_feature_lines() on, only the documented exceptions (std::invalid_argument,
// std::runtime_error) are allowed; anything else, a sanitizer report, or an output line that breaks
// the contract (NaN, fewer than 2 points) is a crash.
#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Feature_lines/IO/mesh_file_check.h> // the tool's own check

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace FL = CGAL::Feature_lines;

namespace {

const std::size_t max_faces = 3000; // keeps one run well under a second

// As the tool's read_mesh(): PLY through Surface_mesh's stream reader, the rest by extension.
bool read_like_the_tool(const std::string& bytes, Mesh& mesh)
{
  const bool ply = bytes.rfind("ply", 0) == 0;
  const std::string path = "/tmp/fuzz_pipeline_" + std::to_string(getpid()) + (ply ? ".ply" : ".off");
  std::ofstream(path, std::ios::binary) << bytes;
  bool ok = false;
  try {
    std::ifstream is(path, std::ios::binary);
    std::string problem;
    ok = FL::IO::check_mesh_file(path, problem) &&
         (ply ? CGAL::IO::read_PLY(is, mesh) : CGAL::IO::read_polygon_mesh(path, mesh));
    ok = ok && mesh.number_of_faces() > 0 && mesh.number_of_faces() <= max_faces;
    ok = ok && (CGAL::is_triangle_mesh(mesh) || CGAL::Polygon_mesh_processing::triangulate_faces(mesh));
    ok = ok && mesh.number_of_faces() <= max_faces;
  } catch(const std::exception&) {
    ok = false;
  }
  std::remove(path.c_str());
  return ok;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0 || size > 20000) return 0;
  Mesh mesh;
  if(!read_like_the_tool(std::string(reinterpret_cast<const char*>(data), size), mesh)) return 0;
  // The last byte picks the measure and the refinement, so that mutations explore them too.
  const std::uint8_t choice = data[size - 1];
  const FL::Measure measures[] = {FL::Measure::NORMALS, FL::Measure::MEAN_CURVATURE, FL::Measure::GAUSSIAN_CURVATURE,
                                  FL::Measure::CONTOUR};
  const auto box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const K::Point_3 camera(0.5 * box.xmin() + 0.5 * box.xmax(), 0.5 * box.ymin() + 0.5 * box.ymax(),
                          box.zmax() + 2 * (box.zmax() - box.zmin()) + 1.);
  std::vector<std::vector<K::Point_3> > lines;
  try {
    FL::detect_feature_lines(mesh, std::back_inserter(lines),
                             FL::parameters::measure(measures[choice % 4])
                                 .camera_position(camera)
                                 .number_of_iterations(3)
                                 .refinement((choice & 4) ? 0.2 : 0.));
  } catch(const std::invalid_argument&) {
    return 0;
  } catch(const std::runtime_error&) {
    return 0;
  }
  for(const auto& l : lines) {
    if(l.size() < 2) std::abort();
    for(const auto& p : l)
      if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) std::abort();
  }
  return 0;
}
