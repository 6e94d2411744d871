// detect_feature_lines: the whole pipeline on meshes with known feature lines.
#include <CGAL/Feature_lines/IO/lines.h>
#include <CGAL/Feature_lines/IO/polylines.h>
#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>
#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cstdlib>
#include <map>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "cad_meshes.h"
#include "quality_metrics.h"
#include "test_meshes.h"

namespace FL = CGAL::Feature_lines;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef std::vector<std::vector<K::Point_3> > Lines;

namespace {

template <class TM, class NP = FL::parameters::Default_named_parameters>
Lines detect(const TM& m, const NP& np = FL::parameters::default_values())
{
  Lines lines;
  FL::detect_feature_lines(m, std::back_inserter(lines), np);
  return lines;
}

// Precision and recall of the default detector on a generated CAD mesh, clean or noisy, against its exact creases.
quality::Scores cad_scores(const cad_meshes::Cad_mesh& cad, double noise)
{
  Mesh m = test_meshes::to_mesh<Mesh>(cad.soup);
  const Mesh clean = m;
  if(noise > 0) quality::add_gaussian_noise(m, noise, 3);
  const quality::Protocol pr{quality::bbox_diagonal(clean)};
  const Lines lines = detect(m);
  return quality::score(lines, cad.creases, pr.tau(), pr.step()); // the solid's creases, known by construction
}

// Reads `name` from CGAL's data set (data/meshes); false where the data set is not available.
bool read_data_mesh(const std::string& name, Mesh& m)
{
  return !std::string(FEATURE_LINES_DATA_DIR).empty() &&
         CGAL::IO::read_polygon_mesh(std::string(FEATURE_LINES_DATA_DIR) + "/meshes/" + name, m);
}

// Precision and recall of `lines` against the crease chains of the clean mesh m.
quality::Scores crease_scores(const Mesh& m, const Lines& lines)
{
  const quality::Crease_truth truth = quality::crease_ground_truth(m);
  const quality::Protocol pr{quality::bbox_diagonal(m)};
  return quality::score(lines, truth.polylines, pr.tau(), pr.step());
}

double distance_to_segment(const K::Point_3& p, const K::Point_3& a, const K::Point_3& b)
{
  return std::sqrt(CGAL::squared_distance(p, K::Segment_3(a, b)));
}

} // namespace

namespace {

// A generated CAD mesh, clean or under vertex noise of 0.1 mean edge lengths.
struct Cad_case
{
  const char* name;
  cad_meshes::Cad_mesh (*solid)();
  double noise;
};

const Cad_case cad_cases[] = {{"IrregularCubeClean", [] { return cad_meshes::irregular_cube(); }, 0.},
                              {"IrregularCubeNoisy", [] { return cad_meshes::irregular_cube(); }, 0.1},
                              {"CappedCylinderClean", [] { return cad_meshes::capped_cylinder(); }, 0.},
                              {"CappedCylinderNoisy", [] { return cad_meshes::capped_cylinder(); }, 0.1}};

class CadMesh : public ::testing::TestWithParam<Cad_case> {};

} // namespace

TEST_P(CadMesh, DefaultsFindItsCreasesWithPrecisionAndRecallOf95Percent)
{
  const quality::Scores s = cad_scores(GetParam().solid(), GetParam().noise);
  EXPECT_GE(s.precision, 0.95);
  EXPECT_GE(s.recall, 0.95);
}

