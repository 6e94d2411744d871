// The two stages of the pipeline by hand: the canyon function z iterated one step at a time with
// Canyon_function_stepper, then its valley lines with extract_valley_lines. Ends with the same
// control through the `visitor` of compute_canyon_function.
//
//   canyon_stepper [INPUT]   (default: CGAL's meshes/fandisk.off)
//
// Writes fandisk_stepper.polylines.txt.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Feature_lines/IO/polylines.h>
#include <CGAL/Feature_lines/canyon_function.h>
#include <CGAL/Feature_lines/valley_lines.h>

#include <cstddef>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#ifndef FEATURE_LINES_DATA_DIR
#define FEATURE_LINES_DATA_DIR "" // set by CMake to the folder of CGAL's data set
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef std::vector<K::Point_3> Polyline;
namespace FL = CGAL::Feature_lines;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : std::string(FEATURE_LINES_DATA_DIR) + "/meshes/fandisk.off";

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "canyon_stepper: cannot read a triangle mesh from '" << filename << "'\n";
    return 1;
  }

  // u0: the unit vertex normals, a 3-channel measure whose jumps are the creases. The mesh is scaled
  // internally to a mean edge length of default_edge_length_unit; 0.5/unit is the scale that
  // detect_feature_lines() gives its default Measure::NORMALS.
  Mesh::Property_map<Vertex, K::Vector_3> normals =
      mesh.add_property_map<Vertex, K::Vector_3>("v:normal", CGAL::NULL_VECTOR).first;
  CGAL::Polygon_mesh_processing::compute_vertex_normals(mesh, normals);
  const auto np = FL::parameters::measure_scale(0.5 / FL::default_edge_length_unit);

  // Step until z settles (max |Δz| below a tolerance; the change decays slowly, to about 0.01
  // after 50 steps on fandisk), or 50 iterations.
  FL::Canyon_function_stepper<Mesh> stepper(mesh, normals, np);
  const double tolerance = 1e-2;
  double change = 1.;
  while(change >= tolerance && stepper.number_of_iterations() < 50) {
    change = stepper.step();
    std::cerr << "iteration " << stepper.number_of_iterations() << ": max |dz| = " << change << "\n";
  }

  // z is written per vertex, with values in [0, 1] whatever the internal scaling: the valley extraction
  // takes it as it is (its lengths are in mean edge lengths of the mesh, so no unit has to be passed).
  Mesh::Property_map<Vertex, double> z = mesh.add_property_map<Vertex, double>("v:z", 1.).first;
  stepper.write_canyon(z);
  std::vector<Polyline> lines;
  FL::extract_valley_lines(mesh, z, std::back_inserter(lines));

  // The same loop in one call: the visitor sees (iteration, max |dz|) after each step and stops at 5.
  Mesh::Property_map<Vertex, K::Vector_3> u =
      mesh.add_property_map<Vertex, K::Vector_3>("v:u", CGAL::NULL_VECTOR).first;
  const std::size_t k = FL::compute_canyon_function(
      mesh, normals, u, z, np.number_of_iterations(50).visitor([](std::size_t iteration, double) { return iteration < 5; }));

  if(!FL::IO::write_polylines("fandisk_stepper.polylines.txt", lines)) {
    std::cerr << "canyon_stepper: cannot write fandisk_stepper.polylines.txt\n";
    return 1;
  }
  std::cout << filename << ": " << num_vertices(mesh) << " vertices, " << stepper.number_of_iterations()
            << " steps (last max |dz| = " << change << "), " << lines.size()
            << " valley lines written to fandisk_stepper.polylines.txt; the visitor stopped after " << k
            << " iterations\n";
  return k == 5 ? 0 : 1;
}
