// Robustness (issue #8): bad meshes, bad parameters and the tool's failures, each with its
// documented behaviour (manual: "Robustness and bad input"), and property tests on random meshes.
#include <CGAL/Feature_lines/IO/mesh_file_check.h>
#include <CGAL/Feature_lines/IO/polylines.h>
#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/convex_hull_3.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <tuple>

#include "cad_meshes.h"
#include "test_meshes.h"

namespace FL = CGAL::Feature_lines;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index V;
typedef std::vector<std::vector<Point> > Lines;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

template <class NP = FL::parameters::Default_named_parameters>
Lines detect(const Mesh& m, const NP& np = FL::parameters::default_values())
{
  Lines lines;
  FL::detect_feature_lines(m, std::back_inserter(lines), np);
  return lines;
}

double bbox_diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 b = PMP::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
}

// The output contract: finite points on the surface, >= 2 points per line, no zero-length segment.
void expect_valid_lines(const Mesh& m, const Lines& lines, const std::string& what)
{
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;
  Tree tree(faces(m).first, faces(m).second, m);
  const double tolerance = 1e-9 * bbox_diagonal(m);
  for(const auto& l : lines) {
    ASSERT_GE(l.size(), 2u) << what;
    for(std::size_t i = 0; i < l.size(); ++i) {
      const Point& p = l[i];
      ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())) << what;
      EXPECT_LE(std::sqrt(tree.squared_distance(p)), tolerance) << what << ": " << p << " is off the surface";
      if(i > 0) EXPECT_GT(CGAL::squared_distance(l[i - 1], p), 0.) << what << ": zero-length segment at " << p;
    }
  }
}

// Every segment of `a` has a segment of `b` with both ends within `tol` (either direction).
bool segments_covered(const Lines& a, const Lines& b, double tol)
{
  for(const auto& la : a)
    for(std::size_t i = 1; i < la.size(); ++i) {
      bool found = false;
      for(const auto& lb : b)
        for(std::size_t j = 1; j < lb.size() && !found; ++j) {
          const double same = CGAL::squared_distance(la[i - 1], lb[j - 1]) + CGAL::squared_distance(la[i], lb[j]);
          const double flip = CGAL::squared_distance(la[i - 1], lb[j]) + CGAL::squared_distance(la[i], lb[j - 1]);
          found = (std::min)(same, flip) <= 2 * tol * tol;
        }
      if(!found) return false;
    }
  return true;
}

void expect_same_lines(const Lines& a, const Lines& b, double tol, const std::string& what)
{
  EXPECT_TRUE(segments_covered(a, b, tol)) << what << ": a segment of the first result is missing in the second";
  EXPECT_TRUE(segments_covered(b, a, tol)) << what << ": a segment of the second result is missing in the first";
}

template <class F>
void expect_invalid_argument(F f, const std::string& message_part)
{
  try {
    f();
    ADD_FAILURE() << "no exception; expected one saying '" << message_part << "'";
  } catch(const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
  }
}

Mesh cube(std::size_t n = 8) { return test_meshes::to_mesh<Mesh>(cad_meshes::irregular_cube(n).soup); }

Mesh scaled(Mesh m, double s)
{
  for(V v : m.vertices()) m.point(v) = CGAL::ORIGIN + s * (m.point(v) - CGAL::ORIGIN);
  return m;
}

void append(test_meshes::Soup& to, const test_meshes::Soup& s, double dx)
{
  const std::size_t offset = to.points.size();
  for(auto p : s.points) { p[0] += dx; to.points.push_back(p); }
  for(auto t : s.triangles) to.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

} // namespace

// ---- polygon faces ------------------------------------------------------------------------

TEST(BadMesh, PolygonFacesAreRejectedAndTriangulatingThemIsTheFix)
{
  Mesh m = cube(6);
  // Merge two adjacent triangles into a quad.
  const auto h = *std::find_if(m.halfedges().begin(), m.halfedges().end(), [&](auto h) { return !m.is_border(m.edge(h)); });
  CGAL::Euler::join_face(h, m);
  expect_invalid_argument([&] { detect(m); }, "non-triangle");
  ASSERT_TRUE(PMP::triangulate_faces(m));
  expect_valid_lines(m, detect(m), "triangulated");
}

// ---- non-manifold input ---------------------------------------------------------------------

TEST(BadMesh, NonManifoldEdgeSoupIsRepairedByOrientPolygonSoup)
{
  // Three fins on one edge: no Surface_mesh can hold it; orient_polygon_soup duplicates the edge.
  std::vector<Point> points = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}, {-1, 0.2, 0.5}, {0, -1, 0.5}};
  std::vector<std::vector<std::size_t> > polygons = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  ASSERT_FALSE(PMP::is_polygon_soup_a_polygon_mesh(polygons));
  PMP::orient_polygon_soup(points, polygons);
  ASSERT_TRUE(PMP::is_polygon_soup_a_polygon_mesh(polygons));
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
  EXPECT_EQ(m.number_of_faces(), 3u);
  expect_valid_lines(m, detect(m), "repaired fins");
}

TEST(BadMesh, NonManifoldVertexIsAcceptedAsIsAndAfterDuplication)
{
  // Two open fans (cones with a slit) pinched at their common apex: a Surface_mesh holds this vertex.
  test_meshes::Soup s;
  s.points.push_back({0, 0, 0});
  for(int side : {-1, 1})
    for(int k = 0; k < 8; ++k)
      s.points.push_back({std::cos(k * M_PI / 4), std::sin(k * M_PI / 4), side * 1.});
  Mesh m;
  std::vector<V> vs;
  for(const auto& p : s.points) vs.push_back(m.add_vertex(Point(p[0], p[1], p[2])));
  for(int c = 0; c < 2; ++c)
    for(int k = 0; k < 7; ++k) {
      const V a = vs[1 + 8 * c + k], b = vs[1 + 8 * c + (k + 1) % 8];
      ASSERT_NE(c == 0 ? m.add_face(vs[0], b, a) : m.add_face(vs[0], a, b), Mesh::null_face());
    }
  const Lines pinched = detect(m);
  expect_valid_lines(m, pinched, "pinched");
  EXPECT_EQ(PMP::duplicate_non_manifold_vertices(m), 1u);
  expect_valid_lines(m, detect(m), "duplicated apex");
}