INSTANTIATE_TEST_SUITE_P(Detect, CadMesh, ::testing::ValuesIn(cad_cases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Detect, CleanIrregularCubeGivesEachEdgeAsAtMostTwoPolylines)
{
  const auto cube = cad_meshes::irregular_cube();
  const Mesh m = test_meshes::to_mesh<Mesh>(cube.soup);
  const Lines lines = detect(m);
  const quality::Protocol pr{quality::bbox_diagonal(m)};
  for(const auto& edge : cube.creases) { // at least 1 and at most 2 polylines lying mostly along it
    int pieces = 0;
    for(const auto& l : lines) {
      std::size_t near = 0;
      for(const auto& p : l) near += distance_to_segment(p, edge.front(), edge.back()) < pr.tau();
      pieces += 2 * near > l.size();
    }
    EXPECT_GE(pieces, 1);
    EXPECT_LE(pieces, 2);
  }
}

// A clean coarse mesh (refined internally) has its lines on its own sharp edges: every point is an
// input vertex and every segment an input edge of dihedral angle >= 30°; noisy, or with
// sharp_edge_angle(0), the lines are traced on the refined mesh.
TEST(Detect, CleanCoarseMeshGivesLinesOnItsSharpEdges)
{
  const auto cube = cad_meshes::irregular_cube(6);
  const Mesh m = test_meshes::to_mesh<Mesh>(cube.soup);
  std::map<K::Point_3, Mesh::Vertex_index> vertex_at;
  for(auto v : m.vertices()) vertex_at[m.point(v)] = v;
  auto dihedral_degrees = [&](Mesh::Vertex_index a, Mesh::Vertex_index b) {
    const auto h = m.halfedge(a, b);
    if(h == Mesh::null_halfedge() || m.is_border(m.edge(h))) return -1.;
    const K::Vector_3 n0 = CGAL::Polygon_mesh_processing::compute_face_normal(m.face(h), m);
    const K::Vector_3 n1 = CGAL::Polygon_mesh_processing::compute_face_normal(m.face(m.opposite(h)), m);
    return std::acos(std::clamp(n0 * n1, -1., 1.)) * 180. / CGAL_PI;
  };
  auto on_sharp_edges = [&](const Lines& lines) {
    for(const auto& l : lines)
      for(std::size_t k = 0; k < l.size(); ++k) {
        const auto a = vertex_at.find(l[k]);
        if(a == vertex_at.end()) return false;
        if(k > 0 && dihedral_degrees(vertex_at.at(l[k - 1]), a->second) < 30.) return false;
      }
    return !lines.empty();
  };
  const Lines lines = detect(m);
  EXPECT_TRUE(on_sharp_edges(lines));
  const quality::Scores s = cad_scores(cube, 0.);
  EXPECT_EQ(s.precision, 1.);
  EXPECT_GE(s.recall, 0.95);
  EXPECT_FALSE(on_sharp_edges(detect(m, FL::parameters::sharp_edge_angle(0.))));
  Mesh noisy = m;
  quality::add_gaussian_noise(noisy, 0.1, 3);
  vertex_at.clear();
  for(auto v : noisy.vertices()) vertex_at[noisy.point(v)] = v;
  EXPECT_FALSE(on_sharp_edges(detect(noisy)));
}

// The lines of a clean coarse mesh do not read z: the canyon is solved only when an output map asks for it,
// and the lines are the same either way.
TEST(Detect, CleanCoarseMeshSkipsTheCanyonSolveUnlessAnOutputMapAsks)
{
  const Mesh m = test_meshes::to_mesh<Mesh>(cad_meshes::irregular_cube(6).soup);
  std::size_t steps = 0;
  auto count = [&steps](std::size_t, double) { ++steps; return true; };
  const Lines lines = detect(m, FL::parameters::visitor(count));
  EXPECT_EQ(steps, 0u);
  EXPECT_EQ(lines.size(), 12u);
  Mesh with_z = m;
  auto z = with_z.add_property_map<Mesh::Vertex_index, double>("v:z", -1.).first;
  EXPECT_EQ(detect(with_z, FL::parameters::visitor(count).vertex_canyon_map(z)), lines);
  EXPECT_EQ(steps, std::size_t(FL::internal::default_number_of_iterations));
  for(auto v : with_z.vertices()) {
    EXPECT_GE(z[v], 0.);
    EXPECT_LE(z[v], 1. + 1e-9);
  }
}

TEST(Detect, EdgeFoldIsTheLargerFaceHeightTimesTheSineOfTheAngle)
{
  // Edge (0,0,0)-(1,0,0) between a face of height hc in the plane z = 0 and one of height hd turned by θ.
  auto fold_of = [](double hc, double hd, double theta) {
    test_meshes::Soup s;
    s.points = {{0., 0., 0.}, {1., 0., 0.}, {0.3, hc, 0.}, {0.6, -hd * std::cos(theta), hd * std::sin(theta)}};
    s.triangles = {{0, 1, 2}, {1, 0, 3}};
    const Mesh m = test_meshes::to_mesh<Mesh>(s);
    const FL::internal::Discrete_geometry<Mesh> g(m, get(CGAL::vertex_point, m));
    auto at = [&](unsigned v) { return g.index(Mesh::Vertex_index(v)); }; // g orders the vertices its own way
    EXPECT_EQ(FL::internal::edge_fold(g, at(0), at(2)), 0.); // a border edge
    EXPECT_DOUBLE_EQ(FL::internal::Mesh_statistics<decltype(g)>(g).median_edge_fold(),
                     FL::internal::edge_fold(g, at(0), at(1))); // the one interior edge
    return FL::internal::edge_fold(g, at(0), at(1));
  };
  EXPECT_NEAR(fold_of(1., 0.3, CGAL_PI / 3), std::sin(CGAL_PI / 3), 1e-12);
  EXPECT_NEAR(fold_of(0.3, 1., CGAL_PI / 3), std::sin(CGAL_PI / 3), 1e-12);
  EXPECT_NEAR(fold_of(0.5, 0.5, CGAL_PI / 2), 0.5, 1e-12);
  EXPECT_NEAR(fold_of(1., 1., 0.), 0., 1e-12);
  // Two slivers of height 0.01 at 60°: an angle a crease could have, but a fold of less than 0.01.
  EXPECT_LT(fold_of(0.01, 0.01, CGAL_PI / 3), 0.01);
}

// On a coarse CAD mesh under noise, the normals of its thin triangles flip (median dihedral angle
// above 30°): the lines are the input edges of large fold, well ahead of detect_sharp_edges at every angle.
TEST(Detect, NoisyCoarseMeshGivesLinesOnInputEdgesOfLargeFold)
{
  Mesh clean;
  if(!read_data_mesh("joint.off", clean)) GTEST_SKIP() << "CGAL's data set (libcgal-demo) is not available";
  Mesh noisy = clean;
  quality::add_gaussian_noise(noisy, 0.2, 1);
  {
    const FL::internal::Discrete_geometry<Mesh> g(noisy, get(CGAL::vertex_point, noisy));
    ASSERT_EQ(FL::internal::analyze_input(FL::internal::Mesh_statistics<decltype(g)>(g), {}).regime,
              FL::internal::Regime::NOISY_COARSE_THIN);
  }
  const quality::Crease_truth truth = quality::crease_ground_truth(clean);
  const quality::Polylines t = quality::carry_polylines(truth.chains, noisy);
  const quality::Protocol pr{quality::bbox_diagonal(clean)};
  const Lines lines = detect(noisy);
  std::set<K::Point_3> vertex_points(noisy.points().begin(), noisy.points().end());
  for(const auto& l : lines)
    for(const auto& p : l) ASSERT_TRUE(vertex_points.count(p)) << "not on an input edge";
  const double f1 = quality::score(lines, t, pr.tau(), pr.step()).f1;
  double best_sharp_edges = 0.;
  for(double angle : {20., 30., 45., 60.})
    best_sharp_edges = (std::max)(best_sharp_edges, quality::score(quality::sharp_edge_polylines(noisy, angle), t, pr.tau(), pr.step()).f1);
  EXPECT_GE(f1, 0.6);
  EXPECT_GE(f1, best_sharp_edges + 0.1) << "detect_sharp_edges at its best angle: " << best_sharp_edges;
  // Valley lines on the refined mesh (sharp_edge_angle 0: no lines on input edges) score far lower.
  EXPECT_LT(quality::score(detect(noisy, FL::parameters::sharp_edge_angle(0.)), t, pr.tau(), pr.step()).f1, f1 - 0.1);
  // T(C) does not filter lines on input edges, noisy or clean.
  EXPECT_EQ(detect(noisy, FL::parameters::saliency_threshold(50.)), lines);
  EXPECT_EQ(detect(clean, FL::parameters::saliency_threshold(50.)), detect(clean));
}

// A plain cube and a tetrahedron: most of their edges are creases, so their median dihedral angle (90°,
// 70.5°) looks like noise and their median fold is that of the creases; the creases are still found.
TEST(Detect, PlainPolyhedraGiveEverySharpEdge)
{
  auto check = [](Mesh m, std::size_t sharp_edges, double total) {
    CGAL::Polygon_mesh_processing::triangulate_faces(m);
    const Lines lines = detect(m);
    EXPECT_EQ(lines.size(), sharp_edges);
    double length = 0.;
    for(const auto& l : lines) {
      ASSERT_EQ(l.size(), 2u); // one edge from corner to corner
      length += std::sqrt(CGAL::squared_distance(l[0], l[1]));
    }
    EXPECT_NEAR(length, total, 1e-9);
  };
  typedef K::Point_3 P;
  Mesh cube, tetrahedron;
  CGAL::make_hexahedron(P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0), P(0, 1, 1), P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), cube);
  check(cube, 12, 12.);
  CGAL::make_tetrahedron(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0, 0, 1), tetrahedron);
  check(tetrahedron, 6, 3. + 3. * std::sqrt(2.));
  // Every edge of a regular icosahedron is a crease of 41.8°, folding by 0.58 edge lengths only.
  Mesh icosahedron;
  CGAL::make_icosahedron(icosahedron, P(0, 0, 0), 1.);
  double all_edges = 0.;
  for(auto e : icosahedron.edges()) all_edges += std::sqrt(CGAL::squared_distance(
      icosahedron.point(icosahedron.vertex(e, 0)), icosahedron.point(icosahedron.vertex(e, 1))));
  check(icosahedron, 30, all_edges);
}

