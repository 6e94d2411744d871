// Valley-line extraction (§4): synthetic canyon functions z = 1 - exp(-d²/σ²) around known curves.
#include <CGAL/Feature_lines/valley_lines.h>
#include <CGAL/Feature_lines/internal/input_edge_growth.h>
#include <CGAL/Feature_lines/internal/input_edge_routes.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/property_maps.h>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>

#include "test_meshes.h"

namespace FL = CGAL::Feature_lines;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef std::vector<Point> Polyline;
typedef std::function<double(const Point&)> Distance;

namespace {

// A known curve: its distance function and a dense sampling of it.
struct Curve
{
  Distance distance;
  std::vector<Point> samples;
};

double mean_edge(const Mesh& m)
{
  double s = 0.;
  for(auto e : m.edges()) s += std::sqrt(CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))));
  return s / double(m.number_of_edges());
}

// Canyon function z = 1 - exp(-d²/σ²) with σ = 2 mean edge lengths, plus optional noise.
Mesh::Property_map<Mesh::Vertex_index, double> canyon(Mesh& m, const Distance& d, double noise = 0.)
{
  const double sigma = 2 * mean_edge(m);
  auto z = m.add_property_map<Mesh::Vertex_index, double>("v:z", 0.).first;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-noise, noise);
  for(auto v : m.vertices()) {
    const double x = d(m.point(v));
    z[v] = 1. - std::exp(-x * x / (sigma * sigma)) + (noise > 0 ? u(rng) : 0.);
  }
  return z;
}

template <class NP = FL::parameters::Default_named_parameters>
std::vector<Polyline> valley_lines(Mesh& m, const Distance& d, const NP& np = FL::parameters::default_values(),
                                   double noise = 0.)
{
  auto z = canyon(m, d, noise);
  std::vector<Polyline> lines;
  FL::extract_valley_lines(m, z, std::back_inserter(lines), np);
  return lines;
}

double distance_to_segment(const Point& p, const Point& a, const Point& b)
{
  return std::sqrt(CGAL::squared_distance(p, K::Segment_3(a, b)));
}

double distance_to_lines(const Point& p, const std::vector<Polyline>& lines)
{
  double best = std::numeric_limits<double>::infinity();
  for(const auto& l : lines)
    for(std::size_t i = 0; i + 1 < l.size(); ++i) best = (std::min)(best, distance_to_segment(p, l[i], l[i + 1]));
  return best;
}

// Fraction of output points within `tol` of the curve.
double precision(const std::vector<Polyline>& lines, const Curve& c, double tol)
{
  std::size_t n = 0, good = 0;
  for(const auto& l : lines) for(const auto& p : l) { ++n; good += c.distance(p) <= tol; }
  return n ? double(good) / n : 0.;
}

// Fraction of curve samples within `tol` of the output.
double recall(const std::vector<Polyline>& lines, const Curve& c, double tol)
{
  std::size_t good = 0;
  for(const auto& s : c.samples) good += distance_to_lines(s, lines) <= tol;
  return c.samples.empty() ? 0. : double(good) / c.samples.size();
}

typedef std::pair<std::array<double, 3>, std::array<double, 3> > Segment_key;
std::array<double, 3> key(const Point& p) { return {p.x(), p.y(), p.z()}; }
std::vector<Segment_key> segments(const std::vector<Polyline>& lines)
{
  std::vector<Segment_key> s;
  for(const auto& l : lines)
    for(std::size_t i = 0; i + 1 < l.size(); ++i) s.push_back(std::minmax(key(l[i]), key(l[i + 1])));
  std::sort(s.begin(), s.end());
  return s;
}

bool is_closed(const Polyline& l) { return l.size() > 2 && l.front() == l.back(); }

// The most polylines sharing one endpoint (an open line counts each end).
std::size_t max_endpoint_valence(const std::vector<Polyline>& lines)
{
  std::map<std::array<double, 3>, std::size_t> count;
  for(const auto& l : lines) if(!is_closed(l)) { ++count[key(l.front())]; ++count[key(l.back())]; }
  std::size_t best = 0;
  for(const auto& c : count) best = (std::max)(best, c.second);
  return best;
}

// ---- the known curves --------------------------------------------------------------------

Curve great_circle() // the equator z = 0 of the unit sphere
{
  Curve c;
  c.distance = [](const Point& p) { return std::abs(std::asin((std::max)(-1., (std::min)(1., p.z())))); };
  for(int i = 0; i < 400; ++i) c.samples.emplace_back(std::cos(2 * M_PI * i / 400), std::sin(2 * M_PI * i / 400), 0.);
  return c;
}

Curve small_circle(double height = 0.6) // the latitude circle z = height of the unit sphere
{
  Curve c;
  const double r = std::sqrt(1 - height * height);
  c.distance = [=](const Point& p) {
    const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    return std::sqrt((rho - r) * (rho - r) + (p.z() - height) * (p.z() - height));
  };
  for(int i = 0; i < 300; ++i) c.samples.emplace_back(r * std::cos(2 * M_PI * i / 300), r * std::sin(2 * M_PI * i / 300), height);
  return c;
}

// A straight line in the unit square through (px, py) at angle `deg`, sampled away from the border.
Curve straight_line(double px, double py, double deg, double margin)
{
  Curve c;
  const double ux = std::cos(deg * M_PI / 180), uy = std::sin(deg * M_PI / 180);
  c.distance = [=](const Point& p) { return std::abs(-(p.x() - px) * uy + (p.y() - py) * ux); };
  for(double t = -2; t <= 2; t += 0.002) {
    const double x = px + t * ux, y = py + t * uy;
    if(x > margin && x < 1 - margin && y > margin && y < 1 - margin) c.samples.emplace_back(x, y, 0.);
  }
  return c;
}

Curve crossing_lines(double margin)
{
  const Curve a = straight_line(0.47, 0.52, 20, margin), b = straight_line(0.47, 0.52, 110, margin);
  Curve c;
  c.distance = [=](const Point& p) { return (std::min)(a.distance(p), b.distance(p)); };
  c.samples = a.samples;
  c.samples.insert(c.samples.end(), b.samples.begin(), b.samples.end());
  return c;
}

Mesh sphere() { return test_meshes::to_mesh<Mesh>(test_meshes::icosphere(5)); }
Mesh grid() { return test_meshes::to_mesh<Mesh>(test_meshes::jittered_grid(50, 0.25)); }

auto literal_paper() { return FL::parameters::snap_to_vertices(false).gap_bridging(0.).spur_length(0.); }

void expect_clean(const std::vector<Polyline>& lines)
{
  const auto s = segments(lines);
  EXPECT_TRUE(std::adjacent_find(s.begin(), s.end()) == s.end()) << "duplicate segment";
  for(const auto& seg : s) EXPECT_NE(seg.first, seg.second) << "zero-length segment";
  for(const auto& l : lines) {
    EXPECT_GE(l.size(), 2u);
    for(const auto& p : l) EXPECT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
  }
}

} // namespace

// ---- geometry of the lines ----------------------------------------------------------------

namespace {

struct Circle_case
{
  const char* name;
  Curve (*curve)();
};

const Circle_case circles_of_the_sphere[] = {{"GreatCircle", great_circle}, {"SmallCircle", [] { return small_circle(); }}};

class CircleOfTheSphere : public ::testing::TestWithParam<Circle_case> {};

} // namespace

