// View-dependent lines for a perspective camera: contours (Measure::CONTOUR) and
// suggestive-like lines (Measure::VIEW_ALIGNMENT), §5.1 of the paper.
//
//   contours_for_camera [INPUT [X Y Z]]   (default: CGAL's meshes/dino.off, camera in front of the bounding box)
//
// Writes contours.polylines.txt and view_alignment.polylines.txt.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Feature_lines/IO/polylines.h>
#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <cmath>
#include <cstdlib>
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

// A camera facing the largest side of the bounding box, two diagonals away from it.
K::Point_3 camera_in_front(const Mesh& mesh)
{
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  int axis = 0; // the axis of the smallest extent
  for(int i = 1; i < 3; ++i)
    if(box.max(i) - box.min(i) < box.max(axis) - box.min(axis)) axis = i;
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  double c[3];
  for(int i = 0; i < 3; ++i) c[i] = 0.5 * (box.min(i) + box.max(i));
  c[axis] = box.max(axis) + 2 * diagonal;
  return K::Point_3(c[0], c[1], c[2]);
}

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : std::string(FEATURE_LINES_DATA_DIR) + "/meshes/dino.off";
  if(argc != 1 && argc != 2 && argc != 5) {
    std::cerr << "usage: contours_for_camera [INPUT [X Y Z]]\n";
    return 2;
  }

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "contours_for_camera: cannot read a triangle mesh from '" << filename << "'\n";
    return 1;
  }
  const K::Point_3 camera = (argc == 5) ? K::Point_3(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]))
                                        : camera_in_front(mesh);

  // Contours: u0 is 1 on the vertices facing the camera, 0 on the others, so its jump is the contour
  // generator n.v = 0 (Measure::CONTOUR_BAND is the paper's (5.1), whose lines border the grazing band).
  std::vector<Polyline> contours;
  FL::detect_feature_lines(mesh, std::back_inserter(contours),
                           FL::parameters::measure(FL::Measure::CONTOUR).camera_position(camera));

  // Suggestive-like lines: u0 is n.v itself, whose jumps (folds seen from the camera) become lines.
  std::vector<Polyline> view_lines;
  FL::detect_feature_lines(mesh, std::back_inserter(view_lines),
                           FL::parameters::measure(FL::Measure::VIEW_ALIGNMENT).camera_position(camera));

  if(!FL::IO::write_polylines("contours.polylines.txt", contours) ||
     !FL::IO::write_polylines("view_alignment.polylines.txt", view_lines)) {
    std::cerr << "contours_for_camera: cannot write the polylines\n";
    return 1;
  }
  std::cout << filename << ": " << num_vertices(mesh) << " vertices, camera at (" << camera << "): "
            << contours.size() << " contour lines, " << view_lines.size() << " view-alignment lines\n";
  return 0;
}