// A noisy coarse mesh of well-shaped triangles: noise turns their normals by about σ over their heights,
// so the dihedral angle still tells the creases and the fold test (for thin triangles) is not applied.
TEST(Detect, NoisyWellShapedCoarseMeshKeepsItsSharpEdgesByAngle)
{
  typedef K::Point_3 P;
  Mesh icosahedron, cube;
  CGAL::make_icosahedron(icosahedron, P(0, 0, 0), 1.);
  CGAL::make_hexahedron(P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0), P(0, 1, 1), P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), cube);
  CGAL::Polygon_mesh_processing::triangulate_faces(cube);
  {
    const FL::internal::Discrete_geometry<Mesh> g(icosahedron, get(CGAL::vertex_point, icosahedron));
    EXPECT_NEAR(FL::internal::Mesh_statistics<decltype(g)>(g).first_quartile_face_quality(), 1., 1e-12); // equilateral
    const FL::internal::Discrete_geometry<Mesh> c(cube, get(CGAL::vertex_point, cube));
    EXPECT_NEAR(FL::internal::Mesh_statistics<decltype(c)>(c).first_quartile_face_quality(), std::sqrt(3.) / 2., 1e-12); // right isosceles
  }
  const quality::Vertex_chains truth = quality::sharp_edge_chains(icosahedron, 30.);
  ASSERT_EQ(truth.size(), 30u);
  Mesh noisy = icosahedron;
  quality::add_gaussian_noise(noisy, 0.05, 1); // two of the 30 edges fall below 30°: not clean
  const FL::internal::Discrete_geometry<Mesh> g(noisy, get(CGAL::vertex_point, noisy));
  const FL::internal::Input_analysis a = FL::internal::analyze_input(FL::internal::Mesh_statistics<decltype(g)>(g), {});
  EXPECT_EQ(a.regime, FL::internal::Regime::NOISY_COARSE); // well shaped: no fold test
  EXPECT_EQ(a.min_fold, 0.);
  const quality::Protocol pr{quality::bbox_diagonal(icosahedron)};
  const quality::Scores s = quality::score(detect(noisy), quality::carry_polylines(truth, noisy), pr.tau(), pr.step());
  EXPECT_GE(s.f1, 0.9) << "P " << s.precision << " R " << s.recall;
}