TEST_P(CircleOfTheSphere, IsOneClosedPolylineOnTheCurve)
{
  Mesh m = sphere();
  const double h = mean_edge(m);
  const Curve c = GetParam().curve();
  const auto lines = valley_lines(m, c.distance);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(is_closed(lines[0]));
  EXPECT_GE(precision(lines, c, h), 1.);
  EXPECT_GE(recall(lines, c, h), 1.);
  expect_clean(lines);
}

INSTANTIATE_TEST_SUITE_P(ValleyLines, CircleOfTheSphere, ::testing::ValuesIn(circles_of_the_sphere),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ValleyLines, StraightLineIsAtMostTwoPolylines)
{
  Mesh m = grid();
  const double h = mean_edge(m);
  const Curve c = straight_line(0.3, 0.41, 27, 2 * h);
  const auto lines = valley_lines(m, c.distance);
  EXPECT_GE(lines.size(), 1u);
  EXPECT_LE(lines.size(), 2u);
  EXPECT_GE(precision(lines, c, h), 1.);
  EXPECT_GE(recall(lines, c, h), 1.);
  expect_clean(lines);
}

TEST(ValleyLines, CrossingLinesMeetAtASharedJunction)
{
  Mesh m = grid();
  const double h = mean_edge(m);
  const Curve c = crossing_lines(2 * h);
  const auto lines = valley_lines(m, c.distance);
  EXPECT_EQ(lines.size(), 4u);
  EXPECT_GE(max_endpoint_valence(lines), 3u);
  EXPECT_GE(precision(lines, c, h), 1.);
  EXPECT_GE(recall(lines, c, h), 0.98);
  expect_clean(lines);
}

TEST(ValleyLines, NoisyCanyonStillGivesAConnectedCircle)
{
  Mesh m = sphere();
  const double h = mean_edge(m);
  const Curve c = small_circle();
  const auto lines = valley_lines(m, c.distance, FL::parameters::default_values(), 0.03);
  EXPECT_GE(lines.size(), 1u);
  EXPECT_LE(lines.size(), 3u);
  EXPECT_GE(precision(lines, c, h), 0.98);
  EXPECT_GE(recall(lines, c, h), 0.98);
  expect_clean(lines);
}

// ---- the paper's literal tracing, and what the connection options change ------------------

TEST(ValleyLines, LiteralPaperTracingLiesOnTheCurve)
{
  Mesh m = sphere();
  const double h = mean_edge(m);
  const Curve c = small_circle();
  for(auto interpolation : {FL::Interpolation::LINEAR, FL::Interpolation::NEAREST}) {
    const auto lines = valley_lines(m, c.distance, literal_paper().interpolation(interpolation).saliency_threshold(0.));
    EXPECT_GE(precision(lines, c, h), 1.);
    EXPECT_GE(recall(lines, c, h), 0.9);
    expect_clean(lines);
  }
}

TEST(ValleyLines, NearestInterpolationGivesMeshVertices)
{
  Mesh m = sphere();
  std::set<std::array<double, 3> > vertices;
  for(auto v : m.vertices()) vertices.insert(key(m.point(v)));
  const auto lines = valley_lines(m, small_circle().distance,
                                  literal_paper().interpolation(FL::Interpolation::NEAREST).saliency_threshold(0.));
  ASSERT_FALSE(lines.empty());
  for(const auto& l : lines) for(const auto& p : l) EXPECT_TRUE(vertices.count(key(p)));
}

TEST(ValleyLines, ConnectionReducesFragmentsOnNoisyCanyons)
{
  Mesh m = sphere();
  const Distance d = small_circle().distance;
  const auto count = [&](const auto& np) { return valley_lines(m, d, np.saliency_threshold(0.), 0.03).size(); };
  const std::size_t literal = count(literal_paper());
  const std::size_t edges_connected = count(FL::parameters::snap_to_vertices(false));
  const std::size_t vertices_literal = count(FL::parameters::snap_to_vertices(true).gap_bridging(0.).spur_length(0.));
  const std::size_t vertices_connected = count(FL::parameters::snap_to_vertices(true));
  std::cout << "polylines for one noisy circle: edge tests " << literal << ", + connection " << edges_connected
            << "; snapped to vertices " << vertices_literal << ", + connection " << vertices_connected << "\n";
  EXPECT_LT(edges_connected, literal);
  EXPECT_LE(edges_connected, 3u);
  EXPECT_LE(vertices_connected, vertices_literal);
  EXPECT_LE(vertices_connected, 3u);
}

// ---- saliency, invariances, meshes --------------------------------------------------------

TEST(ValleyLines, SaliencyFilterIsMonotone)
{
  Mesh m = sphere();
  const Distance d = small_circle().distance;
  std::vector<Segment_key> previous;
  std::size_t previous_count = std::numeric_limits<std::size_t>::max();
  for(double t : {0., 3., 10., 40., 1e4}) {
    const auto lines = valley_lines(m, d, literal_paper().saliency_threshold(t), 0.03);
    const auto s = segments(lines);
    if(t > 0) {
      EXPECT_TRUE(std::includes(previous.begin(), previous.end(), s.begin(), s.end())) << "T(C) = " << t;
    }
    EXPECT_LE(s.size(), previous_count);
    previous = s;
    previous_count = s.size();
  }
  EXPECT_TRUE(previous.empty()); // no line is 10^4 edges long
}

TEST(ValleyLines, InvariantToUniformScaling)
{
  for(double scale : {1e-3, 250.}) {
    auto soup = test_meshes::icosphere(5);
    Mesh m = test_meshes::to_mesh<Mesh>(soup);
    for(auto& p : soup.points) for(double& x : p) x *= scale;
    Mesh ms = test_meshes::to_mesh<Mesh>(soup);
    const auto d = small_circle().distance;
    const auto lines = valley_lines(m, d, FL::parameters::default_values(), 0.03);
    const auto scaled = valley_lines(ms, [&](const Point& p) { return scale * d(Point(p.x() / scale, p.y() / scale, p.z() / scale)); },
                                     FL::parameters::default_values(), 0.03);
    ASSERT_EQ(lines.size(), scaled.size());
    for(std::size_t i = 0; i < lines.size(); ++i) {
      ASSERT_EQ(lines[i].size(), scaled[i].size());
      for(std::size_t k = 0; k < lines[i].size(); ++k)
        EXPECT_LT(std::sqrt(CGAL::squared_distance(lines[i][k], Point(scaled[i][k].x() / scale, scaled[i][k].y() / scale,
                                                                        scaled[i][k].z() / scale))), 1e-9);
    }
  }
}

TEST(ValleyLines, SurfaceMeshAndPolyhedronAgree)
{
  const auto soup = test_meshes::jittered_grid(40, 0.25);
  Mesh m = test_meshes::to_mesh<Mesh>(soup);
  Polyhedron p = test_meshes::to_mesh<Polyhedron>(soup);
  const Distance d = crossing_lines(0.).distance;
  const auto lines = valley_lines(m, d);
  std::map<Polyhedron::Vertex_const_handle, double> zp;
  const double sigma = 2 * mean_edge(m);
  for(auto v : vertices(p)) zp[v] = 1. - std::exp(-std::pow(d(v->point()) / sigma, 2));
  std::vector<Polyline> plines;
  FL::extract_valley_lines(p, boost::make_assoc_property_map(zp), std::back_inserter(plines));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.size(), plines.size());
  EXPECT_EQ(segments(lines), segments(plines));
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(ValleyLines, SameLinesWithOneAndSeveralThreads) // the fits run in parallel
{
  Mesh m = sphere(); // ~10K vertices, all in the ROI: several blocks of fits
  const Curve c = small_circle();
  for(bool snap : {true, false}) {
    auto run = [&](int threads) {
      std::vector<Polyline> lines;
      tbb::task_arena(threads).execute([&] {
        lines = valley_lines(m, c.distance, FL::parameters::roi_threshold(1.1).snap_to_vertices(snap), 0.03);
      });
      return lines;
    };
    const auto one = run(1);
    EXPECT_FALSE(one.empty());
    EXPECT_EQ(one, run(2)); // bit for bit
  }
}
#endif

