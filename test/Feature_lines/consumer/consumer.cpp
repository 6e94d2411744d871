// Built against the installed package: detects the 12 edges of a cube, one line of length 1 each.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <cmath>
#include <iostream>
#include <iterator>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

int main()
{
  Mesh cube;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 1, 1), Point(0, 0, 1),
                        Point(1, 0, 1), Point(1, 1, 1), cube);
  CGAL::Polygon_mesh_processing::triangulate_faces(cube);

  std::vector<std::vector<Point> > lines;
  CGAL::Feature_lines::detect_feature_lines(cube, std::back_inserter(lines));

  int unit_lines = 0;
  for(const auto& line : lines) {
    double length = 0.;
    for(std::size_t i = 1; i < line.size(); ++i) length += std::sqrt(CGAL::squared_distance(line[i - 1], line[i]));
    unit_lines += std::abs(length - 1.) < 1e-6;
  }
  std::cout << "consumer: " << lines.size() << " lines, " << unit_lines << " of length 1\n";
  return lines.size() == 12 && unit_lines == 12 ? 0 : 1;
}