// On clean input the crease angle is the gap of the histogram of dihedral angles; noisy angles and a
// regular polyhedron's tell apart from clean ones by their flat and moderately bent edges.
TEST(Detect, CleanInputAndItsCreaseAngleFromTheAngleHistogram)
{
  namespace I = FL::internal;
  std::vector<double> angles(600, 0.2); // flat parts
  for(int k = 0; k < 100; ++k) angles.push_back(12. + 0.1 * k); // a fillet's edges: 12-22°
  for(int k = 0; k < 60; ++k) angles.push_back(80. + 0.2 * k);  // creases: 80-92°
  angles.push_back(50.);                                        // one stray angle inside the gap
  EXPECT_NEAR(I::histogram_gap_angle(angles, 30.), 22. + 0.1 * (80. - 22.), 1e-9);
  EXPECT_TRUE(I::looks_clean(angles, 0.2));
  std::vector<double> spread; // no gap of 5 empty degrees: the fallback
  for(int k = 0; k < 1700; ++k) spread.push_back(10. + 0.1 * k);
  EXPECT_EQ(I::histogram_gap_angle(spread, 30.), 30.);
  // Noisy: few flat edges, many at 5-30°, a median of 40° (not clean); an icosahedron's 41.8° (clean).
  std::vector<double> noisy;
  for(int k = 0; k < 100; ++k) noisy.push_back(0.8 * k);
  EXPECT_FALSE(I::looks_clean(noisy, 40.));
  EXPECT_TRUE(I::looks_clean(std::vector<double>(30, 41.8), 41.8));
}

// A block whose vertical edges are filleted, each fillet tessellated by strips turning by 15° and 30°: its
// creases are the cap outlines (90°). The automatic angle (the gap of the angle histogram) takes them and
// leaves the fillets; a fixed 20° takes the fillets too. Truth: the solid's creases, known by construction.
TEST(Detect, CleanFilletedBlockKeepsItsCreasesAndNotItsFillets)
{
  const cad_meshes::Cad_mesh block = cad_meshes::filleted_block();
  const Mesh m = test_meshes::to_mesh<Mesh>(block.soup);
  const quality::Protocol pr{quality::bbox_diagonal(m)};
  auto scores = [&](const Lines& lines) { return quality::score(lines, block.creases, pr.tau(), pr.step()); };
  const quality::Scores s = scores(detect(m));
  EXPECT_GE(s.f1, 0.98) << "P " << s.precision << " R " << s.recall;
  const quality::Scores fixed = scores(detect(m, FL::parameters::sharp_edge_angle(20.)));
  EXPECT_LT(fixed.precision, 0.6);
  EXPECT_GE(fixed.recall, 0.98);
  EXPECT_EQ(detect(m, FL::parameters::sharp_edge_angle(-1.)), detect(m)); // negative: automatic, the default
}

// How much of the line x = 1/2 (y in [0, 1]) the lines cover within `tol`, and how many of their points lie
// elsewhere within `band` of it.
std::pair<double, std::size_t> middle_line_cover(const Lines& lines, double tol, double band)
{
  std::set<int> covered; // y in hundredths
  std::size_t beside = 0;
  for(const auto& l : lines)
    for(const auto& p : l) {
      const double d = std::abs(p.x() - 0.5);
      if(d < tol) covered.insert(int(std::floor(p.y() * 100.)));
      else beside += d < band;
    }
  return {double(covered.size()) / 100., beside};
}