// ---- degenerate triangles ---------------------------------------------------------------------

TEST(BadMesh, ZeroAreaNeedleAndCapTrianglesGiveValidLines)
{
  Mesh m = cube(8);
  std::vector<V> inner; // vertices away from the creases, each with >= 3 neighbours
  for(V v : m.vertices()) inner.push_back(v);
  auto neighbours = [&](V v) {
    std::vector<V> n;
    for(V w : CGAL::vertices_around_target(m.halfedge(v), m)) n.push_back(w);
    return n;
  };
  std::mt19937 rng(3);
  std::shuffle(inner.begin(), inner.end(), rng);
  std::size_t k = 0;
  auto next = [&] { return inner[k++ * 7 % inner.size()]; };
  for(int i = 0; i < 3; ++i) { V v = next(); m.point(v) = m.point(neighbours(v)[0]); }       // zero-length edge
  for(int i = 0; i < 3; ++i) {                                                                 // needles
    V v = next(); const auto n = neighbours(v);
    m.point(v) = m.point(n[0]) + 1e-10 * (m.point(v) - m.point(n[0]));
  }
  for(int i = 0; i < 3; ++i) {                                                                 // caps: v on the segment of two neighbours
    V v = next(); const auto n = neighbours(v);
    m.point(v) = CGAL::midpoint(m.point(n[0]), m.point(n[1]));
  }
  for(double refinement : {0., 0.04}) {
    auto z = m.add_property_map<V, double>("v:z", -1.).first;
    const Lines lines = detect(m, FL::parameters::refinement(refinement).vertex_canyon_map(z));
    expect_valid_lines(m, lines, "degenerate");
    for(V v : m.vertices()) EXPECT_TRUE(std::isfinite(z[v]));
    EXPECT_FALSE(lines.empty()) << "the cube's creases are lost around a few bad triangles";
    m.remove_property_map(z);
  }
}

// ---- duplicate and isolated vertices ----------------------------------------------------------

TEST(BadMesh, DuplicateVerticesMakeASeamThatRepairingTheSoupRemoves)
{
  // The cube with the vertices of some triangles duplicated: that patch is cut loose (a border).
  const auto soup = cad_meshes::irregular_cube(8).soup;
  const Mesh whole = test_meshes::to_mesh<Mesh>(soup);
  test_meshes::Soup cut = soup;
  std::map<std::size_t, std::size_t> copy;
  for(std::size_t f = 0; f < cut.triangles.size() / 6; ++f)
    for(auto& i : cut.triangles[f]) {
      if(!copy.count(i)) { copy[i] = cut.points.size(); cut.points.push_back(cut.points[i]); }
      i = copy[i];
    }
  const Mesh seam = test_meshes::to_mesh<Mesh>(cut);
  ASSERT_EQ(seam.number_of_faces(), whole.number_of_faces());
  ASSERT_FALSE(CGAL::is_closed(seam));
  expect_valid_lines(seam, detect(seam), "seam");
  // The documented repair: merge the duplicate points of the soup.
  std::vector<Point> points;
  for(const auto& p : cut.points) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t> > polygons;
  for(const auto& t : cut.triangles) polygons.push_back({t[0], t[1], t[2]});
  PMP::repair_polygon_soup(points, polygons);
  Mesh repaired;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, repaired);
  ASSERT_EQ(repaired.number_of_vertices(), whole.number_of_vertices());
  expect_same_lines(detect(whole), detect(repaired), 1e-9 * bbox_diagonal(whole), "repaired");
}

TEST(BadMesh, IsolatedVerticesChangeNothingAndKeepZOne)
{
  const Mesh m = cube(8);
  Mesh with = m;
  const V far = with.add_vertex(Point(50, 50, 50)), near = with.add_vertex(Point(0.1, 0.2, 0.3));
  auto z = with.add_property_map<V, double>("v:z", -1.).first;
  const Lines a = detect(m), b = detect(with, FL::parameters::vertex_canyon_map(z));
  ASSERT_FALSE(a.empty());
  expect_same_lines(a, b, 1e-9 * bbox_diagonal(m), "isolated vertices");
  EXPECT_EQ(z[far], 1.);
  EXPECT_EQ(z[near], 1.);
}

// ---- components, borders, removed elements ----------------------------------------------------

TEST(BadMesh, TinyComponentsBesideALargeOne)
{
  test_meshes::Soup s = cad_meshes::irregular_cube(8).soup;
  test_meshes::Soup triangle, tetrahedron;
  triangle.points = {{0, 0, 0}, {0.3, 0, 0}, {0, 0.3, 0}};
  triangle.triangles = {{0, 1, 2}};
  tetrahedron.points = {{0, 0, 0}, {0.3, 0, 0}, {0, 0.3, 0}, {0, 0, 0.3}};
  tetrahedron.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  append(s, triangle, 3.);
  append(s, tetrahedron, 4.);
  const Mesh all = test_meshes::to_mesh<Mesh>(s);
  expect_valid_lines(all, detect(all), "cube + triangle + tetrahedron");
  for(const auto* alone : {&triangle, &tetrahedron}) {
    const Mesh m = test_meshes::to_mesh<Mesh>(*alone);
    for(double refinement : {0., 0.01}) expect_valid_lines(m, detect(m, FL::parameters::refinement(refinement)), "alone");
  }
}