// ---- degenerate input and bad parameters ----------------------------------------------------

namespace {

// Chains of nodes 0.1 apart (h = 0.1) through the given corner points.
std::pair<FL::internal::Valley_graph, std::vector<std::size_t> > chain_through(const std::vector<FL::internal::Vec3>& corners)
{
  FL::internal::Valley_graph vg;
  std::vector<std::size_t> c;
  for(std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const int steps = int(std::lround((corners[k + 1] - corners[k]).norm() / 0.1));
    for(int i = (k == 0 ? 0 : 1); i <= steps; ++i) {
      FL::internal::Valley_graph::Node n{};
      n.point = corners[k] + (corners[k + 1] - corners[k]) * (double(i) / steps);
      vg.nodes.push_back(n);
      vg.adjacency.emplace_back();
      c.push_back(vg.nodes.size() - 1);
    }
  }
  if((corners.front() - corners.back()).norm() == 0.) c.back() = c.front(); // closed
  return {vg, c};
}

} // namespace

TEST(ValleyLines, ChainsAreSplitAtCornersOnly)
{
  using FL::internal::Vec3;
  const double h = 0.1;
  { // an L: two pieces sharing the corner node
    auto [vg, c] = chain_through({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 2, 0)});
    const auto pieces = FL::internal::split_at_corners(vg, c, h);
    ASSERT_EQ(pieces.size(), 2u);
    EXPECT_EQ(pieces[0].back(), pieces[1].front());
    EXPECT_NEAR((vg.nodes[pieces[0].back()].point - Vec3(2, 0, 0)).norm(), 0., 1e-12);
  }
  { // an L whose arm is shorter than the wide chord: a tail, one piece; longer than it: two
    const double tail = 0.5 * (FL::internal::Valley_tuning::corner_chord_edges +
                               FL::internal::Valley_tuning::corner_wide_chord_edges) * h;
    const double arm = FL::internal::Valley_tuning::corner_wide_chord_edges * h + 0.2;
    auto [vg, c] = chain_through({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, tail, 0)});
    EXPECT_EQ(FL::internal::split_at_corners(vg, c, h).size(), 1u);
    auto [vg2, c2] = chain_through({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, arm, 0)});
    EXPECT_EQ(FL::internal::split_at_corners(vg2, c2, h).size(), 2u);
  }
  { // a square loop: its four sides
    auto [vg, c] = chain_through({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 2, 0), Vec3(0, 2, 0), Vec3(0, 0, 0)});
    const auto pieces = FL::internal::split_at_corners(vg, c, h);
    ASSERT_EQ(pieces.size(), 4u);
    for(const auto& p : pieces) EXPECT_NEAR((vg.nodes[p.front()].point - vg.nodes[p.back()].point).norm(), 2., 1e-9);
  }
  { // a zigzag of one edge's amplitude along a straight line, and a 45° bend: one piece
    std::vector<Vec3> zigzag;
    for(int i = 0; i <= 20; ++i) zigzag.emplace_back(0.2 * i, (i % 2) * 0.1, 0);
    zigzag.emplace_back(4 + 2, 2, 0);
    auto [vg, c] = chain_through(zigzag);
    EXPECT_EQ(FL::internal::split_at_corners(vg, c, h).size(), 1u);
  }
  { // a circle of radius 10 h, closed: unchanged
    std::vector<Vec3> circle;
    for(int i = 0; i <= 60; ++i) circle.emplace_back(std::cos(i * CGAL_PI / 30), std::sin(i * CGAL_PI / 30), 0);
    circle.back() = circle.front();
    auto [vg, c] = chain_through(circle);
    const auto pieces = FL::internal::split_at_corners(vg, c, h);
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_EQ(pieces[0], c);
  }
}

namespace {

// A line of `steps` segments of 0.1 (h) from `a` in direction `d` (unit), as a new chain of `vg`.
std::vector<std::size_t> add_line(FL::internal::Valley_graph& vg, const FL::internal::Vec3& a, const FL::internal::Vec3& d,
                                  int steps)
{
  std::vector<std::size_t> c;
  for(int i = 0; i <= steps; ++i) {
    FL::internal::Valley_graph::Node n{};
    n.point = a + 0.1 * i * d;
    vg.nodes.push_back(n);
    vg.adjacency.emplace_back();
    c.push_back(vg.nodes.size() - 1);
    if(i > 0) vg.add_segment(c[c.size() - 2], c.back());
  }
  return c;
}

// The numbers of nodes of the lines after the gap join of two lines of 20 segments: the first along +x
// to the origin, the second from `start` in direction `d`.
std::vector<std::size_t> joined_across(const FL::internal::Vec3& start, const FL::internal::Vec3& d)
{
  FL::internal::Valley_graph vg;
  add_line(vg, FL::internal::Vec3(-2, 0, 0), FL::internal::Vec3(1, 0, 0), 20);
  add_line(vg, start, d, 20);
  std::vector<std::size_t> sizes;
  for(const auto& line : FL::internal::join_across_gaps(vg, FL::internal::chain_polylines(vg), 0.1, 10.)) sizes.push_back(line.size());
  std::sort(sizes.begin(), sizes.end());
  return sizes;
}

} // namespace

TEST(ValleyLines, FacingFreeEndsAreJoinedAcrossShortGaps)
{
  using FL::internal::Vec3;
  typedef std::vector<std::size_t> Sizes;
  const double gap = 10 * 0.1; // at most 10 h, h = 0.1
  EXPECT_EQ(joined_across(Vec3(0.5, 0, 0), Vec3(1, 0, 0)), (Sizes{42}));                  // in line, 5 h apart
  EXPECT_EQ(joined_across(Vec3(0.9 * gap, 0.1, 0), Vec3(1, 0, 0)), (Sizes{42}));          // just within reach
  EXPECT_EQ(joined_across(Vec3(1.1 * gap, 0, 0), Vec3(1, 0, 0)), (Sizes{21, 21}));        // too far
  // Beside the line's direction, just within and just beyond the cone (both ends see the gap at that angle).
  const double cone = FL::internal::Valley_tuning::gap_join_cone_degrees * CGAL_PI / 180, off = 5 * CGAL_PI / 180;
  EXPECT_EQ(joined_across(0.5 * Vec3(std::cos(cone - off), std::sin(cone - off), 0), Vec3(1, 0, 0)), (Sizes{42}));
  EXPECT_EQ(joined_across(0.5 * Vec3(std::cos(cone + off), std::sin(cone + off), 0), Vec3(1, 0, 0)), (Sizes{21, 21}));
  EXPECT_EQ(joined_across(Vec3(0.3, 0.6, 0), Vec3(1, 0, 0)), (Sizes{21, 21}));            // beside, not ahead
  EXPECT_EQ(joined_across(Vec3(0.5, 0, 0), Vec3(0, 1, 0)), (Sizes{21, 21}));              // not facing back
  EXPECT_EQ(joined_across(Vec3(2.5, 0, 0), Vec3(-1, 0, 0)), (Sizes{42}));                 // facing, either orientation
  // Across a near gap the two directions decide, not the gap's: steeply beside, within and beyond the
  // near reach (0.25 and 0.97 of the gap vector along x and y); side by side in the same direction: apart.
  const double near = FL::internal::Valley_tuning::gap_join_near_edges * 0.1;
  EXPECT_EQ(joined_across(0.8 * near * Vec3(0.25, 0.97, 0), Vec3(1, 0, 0)), (Sizes{42}));
  EXPECT_EQ(joined_across(1.2 * near * Vec3(0.25, 0.97, 0), Vec3(1, 0, 0)), (Sizes{21, 21}));
  EXPECT_EQ(joined_across(Vec3(-0.5, 0.5 * near, 0), Vec3(-1, 0, 0)), (Sizes{21, 21}));
  // An arc of 340° whose ends face each other across the gap: one closed line.
  FL::internal::Valley_graph vg;
  std::vector<std::size_t> arc;
  const double r = 1.;
  for(int i = 0; i <= 60; ++i) {
    FL::internal::Valley_graph::Node n{};
    const double t = (10 + 340. * i / 60) * CGAL_PI / 180;
    n.point = Vec3(r * std::cos(t), r * std::sin(t), 0);
    vg.nodes.push_back(n);
    vg.adjacency.emplace_back();
    arc.push_back(vg.nodes.size() - 1);
    if(i > 0) vg.add_segment(arc[arc.size() - 2], arc.back());
  }
  const auto lines = FL::internal::join_across_gaps(vg, FL::internal::chain_polylines(vg), 0.1, 10.);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].size(), 62u);
  EXPECT_EQ(lines[0].front(), lines[0].back());
}