TEST(Detect, LowAngleCreaseUnderMildNoiseIsFoundAndARoundedEdgeIsNot)
{
  // Fine grids (traced without refinement) under vertex noise of 0.1 grid steps: an 18° crease along x = 1/2,
  // whose valley of z is too shallow for the ROI threshold ϵ alone, and a 60° bend rounded over a band 0.2 wide.
  const double half_width = 0.1;
  auto crease = [](double x) { return test_meshes::crease_height(x, 18.); };
  auto rounded = [&](double x) { return test_meshes::rounded_bend_height(x, 60., half_width); };
  const Mesh a = test_meshes::to_mesh<Mesh>(test_meshes::profiled_grid(100, 0.25, crease, 0.1));
  const Mesh b = test_meshes::to_mesh<Mesh>(test_meshes::profiled_grid(100, 0.25, rounded, 0.1));
  const double tol = 0.02;
  const Lines lines = detect(a);
  EXPECT_EQ(detect(a, FL::parameters::roi_threshold(-1.)), lines); // negative: automatic, the default
  const auto found = middle_line_cover(lines, tol, 0.3);
  EXPECT_GE(found.first, 0.6);
  EXPECT_LE(found.second, 10u);
  const auto with_fixed_roi = middle_line_cover(detect(a, FL::parameters::roi_threshold(0.15)), tol, 0.3);
  EXPECT_LE(with_fixed_roi.first, 0.2); // the user's threshold is not raised, and ϵ alone misses the crease
  const auto on_bend = middle_line_cover(detect(b), half_width, half_width);
  EXPECT_EQ(on_bend.first, 0.);
}

#ifdef CGAL_LINKED_WITH_TBB
// The contrast filter's discs, its chains and the routes on input edges run in parallel.
TEST(Detect, NoisyRefinedInputGivesTheSameLinesWithOneAndTwoThreads)
{
  Mesh m = test_meshes::to_mesh<Mesh>(cad_meshes::irregular_cube().soup);
  quality::add_gaussian_noise(m, 0.2, 1);
  const FL::internal::Discrete_geometry<Mesh> g(m, get(CGAL::vertex_point, m));
  const FL::internal::Mesh_statistics<decltype(g)> statistics(g);
  const FL::internal::Input_analysis a = FL::internal::analyze_input(statistics, {});
  ASSERT_EQ(a.regime, FL::internal::Regime::REFINED); // lines routed onto input edges
  ASSERT_GE(statistics.median_dihedral_angle_radians() * 180. / CGAL_PI,
            FL::internal::Valley_tuning::contrast_noise_floor_degrees); // the contrast filter is on
  auto run = [&](int threads) {
    Lines lines;
    tbb::task_arena(threads).execute([&] { lines = detect(m); });
    return lines;
  };
  const Lines one = run(1);
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(one, run(2)); // bit for bit
}
#endif

TEST(Detect, FandiskF1WithDefaults)
{
  Mesh m;
  if(!read_data_mesh("fandisk.off", m)) GTEST_SKIP() << "CGAL's data set (libcgal-demo) is not available";
  const quality::Scores s = crease_scores(m, detect(m));
  EXPECT_GE(s.f1, 0.9) << "P " << s.precision << " R " << s.recall;
}

TEST(Detect, PaintedCapLightnessGivesTheCapBoundary)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(5));
  auto colors = m.add_property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
  for(auto v : m.vertices())
    colors[v] = m.point(v).z() > 0.5 ? CGAL::IO::Color(200, 30, 30) : CGAL::IO::Color(240, 240, 240);
  const Lines lines = detect(m, FL::parameters::measure(FL::Measure::LIGHTNESS).vertex_color_map(colors));
  ASSERT_FALSE(lines.empty());
  const double h = FL::internal::Discrete_geometry<Mesh>(m, get(CGAL::vertex_point, m)).mean_edge_length;
  double covered = 0.;
  for(const auto& l : lines)
    for(std::size_t i = 0; i < l.size(); ++i) {
      const double r = std::sqrt(CGAL::square(l[i].x()) + CGAL::square(l[i].y()));
      EXPECT_NEAR(l[i].z(), 0.5, 1.5 * h); // on the circle z = 0.5 of the unit sphere
      EXPECT_NEAR(r, std::sqrt(0.75), 1.5 * h);
      if(i > 0) covered += std::sqrt(CGAL::squared_distance(l[i - 1], l[i]));
    }
  EXPECT_GT(covered, 0.9 * 2 * CGAL_PI * std::sqrt(0.75));
}

// Distance of p to the contour generator of the unit sphere for a camera at (0, 0, d): the circle z = 1/d.
double distance_to_sphere_contour(const K::Point_3& p, double d)
{
  const double r = std::sqrt(1. - 1. / (d * d));
  return std::hypot(std::hypot(p.x(), p.y()) - r, p.z() - 1. / d);
}

double view_alignment(const K::Point_3& p, const K::Point_3& camera)
{
  return (p - CGAL::ORIGIN) * (camera - p) / std::sqrt(CGAL::squared_distance(p, camera));
}