TEST(BadMesh, HolesAndOpenBordersAreNotFeatures)
{
  // A flat open square and a sphere with holes: smooth surfaces, so no line, border or not.
  const Mesh flat = test_meshes::to_mesh<Mesh>(test_meshes::jittered_grid(16, 0.3));
  const Lines on_flat = detect(flat);
  expect_valid_lines(flat, on_flat, "flat square");
  EXPECT_TRUE(on_flat.empty());
  test_meshes::Soup sphere = test_meshes::icosphere(3);
  std::vector<std::array<std::size_t, 3> > kept; // without two polar caps
  for(const auto& t : sphere.triangles) {
    int in_cap = 0;
    for(std::size_t i : t) in_cap += std::abs(sphere.points[i][2]) > 0.8;
    if(in_cap < 3) kept.push_back(t);
  }
  sphere.triangles = kept;
  const Mesh holes = test_meshes::to_mesh<Mesh>(sphere);
  const Lines on_holes = detect(holes);
  expect_valid_lines(holes, on_holes, "holes");
  EXPECT_TRUE(on_holes.empty());
}

TEST(BadMesh, RemovedElementsGiveTheSameResultAsTheCollectedMesh)
{
  Mesh m = cube(8);
  for(int i = 0; i < 5; ++i) { // removing vertices leaves holes, triangulated again: the mesh has garbage
    const V v = *std::next(m.vertices().begin(), 17 * i + 3);
    const auto h = CGAL::Euler::remove_center_vertex(m.halfedge(v), m);
    PMP::triangulate_face(m.face(h), m);
  }
  ASSERT_TRUE(m.has_garbage());
  Mesh collected = m;
  collected.collect_garbage();
  auto za = m.add_property_map<V, double>("v:z", -1.).first;
  auto zb = collected.add_property_map<V, double>("v:z", -1.).first;
  const Lines a = detect(m, FL::parameters::vertex_canyon_map(za)), b = detect(collected, FL::parameters::vertex_canyon_map(zb));
  expect_valid_lines(m, a, "garbage");
  expect_same_lines(a, b, 1e-9 * bbox_diagonal(m), "garbage vs collected");
  std::map<Point, double> z_by_point; // collect_garbage() renumbers the vertices
  for(V v : collected.vertices()) z_by_point[collected.point(v)] = zb[v];
  for(V v : m.vertices()) EXPECT_NEAR(za[v], z_by_point.at(m.point(v)), 1e-9);
}

// ---- coordinates -----------------------------------------------------------------------------

TEST(BadMesh, NonFiniteCoordinatesAreRejected)
{
  for(double bad : {not_a_number, infinity, -infinity}) {
    Mesh m = cube(4);
    m.point(*std::next(m.vertices().begin(), 5)) = Point(0, bad, 0);
    expect_invalid_argument([&] { detect(m); }, "NaN or infinite coordinate");
    Mesh isolated = cube(4); // even on a vertex that no face uses
    isolated.add_vertex(Point(bad, 0, 0));
    expect_invalid_argument([&] { detect(isolated); }, "NaN or infinite coordinate");
  }
}

TEST(BadMesh, VerticesWithoutFacesGiveNoLines)
{
  Mesh m;
  m.add_vertex(Point(0, 0, 0));
  m.add_vertex(Point(1, 0, 0));
  EXPECT_TRUE(detect(m).empty());
}

TEST(BadMesh, HugeAndTinyScalesGiveTheScaledLines)
{
  const Mesh unit = cube(8);
  const Lines reference = detect(unit);
  ASSERT_FALSE(reference.empty());
  for(double s : {1e-7, 1e7}) {
    const Mesh m = scaled(unit, s);
    const Lines lines = detect(m);
    expect_valid_lines(m, lines, "scale " + std::to_string(s));
    Lines back;
    for(const auto& l : lines) {
      back.emplace_back();
      for(const auto& p : l) back.back().push_back(CGAL::ORIGIN + (p - CGAL::ORIGIN) / s);
    }
    expect_same_lines(reference, back, 1e-6 * bbox_diagonal(unit), "scale " + std::to_string(s));
  }
}

TEST(BadMesh, ExtremeButFiniteCoordinates)
{
  // Lengths are computed without overflow or underflow down to 1e-300 and up to 1e300 (checked
  // back at scale 1, where the AABB tree's squared distances do not overflow) ...
  const Mesh unit = cube(4);
  for(double s : {1e-300, 1e300}) {
    Lines back;
    for(const auto& l : detect(scaled(unit, s))) {
      back.emplace_back();
      for(const auto& p : l) back.back().push_back(CGAL::ORIGIN + (p - CGAL::ORIGIN) / s);
    }
    expect_valid_lines(unit, back, "scale " + std::to_string(s));
  }
  // ... and a bounding box beyond DBL_MAX is refused.
  Mesh m = cube(4);
  m.point(*m.vertices().begin()) = Point(1.7e308, 0, 0);
  m.point(*std::next(m.vertices().begin())) = Point(-1.7e308, 0, 0);
  expect_invalid_argument([&] { detect(m); }, "too large");
}

// ---- measures ---------------------------------------------------------------------------------

TEST(BadMeasure, ConstantMeasureGivesNoLines)
{
  const Mesh m = cube(8);
  Mesh with = m;
  auto u0 = with.add_property_map<V, double>("v:u0", 3.).first;
  auto z = with.add_property_map<V, double>("v:z", -1.).first;
  EXPECT_TRUE(detect(with, FL::parameters::vertex_measure_map(u0).vertex_canyon_map(z)).empty());
  for(V v : with.vertices()) EXPECT_NEAR(z[v], 1., 1e-9);
}