namespace {

// The numbers of nodes of the lines filtered_polylines() gives (no T(C), no gap join, h = 0.1) for a line
// of 40 segments along +x and one more path of `points`, starting at node `from` of the line and ending at
// its node `to`, each if not beyond the line's 41 nodes.
std::vector<std::size_t> filtered_with_path(std::size_t from, const std::vector<FL::internal::Vec3>& points,
                                            std::size_t to = 1000)
{
  FL::internal::Valley_graph vg;
  const std::vector<std::size_t> line = add_line(vg, FL::internal::Vec3(0, 0, 0), FL::internal::Vec3(1, 0, 0), 40);
  std::size_t last = from < line.size() ? line[from] : vg.nodes.size();
  for(const auto& p : points) {
    FL::internal::Valley_graph::Node n{};
    n.point = p;
    vg.nodes.push_back(n);
    vg.adjacency.emplace_back();
    if(last < vg.nodes.size() - 1) vg.add_segment(last, vg.nodes.size() - 1);
    last = vg.nodes.size() - 1;
  }
  if(to < line.size()) vg.add_segment(last, line[to]);
  std::vector<std::size_t> sizes;
  for(const auto& l : FL::internal::filtered_polylines(vg, 0., 0., 0.1, FL::internal::Keep_all_chains(), true))
    sizes.push_back(l.size());
  std::sort(sizes.begin(), sizes.end());
  return sizes;
}

// Points (x0 + 0.1 k, y, 0) for k = 0 .. steps.
std::vector<FL::internal::Vec3> row(double x0, double y, int steps)
{
  std::vector<FL::internal::Vec3> points;
  for(int k = 0; k <= steps; ++k) points.emplace_back(x0 + 0.1 * k, y, 0.);
  return points;
}

} // namespace

TEST(ValleyLines, ShortLinesBesideOthersAreDropped)
{
  using FL::internal::Vec3;
  typedef std::vector<std::size_t> Sizes;
  const std::size_t none = 1000;
  const double offset = FL::internal::Valley_tuning::redundant_offset_edges * 0.1;
  const int short_steps = int(FL::internal::Valley_tuning::redundant_max_length_edges) / 2;
  // A short branch from node 10 (x = 1) that runs beside the line within the offset: dropped, the line is whole.
  EXPECT_EQ(filtered_with_path(10, row(1.3, 0.5 * offset, short_steps)), (Sizes{41}));
  // Beyond the offset, longer than the maximum, or across the line (a T): kept, and the line cut at node 10.
  EXPECT_EQ(filtered_with_path(10, row(1.3, 1.5 * offset, short_steps)), (Sizes{11, 12, 31}));
  EXPECT_EQ(filtered_with_path(10, row(1.3, 0.5 * offset, 3 * short_steps)), (Sizes{11, 31, 32}));
  std::vector<Vec3> across;
  for(int k = 1; k <= short_steps; ++k) across.emplace_back(1., 0.1 * k, 0.);
  EXPECT_EQ(filtered_with_path(10, across), (Sizes{11, 11, 31}));
  // A short piece of its own beside the line: dropped within the offset, kept beyond it.
  EXPECT_EQ(filtered_with_path(none, row(2., 0.5 * offset, short_steps)), (Sizes{41}));
  EXPECT_EQ(filtered_with_path(none, row(2., 1.5 * offset, short_steps)), (Sizes{short_steps + 1u, 41}));
  // A small loop on the line (a second path from node 20 to node 24): one of its two sides is dropped.
  EXPECT_EQ(filtered_with_path(20, row(2.1, 0.5 * offset, 2), 24), (Sizes{41}));
}

TEST(ValleyLines, CellPairSearchFindsEveryNearPair)
{
  using FL::internal::Vec3;
  // Points on a lattice of step 0.25 (many exactly on cell boundaries) and random ones, with repeats.
  std::vector<Vec3> points;
  for(int i = 0; i < 6; ++i)
    for(int j = 0; j < 6; ++j) points.emplace_back(0.25 * i, 0.25 * j, i == j ? 0.25 : 0.);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1., 2.);
  for(int i = 0; i < 150; ++i) points.emplace_back(u(rng), u(rng), 0.1 * u(rng));
  points.push_back(points[3]);
  std::vector<std::size_t> items;
  for(std::size_t i = 0; i < points.size(); ++i) items.push_back(i);
  for(double radius : {0.25, 0.4, 3.}) {
    std::set<std::pair<std::size_t, std::size_t> > found, expected;
    FL::internal::for_pairs_within(items, [&](std::size_t i) -> const Vec3& { return points[i]; }, radius,
                                   [&](std::size_t a, std::size_t b) {
      EXPECT_LT(a, b);
      EXPECT_TRUE(found.emplace(a, b).second) << "pair reported twice";
      EXPECT_LE((points[a] - points[b]).norm(), 2 * std::sqrt(3.) * radius + 1e-12);
    });
    for(std::size_t a = 0; a < points.size(); ++a)
      for(std::size_t b = a + 1; b < points.size(); ++b)
        if((points[a] - points[b]).norm() <= radius) expected.emplace(a, b);
    for(const auto& p : expected) EXPECT_TRUE(found.count(p)) << p.first << " " << p.second << " at radius " << radius;
  }
  std::size_t calls = 0;
  FL::internal::for_pairs_within(items, [&](std::size_t i) -> const Vec3& { return points[i]; }, 0.,
                                 [&](std::size_t, std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0u); // no reach, no pair
}

// A grid folded into a 90° crease along x = 0.5 (mesh edges), with vertex noise of 0.25 grid steps (in z)
// or none, and a canyon z along the crease and along x = 0.2 on a flat half.
Mesh folded_grid(double noise)
{
  return test_meshes::to_mesh<Mesh>(test_meshes::profiled_grid(40, 0.25, [](double x) { return -std::abs(x - 0.5); }, noise));
}

double median_dihedral_deg(const Mesh& m)
{
  const FL::internal::Discrete_geometry<Mesh> g(m, get(CGAL::vertex_point, m));
  return FL::internal::median_dihedral_angle(g) * 180 / M_PI;
}