TEST(Detect, ContourOfASphereForACamera)
{
  const double d = 4.; // camera on the z axis: the contour generator is the circle z = 1/d
  const double circumference = 2 * CGAL_PI * std::sqrt(1. - 1. / (d * d));
  for(int level : {3, 5}) {
    Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(level));
    const double h = FL::internal::Discrete_geometry<Mesh>(m, get(CGAL::vertex_point, m)).mean_edge_length;
    const Lines lines = detect(m, FL::parameters::measure(FL::Measure::CONTOUR).camera_position(K::Point_3(0, 0, d)));
    ASSERT_FALSE(lines.empty()) << "level " << level;
    for(const auto& l : lines)
      for(const auto& p : l) EXPECT_LT(distance_to_sphere_contour(p, d), 0.5 * h) << "level " << level << ": " << p;
    // The whole circle, once (a line zigzagging across the faces is a little longer).
    EXPECT_GT(quality::total_length(lines), 0.97 * circumference) << "level " << level;
    EXPECT_LT(quality::total_length(lines), 1.15 * circumference) << "level " << level;
  }
}

TEST(Detect, ContourUnderVertexNoise)
{
  const double d = 4.;
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(4));
  const double h = FL::internal::Discrete_geometry<Mesh>(m, get(CGAL::vertex_point, m)).mean_edge_length;
  quality::add_gaussian_noise(m, 0.2, 3);
  const Lines lines = detect(m, FL::parameters::measure(FL::Measure::CONTOUR).camera_position(K::Point_3(0, 0, d)));
  std::size_t near = 0, all = 0;
  for(const auto& l : lines)
    for(const auto& p : l) {
      ++all;
      if(distance_to_sphere_contour(p, d) < h) ++near;
    }
  ASSERT_GT(all, 0u);
  EXPECT_GT(double(near), 0.9 * double(all));
  EXPECT_LE(lines.size(), 3u);
}

TEST(Detect, ContourBandLinesAreTheBordersOfTheGrazingBand)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(5));
  const K::Point_3 camera(0, 0, 4.);
  const double delta = 0.3;
  const Lines lines = detect(m, FL::parameters::measure(FL::Measure::CONTOUR_BAND).camera_position(camera)
                                    .contour_threshold(delta));
  ASSERT_GE(lines.size(), 2u);
  // (5.1) flags the band |n·v̂| < δ: its jumps, so its lines, are the curves |n·v̂| = δ, not the contour.
  bool front = false, back = false;
  for(const auto& l : lines)
    for(const auto& p : l) {
      const double a = view_alignment(p, camera);
      EXPECT_NEAR(std::abs(a), delta, 0.05) << p;
      (a > 0 ? front : back) = true;
    }
  EXPECT_TRUE(front && back);
}

TEST(Detect, SaliencyFilterIsMonotone)
{
  Mesh m = test_meshes::to_mesh<Mesh>(cad_meshes::irregular_cube().soup);
  quality::add_gaussian_noise(m, 0.2, 5);
  std::size_t previous = std::numeric_limits<std::size_t>::max();
  double previous_length = std::numeric_limits<double>::max();
  for(double t : {0., 5., 20., 80.}) {
    const Lines lines = detect(m, FL::parameters::saliency_threshold(t));
    const double length = quality::total_length(lines);
    EXPECT_LE(length, previous_length + 1e-9) << "T(C) " << t;
    previous_length = length;
    previous = lines.size();
  }
  (void)previous;
}

TEST(Detect, NoDuplicateSegmentsAndJunctionsAreSharedEndpoints)
{
  Mesh m = test_meshes::to_mesh<Mesh>(cad_meshes::irregular_cube().soup);
  const Lines lines = detect(m);
  std::set<std::pair<K::Point_3, K::Point_3> > segments;
  std::map<K::Point_3, int> endpoint_count;
  for(const auto& l : lines) {
    ASSERT_GE(l.size(), 2u);
    for(std::size_t i = 1; i < l.size(); ++i) {
      EXPECT_NE(l[i - 1], l[i]);
      const auto key = std::minmax(l[i - 1], l[i]);
      EXPECT_TRUE(segments.insert(key).second) << "duplicate segment";
    }
    if(l.front() != l.back()) { ++endpoint_count[l.front()]; ++endpoint_count[l.back()]; }
  }
  // The cube's 8 corners are junctions of three edges: points where >= 3 polylines end.
  int junctions = 0;
  for(const auto& [p, count] : endpoint_count) junctions += count >= 3;
  EXPECT_GE(junctions, 6);
}

TEST(Detect, SurfaceMeshAndPolyhedronGiveTheSameLines)
{
  const auto soup = cad_meshes::irregular_cube(14).soup;
  const Lines a = detect(test_meshes::to_mesh<Mesh>(soup));
  const Lines b = detect(test_meshes::to_mesh<Polyhedron>(soup));
  ASSERT_EQ(a.size(), b.size());
  for(std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size());
    for(std::size_t j = 0; j < a[i].size(); ++j) EXPECT_LT(std::sqrt(CGAL::squared_distance(a[i][j], b[i][j])), 1e-9);
  }
}