TEST(BadMeasure, NonFiniteMeasureValuesAreRejected)
{
  Mesh m = cube(4);
  auto u0 = m.add_property_map<V, double>("v:u0", 0.).first;
  auto u3 = m.add_property_map<V, std::array<double, 3> >("v:u3", {0., 0., 0.}).first;
  for(double bad : {not_a_number, infinity}) {
    u0[*m.vertices().begin()] = bad;
    u3[*m.vertices().begin()] = {0., bad, 0.};
    expect_invalid_argument([&] { detect(m, FL::parameters::vertex_measure_map(u0)); }, "NaN or infinite");
    expect_invalid_argument([&] { detect(m, FL::parameters::vertex_measure_map(u3)); }, "NaN or infinite");
  }
  // A finite measure that overflows once scaled is rejected the same way.
  u0[*m.vertices().begin()] = 1e300;
  expect_invalid_argument([&] { detect(m, FL::parameters::vertex_measure_map(u0).measure_scale(1e10)); }, "NaN or infinite");
}

// ---- parameters -------------------------------------------------------------------------------
// Already tested elsewhere: beta, roi_threshold, refinement < 0, a missing camera or colours
// (test_detect); each Canyon and valley parameter on its own stage (test_canyon, test_valley_lines).

TEST(BadParameters, OutOfRangeValuesThroughTheWholePipeline)
{
  const Mesh m = cube(4);
  for(double bad : {0., -1., not_a_number, infinity}) {
    expect_invalid_argument([&] { detect(m, FL::parameters::alpha(bad)); }, "alpha");
    expect_invalid_argument([&] { detect(m, FL::parameters::gamma(bad)); }, "gamma");
    expect_invalid_argument([&] { detect(m, FL::parameters::epsilon(bad)); }, "epsilon");
    expect_invalid_argument([&] { detect(m, FL::parameters::time_step(bad)); }, "time_step");
    expect_invalid_argument([&] { detect(m, FL::parameters::measure_scale(bad)); }, "measure_scale");
  }
  for(double bad : {-1., not_a_number, infinity}) {
    expect_invalid_argument([&] { detect(m, FL::parameters::saliency_threshold(bad)); }, "saliency_threshold");
    expect_invalid_argument([&] { detect(m, FL::parameters::spur_length(bad)); }, "spur_length");
    expect_invalid_argument([&] { detect(m, FL::parameters::gap_bridging(bad)); }, "gap_bridging");
    expect_invalid_argument([&] { detect(m, FL::parameters::edge_length_unit(bad)); }, "edge_length_unit");
  }
  expect_invalid_argument([&] { detect(m, FL::parameters::refinement(infinity)); }, "refinement");
  expect_invalid_argument([&] { detect(m, FL::parameters::convergence_tolerance(not_a_number)); }, "convergence_tolerance");
  for(auto measure : {FL::Measure::CONTOUR, FL::Measure::CONTOUR_BAND})
    for(double bad : {0., -0.5, 1.5, not_a_number})
      expect_invalid_argument([&] { detect(m, FL::parameters::measure(measure)
                                                 .camera_position(Point(0, 0, 5)).contour_threshold(bad)); }, "contour_threshold");
  for(auto measure : {FL::Measure::CONTOUR, FL::Measure::CONTOUR_BAND, FL::Measure::VIEW_ALIGNMENT})
    for(double bad : {not_a_number, infinity})
      expect_invalid_argument([&] { detect(m, FL::parameters::measure(measure).camera_position(Point(0, bad, 5))); },
                              "camera_position");
}

TEST(BadParameters, EdgeCasesThatAreValid)
{
  const Mesh m = cube(6);
  // No iteration: z stays 1, so there is no valley; the lines on the sharp edges of a clean coarse mesh
  // do not read z.
  EXPECT_TRUE(detect(m, FL::parameters::number_of_iterations(0).sharp_edge_angle(0.)).empty());
  EXPECT_EQ(detect(m, FL::parameters::number_of_iterations(0)), detect(m));
  // A camera on a vertex: that vertex has no view direction and gets 0.
  const Point on_vertex = m.point(*m.vertices().begin());
  for(auto measure : {FL::Measure::CONTOUR, FL::Measure::CONTOUR_BAND, FL::Measure::VIEW_ALIGNMENT})
    expect_valid_lines(m, detect(m, FL::parameters::measure(measure).camera_position(on_vertex)), "camera on a vertex");
  // Huge but finite parameters.
  expect_valid_lines(m, detect(m, FL::parameters::alpha(1e6).beta(1e6).time_step(1e3)), "huge parameters");
  expect_valid_lines(m, detect(m, FL::parameters::roi_threshold(1e9).saliency_threshold(0.).refinement(1e9)), "huge thresholds");
}

// ---- property tests on random meshes ------------------------------------------------------------