std::size_t points_near_x(const std::vector<Polyline>& lines, double x, double tol)
{
  std::size_t k = 0;
  for(const auto& l : lines) for(const auto& p : l) k += std::abs(p.x() - x) < tol;
  return k;
}

TEST(ValleyLines, ContrastFilterDropsFlatLinesOnNoisyMeshesOnly)
{
  const Distance d = [](const Point& p) { return (std::min)(std::abs(p.x() - 0.5), std::abs(p.x() - 0.2)); };
  const double tol = 0.05;
  Mesh noisy = folded_grid(0.25), clean = folded_grid(0.);
  ASSERT_GE(median_dihedral_deg(noisy), 10.); // the filter's noise floor: on
  ASSERT_LT(median_dihedral_deg(clean), 10.); // off
  const auto on = FL::parameters::contrast_threshold(1.);
  // Without the filter both valleys are lines; with it the flat one (no normal jump) goes, the crease stays.
  const auto all = valley_lines(noisy, d);
  EXPECT_GT(points_near_x(all, 0.2, tol), 20u);
  const auto filtered = valley_lines(noisy, d, on);
  EXPECT_EQ(points_near_x(filtered, 0.2, tol), 0u);
  EXPECT_EQ(points_near_x(filtered, 0.5, tol), points_near_x(all, 0.5, tol));
  EXPECT_GT(points_near_x(filtered, 0.5, tol), 20u);
  // On the clean mesh (floor 0) nothing is dropped.
  EXPECT_EQ(valley_lines(clean, d, on).size(), valley_lines(clean, d).size());
  EXPECT_GT(points_near_x(valley_lines(clean, d, on), 0.2, tol), 20u);
}

// A chain of vertex nodes of g, added to vg, through the vertices of `ordered` ((key, vertex) pairs) in order.
std::vector<std::size_t> chain_of_vertices(const FL::internal::Discrete_geometry<Mesh>& g, FL::internal::Valley_graph& vg,
                                           const std::vector<std::pair<double, std::size_t> >& ordered)
{
  std::vector<std::size_t> c;
  for(const auto& yi : ordered) {
    FL::internal::Valley_graph::Node n{};
    n.point = g.input_points[yi.second];
    n.support = {yi.second, 0, 0};
    n.support_size = 1;
    vg.nodes.push_back(n);
    c.push_back(vg.nodes.size() - 1);
  }
  return c;
}

TEST(ValleyLines, ContrastIsThePercentileOfTheJumpsAlongTheLine)
{
  using FL::internal::Vec3;
  const Mesh noisy = folded_grid(0.25);
  const FL::internal::Discrete_geometry<Mesh> g(noisy, get(CGAL::vertex_point, noisy));
  // A chain up the crease column (jumps near 90°) for y < 0.6, then up a flat column near x = 0.2 (noise).
  std::vector<std::pair<double, std::size_t> > crease, flat;
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i) {
    const Vec3 p = g.input_points[i];
    if(std::abs(p.x() - 0.5) < 1e-9 && p.y() < 0.6) crease.emplace_back(p.y(), i);
    else if(std::abs(p.x() - 0.2) < 0.4 / 40 && p.y() >= 0.6) flat.emplace_back(p.y(), i);
  }
  std::sort(crease.begin(), crease.end());
  std::sort(flat.begin(), flat.end());
  crease.insert(crease.end(), flat.begin(), flat.end());
  ASSERT_GT(crease.size(), 30u);
  FL::internal::Valley_graph vg;
  const std::vector<std::size_t> c = chain_of_vertices(g, vg, crease);
  FL::internal::Disc_walk w(g);
  const double r = FL::internal::Valley_tuning::contrast_radius_edges * g.mean_edge_length * g.scale;
  // Every jump along a chain, measured as the filter does, and their `contrast_percentile`.
  const std::size_t percent = std::size_t(FL::internal::Valley_tuning::contrast_percentile);
  auto percentile_of = [&](const std::vector<std::size_t>& chain) {
    std::vector<double> jumps;
    for(std::size_t k = 0; k < chain.size(); ++k) {
      const std::size_t i = vg.nodes[chain[k]].support[0];
      const Vec3 tangent = vg.nodes[chain[(std::min)(k + 1, chain.size() - 1)]].point - vg.nodes[chain[k > 0 ? k - 1 : 0]].point;
      jumps.push_back(FL::internal::normal_jump_radians(g, w.normal, i, w.normal[i].cross(tangent).normalized(), r, w.marks));
    }
    std::sort(jumps.begin(), jumps.end());
    return std::make_pair(jumps[(std::min)(jumps.size() - 1, jumps.size() * percent / 100)], jumps);
  };
  const auto whole = percentile_of(c).second;
  EXPECT_GT(whole.back(), 1.);  // the crease
  EXPECT_LT(whole.front(), .5); // the noise
  // Pieces of the chain, either way along: the decision at the percentile (equal: reached), just above and
  // below it, and beyond every jump. The order in which the jumps come decides where the count stops.
  std::size_t pieces = 0;
  for(std::size_t begin = 0; begin + 6 <= c.size(); begin += 2)
    for(std::size_t end = begin + 6; end <= c.size(); end += 3)
      for(int way = 0; way < 2; ++way) {
        std::vector<std::size_t> piece(c.begin() + std::ptrdiff_t(begin), c.begin() + std::ptrdiff_t(end));
        if(way == 1) std::reverse(piece.begin(), piece.end());
        const double p = percentile_of(piece).first;
        for(double t : {0., p, std::nextafter(p, 0.), std::nextafter(p, 10.), 10.})
          EXPECT_EQ(FL::internal::reaches_contrast(g, vg, piece, r, t, w.normal, w.marks), p >= t) << "threshold " << t << ", piece " << begin << "-" << end;
        ++pieces;
      }
  EXPECT_GT(pieces, 100u);
  EXPECT_TRUE(FL::internal::reaches_contrast(g, vg, {}, r, 10., w.normal, w.marks)); // nothing measured: kept
  // Discs narrower than the faces (the coarse parts of a graded mesh) hold no vertex on either side: the
  // jump cannot be measured, and the line is kept whatever the threshold.
  const double narrow = 1e-3 * g.mean_edge_length * g.scale;
  const std::size_t i = vg.nodes[c.front()].support[0];
  EXPECT_TRUE(std::isinf(FL::internal::normal_jump_radians(g, w.normal, i, w.normal[i].cross(Vec3::UnitY()).normalized(), narrow, w.marks)));
  EXPECT_TRUE(FL::internal::reaches_contrast(g, vg, c, narrow, 10., w.normal, w.marks));
}