TEST(Detect, OutputMapsAndUserMeasure)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(4));
  auto u0 = m.add_property_map<Mesh::Vertex_index, double>("v:u0").first;
  auto u = m.add_property_map<Mesh::Vertex_index, double>("v:u", -1.).first;
  auto z = m.add_property_map<Mesh::Vertex_index, double>("v:z", -1.).first;
  for(auto v : m.vertices()) u0[v] = m.point(v).x() > 0.2 ? 1. : 0.;
  const Lines lines = detect(m, FL::parameters::vertex_measure_map(u0).measure_scale(14.).vertex_canyon_map(z).vertex_smoothed_map(u));
  EXPECT_FALSE(lines.empty());
  for(auto v : m.vertices()) {
    EXPECT_GE(z[v], 0.);
    EXPECT_LE(z[v], 1. + 1e-9);
    EXPECT_NEAR(u[v], u0[v], 0.5); // u in the units of u0
  }
  for(const auto& l : lines)
    for(const auto& p : l) EXPECT_NEAR(p.x(), 0.2, 0.1);
}

TEST(Detect, EmptyQuadAndBadParameters)
{
  Mesh empty;
  EXPECT_TRUE(detect(empty).empty());
  Mesh quad;
  auto v0 = quad.add_vertex(K::Point_3(0, 0, 0)), v1 = quad.add_vertex(K::Point_3(1, 0, 0));
  auto v2 = quad.add_vertex(K::Point_3(1, 1, 0)), v3 = quad.add_vertex(K::Point_3(0, 1, 0));
  quad.add_face(v0, v1, v2, v3);
  EXPECT_THROW(detect(quad), std::invalid_argument);
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(2));
  EXPECT_THROW(detect(m, FL::parameters::beta(-1.)), std::invalid_argument);
  EXPECT_THROW(detect(m, FL::parameters::roi_threshold(std::nan(""))), std::invalid_argument);
  EXPECT_THROW(detect(m, FL::parameters::refinement(-0.5)), std::invalid_argument);
  EXPECT_THROW(detect(m, FL::parameters::sharp_edge_angle(std::nan(""))), std::invalid_argument);
  EXPECT_THROW(detect(m, FL::parameters::sharp_edge_angle(200.)), std::invalid_argument);
  EXPECT_THROW(detect(m, FL::parameters::measure(FL::Measure::CONTOUR)), std::invalid_argument); // no camera
  EXPECT_THROW(detect(m, FL::parameters::measure(FL::Measure::LIGHTNESS)), std::invalid_argument); // no colours
}

#ifdef FEATURE_LINES_TOOL
TEST(Tool, RoundTripsItsOutputAndFailsCleanly)
{
  Mesh m = test_meshes::to_mesh<Mesh>(cad_meshes::irregular_cube(10).soup);
  const std::string dir = testing::TempDir();
  ASSERT_TRUE(CGAL::IO::write_polygon_mesh(dir + "fl_cube.off", m, CGAL::parameters::stream_precision(17)));
  const std::string out = dir + "fl_cube.polylines.txt";
  std::remove(out.c_str());
  const std::string tool = FEATURE_LINES_TOOL;
  ASSERT_EQ(std::system((tool + " " + dir + "fl_cube.off -o " + out + " --quiet").c_str()), 0);
  std::vector<std::vector<K::Point_3> > read;
  ASSERT_TRUE(FL::IO::read_polylines(out, read));
  Mesh reloaded;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(dir + "fl_cube.off", reloaded));
  const Lines direct = detect(reloaded);
  ASSERT_EQ(read.size(), direct.size());
  for(std::size_t i = 0; i < read.size(); ++i) EXPECT_EQ(read[i], direct[i]);
  // The two filters' options reach the pipeline (the clean coarse cube: lines traced on the refined mesh).
  ASSERT_EQ(std::system((tool + " " + dir + "fl_cube.off -o " + out + " --sharp-edge-angle 0 --contrast 0 --quiet").c_str()), 0);
  ASSERT_TRUE(FL::IO::read_polylines(out, read));
  EXPECT_EQ(read, detect(reloaded, FL::parameters::sharp_edge_angle(0.).contrast_threshold(0.)));
  EXPECT_NE(read, direct);
  // Bad inputs: non-zero exit status and no output file.
  const std::string bad_out = dir + "fl_bad.polylines.txt";
  std::remove(bad_out.c_str());
  EXPECT_NE(std::system((tool + " " + dir + "does_not_exist.off -o " + bad_out + " --quiet 2>/dev/null").c_str()), 0);
  EXPECT_NE(std::system((tool + " " + dir + "fl_cube.off --beta nope -o " + bad_out + " 2>/dev/null").c_str()), 0);
  EXPECT_NE(std::system((tool + " " + dir + "fl_cube.off --alpha -1 -o " + bad_out + " --quiet 2>/dev/null").c_str()), 0);
  EXPECT_NE(std::system((tool + " " + dir + "fl_cube.off --sharp-edge-angle 200 -o " + bad_out + " --quiet 2>/dev/null").c_str()), 0);
  EXPECT_NE(std::system((tool + " " + dir + "fl_cube.off --measure contourz -o " + bad_out + " 2>/dev/null").c_str()), 0);
  for(const std::string measure : {"contour", "contour-band"}) {
    const std::string view_out = dir + "fl_cube_" + measure + ".polylines.txt";
    EXPECT_EQ(std::system((tool + " " + dir + "fl_cube.off --measure " + measure + " --camera 5,4,3 -o " + view_out + " --quiet").c_str()), 0);
    std::vector<std::vector<K::Point_3> > view_lines;
    EXPECT_TRUE(FL::IO::read_polylines(view_out, view_lines)) << measure;
  }
  std::ifstream probe(bad_out);
  EXPECT_FALSE(probe.good());
}