namespace {

double uniform(std::mt19937& rng, double lo, double hi) { return lo + (hi - lo) * cad_meshes::internal::uniform01(rng); }

// Kind 0: convex hull of random points on a sphere; 1: a torus with random radii and jitter;
// 2: a noisy icosphere. All small (<= ~600 faces).
test_meshes::Soup random_soup(int kind, std::mt19937& rng)
{
  test_meshes::Soup s;
  if(kind == 0) {
    std::vector<Point> points;
    std::normal_distribution<double> g;
    const int n = 20 + int(rng() % 80);
    for(int i = 0; i < n; ++i) {
      const K::Vector_3 d(g(rng), g(rng), g(rng));
      points.push_back(CGAL::ORIGIN + d / std::sqrt(d.squared_length()));
    }
    Mesh hull;
    CGAL::convex_hull_3(points.begin(), points.end(), hull);
    for(V v : hull.vertices()) s.points.push_back({hull.point(v).x(), hull.point(v).y(), hull.point(v).z()});
    for(auto f : hull.faces()) {
      std::array<std::size_t, 3> t;
      int c = 0;
      for(V v : CGAL::vertices_around_face(hull.halfedge(f), hull)) t[c++] = std::size_t(v);
      s.triangles.push_back(t);
    }
    return s;
  }
  if(kind == 1) {
    s = test_meshes::torus(8 + rng() % 12, 5 + rng() % 8, 1., uniform(rng, 0.2, 0.6));
    for(auto& p : s.points) for(double& x : p) x += uniform(rng, -0.02, 0.02);
    return s;
  }
  s = test_meshes::icosphere(2, uniform(rng, 0.5, 2.));
  std::normal_distribution<double> g(0., 0.03);
  for(auto& p : s.points) for(double& x : p) x += g(rng);
  return s;
}

// The same soup with its vertices inserted in the order `order`.
test_meshes::Soup permuted(const test_meshes::Soup& s, const std::vector<std::size_t>& order)
{
  test_meshes::Soup out;
  std::vector<std::size_t> where(order.size());
  for(std::size_t i = 0; i < order.size(); ++i) { where[order[i]] = i; out.points.push_back(s.points[order[i]]); }
  for(auto t : s.triangles) out.triangles.push_back({where[t[0]], where[t[1]], where[t[2]]});
  return out;
}

template <class F>
void with_random_parameters(std::mt19937& rng, F f)
{
  const FL::Measure measures[] = {FL::Measure::NORMALS, FL::Measure::MEAN_CURVATURE, FL::Measure::GAUSSIAN_CURVATURE};
  const double refinements[] = {0., 0.08, 0.2};
  f(FL::parameters::measure(measures[rng() % 3])
        .alpha(uniform(rng, 0.05, 1.))
        .beta(uniform(rng, 0.05, 0.5))
        .gamma(uniform(rng, 0.2, 1.))
        .epsilon(uniform(rng, 0.2, 1.))
        .time_step(uniform(rng, 1e-4, 1e-2))
        .number_of_iterations(2 + unsigned(rng() % 6))
        .roi_threshold(uniform(rng, 0.05, 0.5))
        .saliency_threshold(uniform(rng, 0., 8.))
        .refinement(refinements[rng() % 3]));
}

} // namespace

TEST(Properties, RandomMeshesAndParametersGiveValidOrderIndependentLines)
{
  std::size_t with_lines = 0;
  for(unsigned seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    const test_meshes::Soup s = random_soup(int(seed % 3), rng);
    std::vector<std::size_t> order(s.points.size());
    for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    const Mesh m = test_meshes::to_mesh<Mesh>(s), p = test_meshes::to_mesh<Mesh>(permuted(s, order));
    const std::string what = "seed " + std::to_string(seed);
    with_random_parameters(rng, [&](const auto& np) {
      const Lines a = detect(m, np), b = detect(p, np);
      expect_valid_lines(m, a, what);
      expect_same_lines(a, b, 1e-6 * bbox_diagonal(m), what + ", permuted vertices");
      with_lines += !a.empty();
    });
  }
  EXPECT_GE(with_lines, 8u) << "too few random cases produce lines to test anything";
}

// ---- the check of mesh files before CGAL reads them (IO/mesh_file_check.h) ---------------------

namespace {

void put_uint32(std::string& bytes, std::uint32_t x, bool big_endian)
{
  for(int i = 0; i < 4; ++i) bytes.push_back(char((x >> (8 * (big_endian ? 3 - i : i))) & 0xFF));
}

// A binary PLY triangle whose face list announces `list_length` indices (3 is the honest value).
std::string binary_ply_triangle(std::uint32_t list_length, bool big_endian = false)
{
  std::string bytes = std::string("ply\nformat binary_") + (big_endian ? "big" : "little") +
                      "_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 1\nproperty list uint int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for(float f : xyz) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    put_uint32(bytes, u, big_endian);
  }
  put_uint32(bytes, list_length, big_endian);
  for(std::uint32_t i : {0u, 1u, 2u}) put_uint32(bytes, i, big_endian);
  return bytes;
}

// An ASCII PLY of the 3 vertices of a triangle followed by the header lines `elements` and the body
// lines `items` of further elements.
std::string ascii_ply_triangle_vertices_and(const std::string& elements, const std::string& items)
{
  return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n" + elements +
         "end_header\n0 0 0\n1 0 0\n0 1 0\n" + items;
}

std::string ascii_ply_triangle_with_list_length(const std::string& length)
{
  return ascii_ply_triangle_vertices_and("element face 1\nproperty list uchar int vertex_indices\n", length + " 0 1 2\n");
}

const char* const off_triangle = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

// The file's check result and its one-line reason.
std::pair<bool, std::string> check(const std::string& name, const std::string& content)
{
  const std::string path = testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << content;
  std::string error;
  const bool ok = FL::IO::check_mesh_file(path, error);
  return {ok, error};
}

// The forged files of the kind: every count fits its field, none fits the file.
std::vector<std::pair<std::string, std::string> > forged_mesh_files()
{
  return {{"fl_forged_list.ply", binary_ply_triangle(0xFFFFFFF0u)},
          {"fl_forged_list_big_endian.ply", binary_ply_triangle(0xFFFFFFF0u, true)},
          {"fl_forged_list_ascii.ply", ascii_ply_triangle_with_list_length("4000000000")},
          {"fl_forged_face_count.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"},
          {"fl_forged_header.off", "OFF\n2000000000 2000000000 0\n0 0 0\n"}};
}

} // namespace