// The unit of the contrast filter is the surface's own jump: 0 on a plane; on a sphere of radius R the
// angle between the mean normals of two half-discs, 2 atan(x / R) for the centroid distance x of a
// half-disc of radius r without its band; under noise, far below the median dihedral angle (the discs
// average the noise out) and growing with it. The filter's minimum is k x `contrast_surface_jumps` times it,
// and k times the noise floor where no disc can be measured, at most 45° (or 1.2 noise floors under heavy
// noise, at most 60°).
TEST(ValleyLines, ContrastUnitIsTheSurfacesOwnJump)
{
  const auto radius = [](const FL::internal::Discrete_geometry<Mesh>& g) {
    return FL::internal::Valley_tuning::contrast_radius_edges * g.mean_edge_length * g.scale;
  };
  const auto surface_normal_jump = [](const FL::internal::Discrete_geometry<Mesh>& g, double r) {
    FL::internal::Disc_walk w;
    return FL::internal::surface_normal_jump(g, r, w);
  };
  const auto min_contrast_radians = [](const FL::internal::Discrete_geometry<Mesh>& g, double k, double floor, double r) {
    FL::internal::Disc_walk w;
    return FL::internal::min_contrast_radians(g, k, floor, r, w);
  };
  const Mesh plane = folded_grid(0.), mild = folded_grid(0.1), noisy = folded_grid(0.25);
  const FL::internal::Discrete_geometry<Mesh> gp(plane, get(CGAL::vertex_point, plane)),
      gm(mild, get(CGAL::vertex_point, mild)), gn(noisy, get(CGAL::vertex_point, noisy));
  EXPECT_LT(surface_normal_jump(gp, radius(gp)), 1e-9); // the crease is one column of 40: not the median
  const double jm = surface_normal_jump(gm, radius(gm)), jn = surface_normal_jump(gn, radius(gn));
  EXPECT_GT(jm, 0.);
  EXPECT_GT(jn, 1.5 * jm);
  EXPECT_LT(jn, 0.5 * FL::internal::median_dihedral_angle(gn));

  const Mesh sphere = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(5));
  const FL::internal::Discrete_geometry<Mesh> gs(sphere, get(CGAL::vertex_point, sphere));
  const double r = radius(gs), b = FL::internal::Valley_tuning::contrast_band_fraction * r, R = gs.scale;
  const double area = r * r * (M_PI / 2 - std::asin(b / r)) - b * std::sqrt(r * r - b * b);
  const double x = 2. / 3. * std::pow(r * r - b * b, 1.5) / area;
  EXPECT_NEAR(surface_normal_jump(gs, r), 2. * std::atan(x / R), 0.02 * 2. * std::atan(x / R));

  const double floor = FL::internal::median_dihedral_angle(gn), degree = M_PI / 180.;
  const double units = FL::internal::Valley_tuning::contrast_surface_jumps;
  const double cap = FL::internal::max_contrast_cap_radians(floor);
  EXPECT_NEAR(min_contrast_radians(gn, 1., floor, radius(gn)), (std::min)(cap, units * jn), 1e-12);
  EXPECT_NEAR(min_contrast_radians(gn, 2., floor, radius(gn)), (std::min)(cap, 2. * units * jn), 1e-12);
  const double narrow = 1e-3 * radius(gn); // no vertex on either side: nothing measured
  EXPECT_EQ(surface_normal_jump(gn, narrow), 0.);
  EXPECT_NEAR(min_contrast_radians(gn, 1., floor, narrow), (std::min)(cap, floor), 1e-12);
  EXPECT_EQ(min_contrast_radians(gp, 1., FL::internal::median_dihedral_angle(gp), radius(gp)), 0.); // clean

  // The cap: 45° up to a noise floor of 37.5°, then 1.2 times the floor, at most 60° (from 50° on).
  ASSERT_GT(1e3 * units * jn, 60. * degree); // k = 1000: the cap decides
  EXPECT_NEAR(min_contrast_radians(gn, 1e3, 20. * degree, radius(gn)), 45. * degree, 1e-12);
  EXPECT_NEAR(min_contrast_radians(gn, 1e3, 37. * degree, radius(gn)), 45. * degree, 1e-12);
  EXPECT_NEAR(min_contrast_radians(gn, 1e3, 45. * degree, radius(gn)), 54. * degree, 1e-12);
  EXPECT_NEAR(min_contrast_radians(gn, 1e3, 50. * degree, radius(gn)), 60. * degree, 1e-12);
  EXPECT_NEAR(min_contrast_radians(gn, 1e3, 75. * degree, radius(gn)), 60. * degree, 1e-12);
}

// Where creases are dense (90° creases 10 grid steps apart, so that most discs of 4 steps see one), the
// surface's own jump stays near that of the noise alone (a grid with one crease, the same noise) and far
// below the median of the samples, which the creases set.
TEST(ValleyLines, SurfaceJumpLeavesDenseCreasesOut)
{
  const double period = 1. / 3.; // creases at every sixth of the grid
  const auto zigzag = [period](double x) { const double u = x / period - std::floor(x / period); return period * (std::min)(u, 1. - u); };
  const auto fold = [](double x) { return -std::abs(x - 0.5); };
  const Mesh one = test_meshes::to_mesh<Mesh>(test_meshes::profiled_grid(60, 0.25, fold, 0.25)),
             many = test_meshes::to_mesh<Mesh>(test_meshes::profiled_grid(60, 0.25, zigzag, 0.25));
  const FL::internal::Discrete_geometry<Mesh> g1(one, get(CGAL::vertex_point, one)), gz(many, get(CGAL::vertex_point, many));
  const double r = FL::internal::Valley_tuning::contrast_radius_edges * g1.mean_edge_length * g1.scale;
  FL::internal::Disc_walk w1, wz;
  const double j1 = FL::internal::surface_normal_jump(g1, r, w1), jz = FL::internal::surface_normal_jump(gz, r, wz);
  EXPECT_GT(jz, 0.5 * j1);
  EXPECT_LT(jz, 2.5 * j1);
  std::vector<double> samples = FL::internal::surface_jump_samples(gz, r, wz);
  ASSERT_GT(samples.size(), 3000u); // every vertex of the 61 x 61 grid that measures a jump
  EXPECT_GT(FL::internal::median_in_place(samples), 1.8 * jz);
}

// A chain of vertex nodes up the column x = 1/2 of a `profiled_grid()` mesh.
std::vector<std::size_t> middle_column_chain(const FL::internal::Discrete_geometry<Mesh>& g, FL::internal::Valley_graph& vg)
{
  std::vector<std::pair<double, std::size_t> > column;
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i)
    if(std::abs(g.input_points[i].x() - 0.5) < 1e-12) column.emplace_back(g.input_points[i].y(), i);
  std::sort(column.begin(), column.end());
  return chain_of_vertices(g, vg, column);
}

TEST(ValleyLines, ShallowLineTestTellsACreaseFromARoundedEdge)
{
  // An 18° crease along x = 1/2, and a 60° bend rounded over a band 0.2 wide (8 grid steps) around it,
  // both under vertex noise of 0.1 grid steps.
  auto crease = [](double x) { return test_meshes::crease_height(x, 18.); };
  auto rounded = [](double x) { return test_meshes::rounded_bend_height(x, 60., 0.1); };
  for(double noise : {0., 0.1}) {
    const Mesh a = test_meshes::to_mesh<Mesh>(test_meshes::profiled_grid(40, 0.25, crease, noise));
    const Mesh b = test_meshes::to_mesh<Mesh>(test_meshes::profiled_grid(40, 0.25, rounded, noise));
    auto concentrated = [](const Mesh& m) {
      const FL::internal::Discrete_geometry<Mesh> g(m, get(CGAL::vertex_point, m));
      FL::internal::Valley_graph vg;
      const std::vector<std::size_t> c = middle_column_chain(g, vg);
      EXPECT_EQ(c.size(), 41u);
      FL::internal::Disc_walk w(g);
      const double h = g.mean_edge_length * g.scale;
      return FL::internal::concentrates_jump(g, vg, c, FL::internal::Valley_tuning::shallow_line_disc_edges * h,
                                             FL::internal::Valley_tuning::shallow_line_wide_disc_edges * h, w.normal, w.marks);
    };
    EXPECT_TRUE(concentrated(a)) << "crease, noise " << noise;
    EXPECT_FALSE(concentrated(b)) << "rounded edge, noise " << noise;
  }
}

