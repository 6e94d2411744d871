// Feature lines of a selected region of a mesh: a CGAL::Face_filtered_graph shows only the selected
// faces to the detector, which sees the border of the selection as a mesh border.
//
//   features_of_a_region [INPUT]   (default: CGAL's meshes/fandisk.off)
//
// Selects the faces whose centroid lies in the half of the bounding box with the smaller x, and
// writes the lines of that region to region.polylines.txt; fails if a line leaves the region.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Feature_lines/IO/polylines.h>
#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#ifndef FEATURE_LINES_DATA_DIR
#define FEATURE_LINES_DATA_DIR "" // set by CMake to the folder of CGAL's data set
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Face_filtered_graph<Mesh> Region;
typedef std::vector<K::Point_3> Polyline;
namespace FL = CGAL::Feature_lines;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : std::string(FEATURE_LINES_DATA_DIR) + "/meshes/fandisk.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "features_of_a_region: cannot read a triangle mesh from '" << filename << "'\n";
    return 1;
  }

  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double x_middle = 0.5 * (box.xmin() + box.xmax());
  std::vector<Mesh::Face_index> selected;
  for(Mesh::Face_index f : mesh.faces())
    if(CGAL::centroid(mesh.point(mesh.target(mesh.halfedge(f))), mesh.point(mesh.target(mesh.next(mesh.halfedge(f)))),
                      mesh.point(mesh.source(mesh.halfedge(f)))).x() < x_middle)
      selected.push_back(f);
  const Region region(mesh, selected);

  std::vector<Polyline> lines;
  FL::detect_feature_lines(region, std::back_inserter(lines));

  // The detector sees only the selected faces: every line point lies on them, at most one face (the
  // longest edge of the mesh) beyond the plane that selected them.
  double longest_edge = 0.;
  for(auto e : mesh.edges())
    longest_edge = (std::max)(longest_edge, std::sqrt(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1)))));
  for(const Polyline& line : lines)
    for(const K::Point_3& p : line)
      if(p.x() > x_middle + longest_edge) {
        std::cerr << "features_of_a_region: a line point at x = " << p.x() << " lies outside the region\n";
        return 1;
      }

  if(!FL::IO::write_polylines("region.polylines.txt", lines)) {
    std::cerr << "features_of_a_region: cannot write region.polylines.txt\n";
    return 1;
  }
  std::cout << filename << ": " << num_faces(region) << " of " << num_faces(mesh) << " faces selected, " << lines.size()
            << " feature lines written to region.polylines.txt\n";
  return lines.empty() ? 1 : 0;
}