TEST(MeshFileCheck, HonestFilesPass)
{
  for(const auto& [name, content] : std::vector<std::pair<std::string, std::string> >{
          {"fl_honest.ply", binary_ply_triangle(3)}, {"fl_honest_big_endian.ply", binary_ply_triangle(3, true)},
          {"fl_honest_ascii.ply", ascii_ply_triangle_with_list_length("3")}, {"fl_honest.off", off_triangle},
          {"fl_honest_colours.off", "COFF\n3 1 0\n0 0 0 1 0 0\n1 0 0 1 0 0\n0 1 0 1 0 0 1\n3 0 1 2 0.5 0.5 0.5\n"},
          {"fl_honest_comments.off", "# c\nOFF # c\n3 1\n0\n# c\n0 0 0\n1 0 0\n0 1 0 # c\n\n3 0 1 2 255 0 0\n"},
          {"fl_other_format.obj", "anything\n"}}) {
    const auto [ok, error] = check(name, content);
    EXPECT_TRUE(ok) << name << ": " << error;
  }
  // A binary PLY of a real mesh, as CGAL writes it.
  Mesh m = cube(3);
  const std::string path = testing::TempDir() + "fl_cube_binary.ply";
  std::ofstream os(path, std::ios::binary);
  CGAL::IO::set_binary_mode(os);
  ASSERT_TRUE(CGAL::IO::write_PLY(os, m));
  os.close();
  std::string error;
  EXPECT_TRUE(FL::IO::check_mesh_file(path, error)) << error;
}

TEST(MeshFileCheck, EveryOffAndPlyMeshOfCgalsDataSetPasses)
{
  const std::string dir = std::string(FEATURE_LINES_DATA_DIR) + "/meshes";
  if(std::string(FEATURE_LINES_DATA_DIR).empty() || !std::filesystem::is_directory(dir)) GTEST_SKIP() << "no CGAL data set";
  std::size_t checked = 0;
  for(const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if(ext != ".off" && ext != ".ply") continue;
    std::string error;
    EXPECT_TRUE(FL::IO::check_mesh_file(entry.path().string(), error)) << entry.path() << ": " << error;
    ++checked;
  }
  EXPECT_GE(checked, 20u);
}

TEST(MeshFileCheck, ForgedCountsAndListLengthsFailWithOneLine)
{
  for(const auto& [name, content] : forged_mesh_files()) {
    const auto start = std::chrono::steady_clock::now();
    const auto [ok, error] = check(name, content);
    EXPECT_FALSE(ok) << name;
    EXPECT_FALSE(error.empty()) << name;
    EXPECT_EQ(error.find('\n'), std::string::npos) << name;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.) << name;
  }
}

TEST(MeshFileCheck, TruncatedAndMalformedFilesFail)
{
  const std::string honest = binary_ply_triangle(3);
  for(const auto& [name, content] : std::vector<std::pair<std::string, std::string> >{
          {"fl_short.ply", honest.substr(0, honest.size() - 2)},
          {"fl_short_ascii.ply", ascii_ply_triangle_with_list_length("5")},
          {"fl_negative_list.ply", ascii_ply_triangle_with_list_length("-3")},
          {"fl_unknown_type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n0\n"},
          {"fl_float_count.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list float int v\nend_header\n1 0\n"},
          {"fl_no_end.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"},
          // Faces without a list of 32-bit vertex indices, and edges without an earlier face list of them:
          // CGAL's reader reads both through an uninitialized flag (found by the fuzzer).
          {"fl_face_without_indices.ply",
           ascii_ply_triangle_vertices_and("element face 1\nproperty list uchar int verdex_indices\n", "3 0 1 2\n")},
          {"fl_face_short_indices.ply",
           ascii_ply_triangle_vertices_and("element face 1\nproperty list uchar short vertex_indices\n", "3 0 1 2\n")},
          {"fl_edges_without_faces.ply",
           ascii_ply_triangle_vertices_and("element edge 1\nproperty int vertex1\nproperty int vertex2\n", "0 1\n")},
          {"fl_edges_without_indices.ply", ascii_ply_triangle_vertices_and("element edge 1\nproperty int weight\n", "7\n")},
          {"fl_edges_of_another_type.ply",
           ascii_ply_triangle_vertices_and("element face 1\nproperty list uchar int vertex_indices\n"
                                           "element edge 1\nproperty uint vertex1\nproperty uint vertex2\n",
                                           "3 0 1 2\n0 1\n")},
          // Properties that CGAL's Surface_mesh reader takes by name through a cast to the type it expects.
          {"fl_integer_points.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty int x\nend_header\n0\n"},
          {"fl_mixed_points.ply",
           "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty float y\nend_header\n0 0\n"},
          {"fl_float_colour.ply", ascii_ply_triangle_vertices_and("element face 1\nproperty list uchar int vertex_indices\n"
                                                                  "property float red\n", "3 0 1 2 0.5\n")},
          {"fl_edges_after_an_empty_face_list.ply",
           ascii_ply_triangle_vertices_and("element face 1\nproperty list uchar int vertex_indices\nelement faces 0\n"
                                           "property list uchar uint vertex_indices\n"
                                           "element edge 1\nproperty int vertex1\nproperty int vertex2\n",
                                           "3 0 1 2\n0 1\n")},
          // ASCII values that CGAL reads otherwise than as one whole token.
          {"fl_list_length_beyond_uchar.ply", ascii_ply_triangle_with_list_length("259")},
          {"fl_decimal_uchar.ply", ascii_ply_triangle_vertices_and("element face 1\nproperty list uchar int vertex_indices\n"
                                                                   "property uchar red\n", "3 0 1 2 1.5\n")},
          {"fl_word_for_a_float.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\nnan\n"},
          {"fl_negative_header.off", "OFF\n-3 1 0\n0 0 0\n"},
          {"fl_edge_count_overflow_binary.off", std::string("OFF BINARY\n\0\0\0\3\0\0\0\1\x7f\xff\xff\xff", 23) +
                                                    std::string(36, '\0') + std::string("\0\0\0\3\0\0\0\0\0\0\0\1\0\0\0\2\0\0\0\0", 20)},
          {"fl_edge_count_overflow.off", "OFF\n3 1 1960723084\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"}, // found by the fuzzer
          // CGAL 5.5's OFF scanner reads these out of bounds: vertex textures (found by the fuzzer), a colour
          // missing after a line with one, a colour of two numbers, a negative colour index.
          {"fl_textures.off", "STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n"},
          {"fl_vertex_colour_missing.off", "COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0\n0 1 0 0 255 0\n3 0 1 2\n"},
          {"fl_face_colour_of_two.off", "COFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0\n"},
          {"fl_negative_colour_index.off", "COFF\n3 1 0\n0 0 0 -3\n1 0 0 1\n0 1 0 2\n3 0 1 2\n"},
          {"fl_colours_and_short.off", "COFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n"}, // found by the fuzzer
          {"fl_colours_and_short_faces.off", "COFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0"},
          // CGAL's keyword ends at the first character that is not alphanumeric, and consumes it.
          {"fl_keyword_and_comment.off", "OFF#\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n9 0 1 2\n"},
          {"fl_short_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"}}) {
    const auto [ok, error] = check(name, content);
    EXPECT_FALSE(ok) << name;
    EXPECT_FALSE(error.empty()) << name;
  }
}

