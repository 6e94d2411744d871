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

// As the tool: CGAL 5.5's Surface_mesh PLY reader does not check face indices (a heap overflow
// this target found), so the file is read as a soup and checked first.
bool ply_indices_in_range(const std::string& path)
{
  // Its header parser also adds a property to the last element unchecked (a "property" line
  // before any "element" line is undefined behaviour) and reads a negative element count as a
  // huge one (the readers then loop for ever): both found by the fuzzer too.
  std::ifstream header(path, std::ios::binary | std::ios::ate);
  const auto file_size = static_cast<unsigned long long>(header.tellg());
  header.seekg(0);
  bool element = false;
  for(std::string line, keyword; std::getline(header, line) && keyword != "end_header";) {
    std::istringstream words(line);
    words >> keyword;
    if(keyword == "element") {
      std::string name, count;
      words >> name >> count;
      if(count.empty() || count.size() > 18 || count.find_first_not_of("0123456789") != std::string::npos ||
         std::stoull(count) > file_size)
        return false;
      element = true;
    }
    if(keyword == "property" && !element) return false;
  }
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::ifstream is(path, std::ios::binary);
  if(!CGAL::IO::read_PLY(is, points, polygons)) return false;
  for(const auto& polygon : polygons)
    for(std::size_t i : polygon) if(i >= points.size()) return false;
  return true;
}

// As the tool's read_mesh(): PLY through Surface_mesh's stream reader, the rest by extension.
bool read_like_the_tool(const std::string& bytes, Mesh& mesh)
{
  const bool ply = bytes.rfind("ply", 0) == 0;
  const std::string path = "/tmp/fuzz_pipeline_" + std::to_string(getpid()) + (ply ? ".ply" : ".off");
  std::ofstream(path, std::ios::binary) << bytes;
  bool ok = false;
  try {
    std::ifstream is(path, std::ios::binary);
    ok = ply ? ply_indices_in_range(path) && CGAL::IO::read_PLY(is, mesh) : CGAL::IO::read_polygon_mesh(path, mesh);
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