namespace {

struct Constant_canyon_case
{
  const char* name;
  Mesh (*mesh)();
  double z;
};

const Constant_canyon_case constant_canyons[] = {
    {"OneIsNoRoi", sphere, 1.},
    {"ZeroIsFlat", grid, 0.}, // z = 0 everywhere: λ1 = 0, no valley direction
    {"OnAnEmptyMesh", [] { return Mesh(); }, 0.}};

class ConstantCanyon : public ::testing::TestWithParam<Constant_canyon_case> {};

} // namespace

TEST_P(ConstantCanyon, GivesNoLines)
{
  Mesh m = GetParam().mesh();
  std::vector<Polyline> lines;
  FL::extract_valley_lines(m, CGAL::Constant_property_map<Mesh::Vertex_index, double>(GetParam().z),
                           std::back_inserter(lines));
  EXPECT_TRUE(lines.empty());
}

INSTANTIATE_TEST_SUITE_P(ValleyLines, ConstantCanyon, ::testing::ValuesIn(constant_canyons),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ValleyLines, NanCanyonValueThrows)
{
  Mesh m = sphere();
  auto z = canyon(m, great_circle().distance);
  z[*std::next(m.vertices().begin(), 17)] = std::numeric_limits<double>::quiet_NaN();
  std::vector<Polyline> lines;
  EXPECT_THROW(FL::extract_valley_lines(m, z, std::back_inserter(lines)), std::invalid_argument);
}

TEST(ValleyLines, BadParametersThrow)
{
  Mesh m = sphere();
  auto z = canyon(m, great_circle().distance);
  std::vector<Polyline> lines;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto out = std::back_inserter(lines);
  EXPECT_THROW(FL::extract_valley_lines(m, z, out, FL::parameters::roi_threshold(-0.1)), std::invalid_argument);
  EXPECT_THROW(FL::extract_valley_lines(m, z, out, FL::parameters::roi_threshold(nan)), std::invalid_argument);
  EXPECT_THROW(FL::extract_valley_lines(m, z, out, FL::parameters::saliency_threshold(-1.)), std::invalid_argument);
  EXPECT_THROW(FL::extract_valley_lines(m, z, out, FL::parameters::saliency_threshold(nan)), std::invalid_argument);
  EXPECT_THROW(FL::extract_valley_lines(m, z, out, FL::parameters::gap_bridging(-2.)), std::invalid_argument);
  EXPECT_THROW(FL::extract_valley_lines(m, z, out, FL::parameters::spur_length(inf)), std::invalid_argument);
  EXPECT_THROW(FL::extract_valley_lines(m, z, out, FL::parameters::contrast_threshold(-1.)), std::invalid_argument);
  EXPECT_TRUE(lines.empty());
}

// Routes on input edges (input_edge_routes.h): a coarse grid folded by 90° along the column of vertices
// x = 1/2, and lines of points beside the fold, as the valley lines of its refinement run.
namespace {

using Route_geometry = FL::internal::Discrete_geometry<Mesh>;
// the bent floors of the routes on input subdivided once and twice
constexpr double once = FL::internal::Valley_tuning::crease_bent_floors(1);
constexpr double deep = FL::internal::Valley_tuning::crease_bent_floors(2);

std::vector<FL::internal::Vec3> line_beside(double x, double y0, double y1, double step)
{
  std::vector<FL::internal::Vec3> l;
  for(double y = y0; y <= y1 + 1e-12; y += step) l.emplace_back(x, y, -std::abs(x - 0.5));
  return l;
}

} // namespace

TEST(InputEdgeRoutes, ALineBesideACreaseMovesOntoItsInputEdges)
{
  const Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::profiled_grid(12, 0.25, [](double x) { return -std::abs(x - 0.5); }, 0.));
  const Route_geometry g(m, get(CGAL::vertex_point, m));
  const double h = g.mean_edge_length, floor = 10. * M_PI / 180.;
  const FL::internal::Input_edge_router<Route_geometry> router(g, floor, once);
  // beside the fold by a third of an edge: the route runs on the fold's vertices, end to end
  const std::vector<std::size_t> path = router.route(line_beside(0.5 + 0.3 * h, 0.05, 0.95, 0.25 * h)).vertices;
  ASSERT_GE(path.size(), 8u);
  for(std::size_t v : path) EXPECT_NEAR(g.input_points[v].x(), 0.5, 1e-12);
  EXPECT_LT(g.input_points[path.front()].y(), 0.05 + 1.5 * h);
  EXPECT_GT(g.input_points[path.back()].y(), 0.95 - 1.5 * h);
  // on a flat part there is no crease to move onto
  EXPECT_TRUE(router.route(line_beside(0.2 + 0.3 * h, 0.05, 0.95, 0.25 * h)).points.empty());
  // nor with the noise floor of a mesh whose every edge bends as much as the fold, subdivided once (2 floors:
  // 100° > 90°); subdivided twice, 1.5 floors (75°) take the fold
  const auto beside = line_beside(0.5 + 0.3 * h, 0.05, 0.95, 0.25 * h);
  const double high_floor = 50. * M_PI / 180.;
  EXPECT_TRUE(FL::internal::Input_edge_router<Route_geometry>(g, high_floor, once).route(beside).points.empty());
  EXPECT_FALSE(FL::internal::Input_edge_router<Route_geometry>(g, high_floor, deep).route(beside).points.empty());

  // Two lines along the fold that meet at a point beside it (a junction), a third on top of the first and a
  // line on the flat part: the first two move, meeting where they met; the third is dropped; the last stays.
  const auto a = line_beside(0.5 + 0.3 * h, 0.05, 0.5, 0.25 * h), b = line_beside(0.5 + 0.3 * h, a.back().y(), 0.95, 0.25 * h);
  const auto c = line_beside(0.5 - 0.2 * h, 0.05, 0.5, 0.25 * h), flat = line_beside(0.2, 0.05, 0.95, 0.25 * h);
  const std::vector<std::vector<FL::internal::Vec3> > moved = FL::internal::routed_on_input_edges(g, {a, b, c, flat}, floor, 1);
  ASSERT_EQ(moved.size(), 3u);
  EXPECT_EQ(moved[0].back(), a.back());
  EXPECT_EQ(moved[1].front(), a.back());
  for(std::size_t k = 0; k + 1 < moved[0].size(); ++k) EXPECT_NEAR(moved[0][k].x(), 0.5, 1e-12);
  for(std::size_t k = 1; k < moved[1].size(); ++k) EXPECT_NEAR(moved[1][k].x(), 0.5, 1e-12);
  EXPECT_EQ(moved[2], flat);
}

TEST(InputEdgeRoutes, AnEndInsideAnInputEdgeStartsTheRouteThere)
{
  // A line of the refinement from the midpoint of one edge of the fold to the midpoint of the next, bending
  // beside the fold's vertex between them: the route is those two half edges, not one vertex or a detour.
  const Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::profiled_grid(12, 0.25, [](double x) { return -std::abs(x - 0.5); }, 0.));
  const Route_geometry g(m, get(CGAL::vertex_point, m));
  std::vector<std::size_t> on_fold; // the fold's vertices by y
  for(std::size_t v = 0; v < g.input_points.size(); ++v)
    if(g.input_points[v].x() == 0.5) on_fold.push_back(v);
  std::sort(on_fold.begin(), on_fold.end(), [&](std::size_t u, std::size_t v) { return g.input_points[u].y() < g.input_points[v].y(); });
  ASSERT_EQ(on_fold.size(), 13u);
  const auto fold = [&](std::size_t j) { return g.input_points[on_fold[j]]; };
  const FL::internal::Vec3 a = 0.5 * (fold(5) + fold(6)), b = 0.5 * (fold(6) + fold(7));
  const FL::internal::Vec3 beside(0.5 + 0.2 * g.mean_edge_length, fold(6).y(), -0.2 * g.mean_edge_length);
  const auto route = FL::internal::Input_edge_router<Route_geometry>(g, 10. * M_PI / 180., once).route({a, beside, b});
  ASSERT_EQ(route.points.size(), 3u);
  EXPECT_EQ(route.points.front(), a);
  EXPECT_EQ(route.points.back(), b);
  EXPECT_EQ(route.vertices, (std::vector<std::size_t>{on_fold[6]}));
}