TEST(Tool, DrawsTheVisibleLinesAsSvgAndFailsCleanlyOnABadSvgPath)
{
  Mesh m = test_meshes::to_mesh<Mesh>(cad_meshes::irregular_cube(10).soup);
  const std::string dir = testing::TempDir();
  ASSERT_TRUE(CGAL::IO::write_polygon_mesh(dir + "fl_svg_cube.off", m, CGAL::parameters::stream_precision(17)));
  const std::string tool = FEATURE_LINES_TOOL, out = dir + "fl_svg_cube.polylines.txt", svg = dir + "fl_svg_cube.svg";
  std::remove(svg.c_str());
  ASSERT_EQ(std::system((tool + " " + dir + "fl_svg_cube.off -o " + out + " --svg " + svg + " --quiet").c_str()), 0);
  std::ifstream is(svg);
  const std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  Lines lines;
  ASSERT_TRUE(FL::IO::read_polylines(out, lines));
  // Seen from a corner, a cube hides 3 of its 12 edges: some lines are drawn, fewer pieces than lines
  // would mean the hidden ones were culled (the crease lines are split at the 8 corners).
  std::size_t pieces = 0;
  for(std::size_t at = text.find("<path data-line="); at != std::string::npos; at = text.find("<path data-line=", at + 1)) ++pieces;
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  EXPECT_GE(pieces, 6u);
  EXPECT_LT(pieces, lines.size());
  // A folder that does not exist: non-zero exit, and neither output is written.
  const std::string bad_out = dir + "fl_svg_bad.polylines.txt";
  std::remove(bad_out.c_str());
  EXPECT_NE(std::system((tool + " " + dir + "fl_svg_cube.off -o " + bad_out + " --svg " + dir +
                         "no_such_dir/x.svg --quiet 2>/dev/null").c_str()), 0);
  EXPECT_FALSE(std::ifstream(bad_out).good());
  EXPECT_NE(std::system((tool + " " + dir + "fl_svg_cube.off -o " + bad_out + " --svg " + svg +
                         " --svg-style nope --quiet 2>/dev/null").c_str()), 0);
}

TEST(Tool, WritesTheLinesInTheFormatOfTheOutputExtension)
{
  Mesh m = test_meshes::to_mesh<Mesh>(cad_meshes::irregular_cube(10).soup);
  const std::string dir = testing::TempDir(), tool = FEATURE_LINES_TOOL, in = dir + "fl_formats_cube.off";
  ASSERT_TRUE(CGAL::IO::write_polygon_mesh(in, m, CGAL::parameters::stream_precision(17)));
  ASSERT_EQ(std::system((tool + " " + in + " -o " + dir + "fl_formats.polylines.txt --quiet").c_str()), 0);
  Lines reference;
  ASSERT_TRUE(FL::IO::read_polylines(dir + "fl_formats.polylines.txt", reference));
  ASSERT_GE(reference.size(), 12u); // the cube's creases, split at corners
  for(const std::string ext : {".obj", ".ply", ".vtk", ".OBJ"}) {
    const std::string out = dir + "fl_formats" + ext;
    std::remove(out.c_str());
    ASSERT_EQ(std::system((tool + " " + in + " -o " + out + " --quiet").c_str()), 0) << ext;
    Lines read;
    ASSERT_TRUE(FL::IO::read_lines(out, read)) << ext;
    EXPECT_EQ(read, reference) << ext; // the same points, closed lines closed
  }
  // An unknown extension is a usage error before any work, and nothing is written.
  const std::string bad = dir + "fl_formats.stl";
  std::remove(bad.c_str());
  EXPECT_EQ(WEXITSTATUS(std::system((tool + " " + in + " -o " + bad + " --quiet 2>/dev/null").c_str())), 2);
  EXPECT_FALSE(std::ifstream(bad).good());
  EXPECT_EQ(WEXITSTATUS(std::system((tool + " " + in + " --canyon-out " + dir + "z.off --quiet 2>/dev/null").c_str())), 2);
}

#endif
