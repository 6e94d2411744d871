// Detected feature lines as the protected features of a Mesh_3 tetrahedral mesh: detect the lines
// of a CAD surface, give them to Polyhedral_mesh_domain_with_features_3::add_features(), mesh.
//
//   protect_feature_lines_mesh_3 [INPUT]   (default: CGAL's meshes/fandisk.off)
//
// Mesh_3 wants polylines that meet only at their endpoints (CGAL/cgal#7347): ours are split at
// junctions, and the program checks it. It then checks that the mesh keeps the features: every
// sample of the lines lies near an edge of the complex's 1D part, one curve per line, one corner
// per distinct endpoint of an open line. Returns 1 if a check fails.
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_polyhedron_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/make_mesh_3.h>

#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <cmath>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#ifndef FEATURE_LINES_DATA_DIR
#define FEATURE_LINES_DATA_DIR "" // set by CMake to the folder of CGAL's data set
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef std::vector<Point> Polyline;
typedef CGAL::Mesh_polyhedron_3<K>::type Polyhedron; // a Polyhedron_3 whose faces carry patch ids
typedef CGAL::Polyhedral_mesh_domain_with_features_3<K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr, Mesh_domain::Corner_index, Mesh_domain::Curve_index> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;
namespace FL = CGAL::Feature_lines;
namespace params = CGAL::parameters;

// Whether every vertex inside a line (not an endpoint) belongs to that line alone.
bool lines_meet_only_at_endpoints(const std::vector<Polyline>& lines)
{
  std::map<Point, int> uses; // lines through each point, endpoints included
  for(const Polyline& line : lines) {
    std::set<Point> points(line.begin(), line.end());
    for(const Point& p : points) ++uses[p];
  }
  for(const Polyline& line : lines)
    for(std::size_t i = 1; i + 1 < line.size(); ++i)
      if(uses[line[i]] > 1) {
        std::cerr << "a line passes through (" << line[i] << "), inside another line\n";
        return false;
      }
  return true;
}

// The segments of the complex's 1D part (the protected features as meshed) in an AABB tree.
class Feature_edges
{
  typedef std::vector<K::Segment_3>::const_iterator Iterator;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, Iterator> > > Tree;

public:
  explicit Feature_edges(const C3t3& c3t3)
  {
    const Tr& tr = c3t3.triangulation();
    for(auto e = c3t3.edges_in_complex_begin(); e != c3t3.edges_in_complex_end(); ++e) {
      segments_.emplace_back(tr.point(e->first, e->second).point(), tr.point(e->first, e->third).point());
      curves.insert(c3t3.curve_index(*e));
    }
    tree_.insert(segments_.cbegin(), segments_.cend());
    tree_.accelerate_distance_queries();
  }
  double distance(const Point& p) const { return std::sqrt(tree_.squared_distance(p)); }
  bool empty() const { return segments_.empty(); }

  std::set<Mesh_domain::Curve_index> curves;

private:
  std::vector<K::Segment_3> segments_;
  Tree tree_;
};

// The largest distance from points every `step` along the lines to the complex's feature edges.
double largest_distance_to_features(const std::vector<Polyline>& lines, const Feature_edges& features, double step)
{
  double largest = 0.;
  for(const Polyline& line : lines)
    for(std::size_t i = 1; i < line.size(); ++i) {
      const K::Vector_3 d = line[i] - line[i - 1];
      const int n = 1 + int(std::sqrt(d.squared_length()) / step);
      for(int k = 0; k <= n; ++k) largest = (std::max)(largest, features.distance(line[i - 1] + (double(k) / n) * d));
    }
  return largest;
}

std::size_t distinct_open_endpoints(const std::vector<Polyline>& lines)
{
  std::set<Point> ends;
  for(const Polyline& line : lines)
    if(line.front() != line.back()) {
      ends.insert(line.front());
      ends.insert(line.back());
    }
  return ends.size();
}

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : std::string(FEATURE_LINES_DATA_DIR) + "/meshes/fandisk.off";
  Polyhedron surface;
  if(!CGAL::IO::read_polygon_mesh(filename, surface) || !CGAL::is_triangle_mesh(surface) || !CGAL::is_closed(surface)) {
    std::cerr << "protect_feature_lines_mesh_3: cannot read a closed triangle mesh from '" << filename << "'\n";
    return 1;
  }

  std::vector<Polyline> lines;
  FL::detect_feature_lines(surface, std::back_inserter(lines));
  if(!lines_meet_only_at_endpoints(lines)) return 1;

  Mesh_domain domain(surface);
  domain.add_features(lines.begin(), lines.end());

  // Coarse sizes, relative to the bounding box: a mesh in seconds.
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(surface);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  const double edge_size = 0.02 * diagonal;
  const Mesh_criteria criteria(params::edge_size = edge_size, params::facet_angle = 25, params::facet_size = 0.05 * diagonal,
                               params::facet_distance = 0.005 * diagonal, params::cell_radius_edge_ratio = 3,
                               params::cell_size = 0.1 * diagonal);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());

  const Feature_edges features(c3t3);
  if(features.empty()) {
    std::cerr << "protect_feature_lines_mesh_3: the mesh has no feature edges\n";
    return 1;
  }
  const double tolerance = 0.01 * diagonal;
  const double largest = largest_distance_to_features(lines, features, 0.25 * edge_size);
  const std::size_t corners = distinct_open_endpoints(lines);
  std::cout << filename << ": " << lines.size() << " lines, " << corners << " distinct endpoints of open lines; mesh: "
            << c3t3.number_of_cells_in_complex() << " tetrahedra, " << c3t3.number_of_edges_in_complex()
            << " feature edges on " << features.curves.size() << " curves, " << c3t3.number_of_corners()
            << " corners; lines within " << largest << " of the feature edges (tolerance " << tolerance << ")\n";
  bool ok = true;
  if(!(largest <= tolerance)) {
    std::cerr << "protect_feature_lines_mesh_3: a protected line is " << largest << " away from the mesh's feature edges\n";
    ok = false;
  }
  if(features.curves.size() != lines.size() || c3t3.number_of_corners() != corners) {
    std::cerr << "protect_feature_lines_mesh_3: " << lines.size() << " lines and " << corners << " endpoints became "
              << features.curves.size() << " curves and " << c3t3.number_of_corners() << " corners\n";
    ok = false;
  }
  return ok ? 0 : 1;
}