TEST(InputEdgeRoutes, NearestVertexOfTheCellsIsTheNearest)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<FL::internal::Vec3> points;
  for(int i = 0; i < 300; ++i) points.emplace_back(u(rng), 0.3 * u(rng), 0.05 * u(rng));
  const FL::internal::Vertex_cells cells(points, 0.07);
  for(int q = 0; q < 200; ++q) {
    const FL::internal::Vec3 p(1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng)); // inside the cloud and away from it
    std::size_t brute = 0;
    for(std::size_t i = 1; i < points.size(); ++i)
      if((points[i] - p).norm() < (points[brute] - p).norm()) brute = i;
    EXPECT_EQ(cells.nearest(p), brute);
  }
  const std::vector<FL::internal::Vec3> none;
  EXPECT_EQ(FL::internal::Vertex_cells(none, 1.).nearest(FL::internal::Vec3(0, 0, 0)), std::numeric_limits<std::size_t>::max());
}

// Continuations along input edges (input_edge_growth.h), on the folded grid of the routes above.
namespace {

struct Fold_case
{
  Mesh mesh;
  Route_geometry geometry;
  std::vector<std::size_t> fold; // the fold's vertices by y

  explicit Fold_case(const Mesh& m) : mesh(m), geometry(mesh, get(CGAL::vertex_point, mesh))
  {
    for(std::size_t v = 0; v < geometry.input_points.size(); ++v)
      if(geometry.input_points[v].x() == 0.5) fold.push_back(v);
    std::sort(fold.begin(), fold.end(), [&](std::size_t u, std::size_t v) { return geometry.input_points[u].y() < geometry.input_points[v].y(); });
  }
  FL::internal::Vec3 at(std::size_t j) const { return geometry.input_points[fold[j]]; }
  std::vector<FL::internal::Vec3> on_fold(std::size_t j0, std::size_t j1) const
  {
    std::vector<FL::internal::Vec3> l;
    for(std::size_t j = j0; j <= j1; ++j) l.push_back(at(j));
    return l;
  }
};

Fold_case fold_case(double degrees)
{
  return Fold_case(test_meshes::to_mesh<Mesh>(
      test_meshes::profiled_grid(12, 0.25, [degrees](double x) { return test_meshes::crease_height(x, degrees); }, 0.)));
}

} // namespace

TEST(InputEdgeGrowth, APieceOfACreaseGoesOnToItsEnds)
{
  const Fold_case c = fold_case(60.);
  ASSERT_EQ(c.fold.size(), 13u);
  const double floor = 10. * M_PI / 180.;
  const auto grown = FL::internal::grown_along_input_creases(c.geometry, {c.on_fold(4, 7)}, floor, 1);
  ASSERT_EQ(grown.size(), 1u);
  EXPECT_EQ(grown[0], c.on_fold(0, 12)); // along the fold to the border, not onto the flat edges
  // a noise floor of 35°: the fold's edges do not bend by 2 floors, the line of input subdivided once stays as
  // it is; subdivided twice, 1.5 floors (52.5°) take them
  const double high_floor = 35. * M_PI / 180.;
  EXPECT_EQ(FL::internal::grown_along_input_creases(c.geometry, {c.on_fold(4, 7)}, high_floor, 1)[0], c.on_fold(4, 7));
  EXPECT_EQ(FL::internal::grown_along_input_creases(c.geometry, {c.on_fold(4, 7)}, high_floor, 2)[0], c.on_fold(0, 12));
  // a line on an edge of a flat part has nothing to go on along
  const auto& p = c.geometry.input_points;
  std::size_t v0 = 0;
  while(!(p[v0].x() < 0.25 && p[v0].y() > 0.4 && p[v0].y() < 0.6)) ++v0;
  std::size_t v1 = v0;
  for(int j : FL::internal::stiffness_column(c.geometry, v0))
    if(std::size_t(j) != v0 && p[std::size_t(j)].x() < 0.35) v1 = std::size_t(j);
  ASSERT_NE(v1, v0);
  const std::vector<FL::internal::Vec3> flat{p[v0], p[v1]};
  EXPECT_EQ(FL::internal::grown_along_input_creases(c.geometry, {flat}, floor, 1)[0], flat);
}

TEST(InputEdgeGrowth, TwoPiecesOfACreaseBecomeOneLine)
{
  const Fold_case c = fold_case(60.);
  const double floor = 10. * M_PI / 180.;
  std::vector<FL::internal::Vec3> second = c.on_fold(7, 9);
  std::reverse(second.begin(), second.end()); // either orientation
  const auto grown = FL::internal::grown_along_input_creases(c.geometry, {c.on_fold(2, 4), second}, floor, 1);
  ASSERT_EQ(grown.size(), 1u);
  std::vector<FL::internal::Vec3> line = grown[0];
  if(line.front() != c.at(0)) std::reverse(line.begin(), line.end());
  EXPECT_EQ(line, c.on_fold(0, 12));
}

TEST(InputEdgeGrowth, AnEndInsideAnInputEdgeGoesOnToItsFarVertex)
{
  const Fold_case c = fold_case(60.);
  std::vector<FL::internal::Vec3> l = c.on_fold(4, 6);
  l.push_back(0.5 * (c.at(6) + c.at(7)));
  const auto grown = FL::internal::grown_along_input_creases(c.geometry, {l}, 10. * M_PI / 180., 1);
  ASSERT_EQ(grown.size(), 1u);
  EXPECT_EQ(grown[0], c.on_fold(0, 12));
  // an end inside an edge off the fold (from its vertex 6 across a flat part) is not continued; the front is
  const auto& p = c.geometry.input_points;
  std::size_t off = c.fold[6];
  for(int j : FL::internal::stiffness_column(c.geometry, c.fold[6]))
    if(p[std::size_t(j)].x() != 0.5) off = std::size_t(j);
  ASSERT_NE(off, c.fold[6]);
  std::vector<FL::internal::Vec3> turning = c.on_fold(4, 6);
  turning.push_back(0.5 * (c.at(6) + p[off]));
  std::vector<FL::internal::Vec3> expected = c.on_fold(0, 6);
  expected.push_back(turning.back());
  EXPECT_EQ(FL::internal::grown_along_input_creases(c.geometry, {turning}, 10. * M_PI / 180., 1)[0], expected);
}

TEST(InputEdgeRoutes, BacktracksAreRemoved)
{
  using Router = FL::internal::Input_edge_router<Route_geometry>;
  EXPECT_EQ(Router::without_backtracks({1, 2, 3, 2, 4}), (std::vector<std::size_t>{1, 2, 4}));
  EXPECT_EQ(Router::without_backtracks({1, 2, 3, 4, 3, 2, 5}), (std::vector<std::size_t>{1, 2, 5}));
  EXPECT_EQ(Router::without_backtracks({5, 1, 2, 3, 1, 5}), (std::vector<std::size_t>{1, 2, 3, 1})); // closed
}