// CGAL 5.5's reader skips a header line it does not know and, without a word, stops; the check refuses
// both, naming the line, so that a header it accepts is read as CGAL reads it (found by the fuzzer: a
// face index of -1 in Surface_mesh's reader, test/Feature_lines/fuzz/corpus/negative_face_index_ascii.ply).
TEST(MeshFileCheck, HeaderLinesThatCgalReadsOtherwiseAreRefusedByNumber)
{
  const std::string faces = "element face 1\nproperty list uchar int vertex_indices\n";
  for(const auto& [name, content, line] : std::vector<std::tuple<std::string, std::string, std::string> >{
          {"fl_misspelt_property.ply", ascii_ply_triangle_vertices_and("propelty uchar red\n" + faces, "3 0 1 2\n"), "7"},
          {"fl_unknown_keyword.ply", ascii_ply_triangle_vertices_and("prz\n" + faces, "3 0 1 2\n"), "7"},
          {"fl_blank_line.ply", ascii_ply_triangle_vertices_and("\n" + faces, "3 0 1 2\n"), "7"},
          {"fl_extra_word.ply", ascii_ply_triangle_vertices_and("element face 1 2\n", "3 0 1 2\n"), "7"},
          {"fl_twice_named.ply", ascii_ply_triangle_vertices_and("property float x\n" + faces, "3 0 1 2\n"), "7"},
          {"fl_no_signature.ply", "ply ascii\nformat ascii 1.0\nend_header\n", "1"},
          // CGAL takes line 2 as the format line whatever its first word.
          {"fl_format_late.ply", "ply\ncomment binary_little_endian 1.0\nformat ascii 1.0\nend_header\n", "2"},
          {"fl_format_without_version.ply", "ply\nformat ascii\nend_header\n", "2"}}) {
    const auto [ok, error] = check(name, content);
    EXPECT_FALSE(ok) << name;
    EXPECT_EQ(error.rfind("PLY header line " + line + " '", 0), 0u) << name << ": " << error;
    EXPECT_NE(error.find("not understood"), std::string::npos) << name << ": " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << name;
  }
  // What CGAL reads as the check does passes: comments, obj_info, CR line endings, blanks around words.
  const auto [ok, error] = check("fl_comments_and_crlf.ply",
                                 "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nobj_info any\r\n"
                                 "element vertex 3\r\nproperty float x\r\n  property\tfloat y \r\nproperty float z\r\n" +
                                     faces + "end_header\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n");
  EXPECT_TRUE(ok) << error;
}

// ---- the command-line tool ---------------------------------------------------------------------

#ifdef FEATURE_LINES_TOOL
#include <sys/wait.h>

namespace {

struct Tool_run
{
  int exit_code = -1; // -1 if it did not exit normally (a crash)
  std::vector<std::string> stderr_lines;
};

// `shell_prefix` runs before the tool in the same shell (resource limits, environment).
Tool_run run_tool(const std::string& input, const std::string& output, const std::string& options = "",
                  const std::string& shell_prefix = "")
{
  // One file per test: ctest runs the tests of this file in parallel processes.
  const std::string err = testing::TempDir() + "fl_rob_stderr_" +
                          testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
  const int status = std::system((shell_prefix + std::string(FEATURE_LINES_TOOL) + " " + input + " -o " + output + " --quiet " +
                                  options + " 2> " + err + " > /dev/null").c_str());
  Tool_run r;
  if(WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  std::ifstream is(err);
  for(std::string line; std::getline(is, line);) r.stderr_lines.push_back(line);
  return r;
}

std::string write_file(const std::string& name, const std::string& content)
{
  const std::string path = testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

std::string ply_triangle(const std::string& indices)
{
  return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 " + indices + "\n";
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

} // namespace

TEST(Tool, BadInputsGiveOneLineAndExitOneAndNoOutput)
{
  const std::vector<std::pair<std::string, std::string> > bad = {
      {"fl_rob_empty.off", "OFF\n0 0 0\n"},
      {"fl_rob_no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"},
      {"fl_rob_fins.off", "OFF\n5 3 0\n0 0 0\n0 0 1\n1 0 0.5\n-1 0.2 0.5\n0 -1 0.5\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"},
      {"fl_rob_nan.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\nnan 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
      {"fl_rob_huge.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n1e999 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
      {"fl_rob_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"},
      {"fl_rob_index_negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"},
      {"fl_rob_truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1"},
      {"fl_rob_garbage.off", std::string("\x01\xff\x7f garbage \n\n", 15)},
      {"fl_rob_garbage.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1 2\n"},
      // Found by the fuzzer: CGAL 5.5's Surface_mesh PLY reader does not check face indices.
      {"fl_rob_index_big.ply", ply_triangle("0 1 70000")},
      {"fl_rob_index_negative.ply", ply_triangle("0 -1 2")},
      // Its edge reader does not check vertex1 and vertex2 either.
      {"fl_rob_edge_index.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nelement face 1\nproperty list uchar int vertex_indices\nelement edge 1\n"
                                "property int vertex1\nproperty int vertex2\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 9\n"},
      // A header line that CGAL's reader skips (found by the fuzzer).
      {"fl_rob_unknown_header_line.ply", "ply\nformat ascii 1.0\nelement vertex 3\nprz\nproperty float x\n"
                                         "property float y\nproperty float z\nelement face 1\n"
                                         "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"fl_rob_property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n"},
      {"fl_rob_count_negative.ply", "ply\nformat ascii 1.0\nelement vertex -1\nproperty float x\nend_header\n0\n"},
      {"fl_rob_count_huge.ply", "ply\nformat ascii 1.0\nelement vertex 99999999\nproperty float x\nend_header\n0\n"},
      {"fl_rob_no_extension", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"}};
  const std::string out = testing::TempDir() + "fl_rob_out.polylines.txt";
  for(const auto& [name, content] : bad) {
    std::remove(out.c_str());
    const Tool_run r = run_tool(write_file(name, content), out);
    EXPECT_EQ(r.exit_code, 1) << name;
    ASSERT_EQ(r.stderr_lines.size(), 1u) << name;
    EXPECT_EQ(r.stderr_lines[0].rfind("feature_lines: ", 0), 0u) << name << ": " << r.stderr_lines[0];
    EXPECT_FALSE(exists(out)) << name;
    EXPECT_FALSE(exists(out + ".tmp")) << name;
  }
}

// Limits of the tool's run on a forged file: a regression fails the test instead of taking the machine.
constexpr unsigned long long forged_run_memory_kib = 4000000; // ulimit -v, in KiB
constexpr int forged_run_cpu_seconds = 60;                  // ulimit -t
constexpr double forged_run_max_seconds = 10.;               // wall clock (sanitizer builds included)

TEST(Tool, ForgedCountsFailAtOnceWithOneLineUnderAMemoryLimit)
{
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of address space: limit the resident memory instead.
  const std::string limits = "ulimit -t " + std::to_string(forged_run_cpu_seconds) +
                             "; ASAN_OPTIONS=\"$ASAN_OPTIONS:hard_rss_limit_mb=" +
                             std::to_string(forged_run_memory_kib / 1024) + ":allocator_may_return_null=1\" ";
#else
  const std::string limits = "ulimit -v " + std::to_string(forged_run_memory_kib) + "; ulimit -t " +
                             std::to_string(forged_run_cpu_seconds) + "; ";
#endif
  const std::string out = testing::TempDir() + "fl_rob_forged.polylines.txt";
  for(const auto& [name, content] : forged_mesh_files()) {
    std::remove(out.c_str());
    const auto start = std::chrono::steady_clock::now();
    const Tool_run r = run_tool(write_file(name, content), out, "", limits);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 1) << name;
    EXPECT_LT(seconds, forged_run_max_seconds) << name;
    ASSERT_EQ(r.stderr_lines.size(), 1u) << name;
    // The check's reason, not an allocation failure of CGAL's reader.
    EXPECT_NE(r.stderr_lines[0].find(name), std::string::npos) << r.stderr_lines[0];
    EXPECT_EQ(r.stderr_lines[0].find("alloc"), std::string::npos) << r.stderr_lines[0];
    EXPECT_FALSE(exists(out)) << name;
  }
  // The honest binary triangle is read (one triangle: no line, but no error either).
  const Tool_run honest = run_tool(write_file("fl_rob_honest_binary.ply", binary_ply_triangle(3)), out, "", limits);
  EXPECT_EQ(honest.exit_code, 0) << (honest.stderr_lines.empty() ? "" : honest.stderr_lines[0]);
}

TEST(Tool, BadParameterValuesGiveOneLineAndLeaveAnOldOutputUntouched)
{
  Mesh m = cube(4);
  const std::string in = testing::TempDir() + "fl_rob_cube.off";
  ASSERT_TRUE(CGAL::IO::write_polygon_mesh(in, m, CGAL::parameters::stream_precision(17)));
  const std::string out = write_file("fl_rob_old.polylines.txt", "old content\n");
  for(const std::string options : {"--alpha -1", "--epsilon 0", "--roi nan", "--refinement inf", "--measure scalar:nothing"}) {
    const Tool_run r = run_tool(in, out, options);
    EXPECT_EQ(r.exit_code, 1) << options;
    EXPECT_EQ(r.stderr_lines.size(), 1u) << options;
    std::ifstream is(out);
    std::string content((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    EXPECT_EQ(content, "old content\n") << options;
    EXPECT_FALSE(exists(out + ".tmp")) << options;
  }
}

TEST(Tool, PolygonFacesAreTriangulated)
{
  const std::string in = write_file("fl_rob_box.off",
      "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  const std::string out = testing::TempDir() + "fl_rob_box.polylines.txt";
  std::remove(out.c_str());
  const Tool_run r = run_tool(in, out, "--refinement 0.05");
  ASSERT_EQ(r.exit_code, 0);
  Lines lines;
  ASSERT_TRUE(FL::IO::read_polylines(out, lines));
  Mesh box;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(in, box));
  PMP::triangulate_faces(box);
  expect_valid_lines(box, lines, "box");
}
#endif
