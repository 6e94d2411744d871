// The input analysis (Input_analysis.h) on constructed meshes whose regime is known, and the
// transfers of the refined surface (Refined_surface.h) on functions whose values are known.
#include <CGAL/Feature_lines/internal/Ambrosio_tortorelli.h>
#include <CGAL/Feature_lines/internal/Input_analysis.h>
#include <CGAL/Feature_lines/internal/Refined_surface.h>
#include <CGAL/Feature_lines/internal/input_edge_lines.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "quality_metrics.h"
#include "test_meshes.h"

namespace FL = CGAL::Feature_lines;
namespace I = FL::internal;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef I::Discrete_geometry<Mesh> Geometry;

namespace {

I::Input_analysis analyze(const Mesh& m, const I::Analysis_request& request = {})
{
  const Geometry g(m, get(CGAL::vertex_point, m));
  return I::analyze_input(I::Mesh_statistics<Geometry>(g), request);
}

Mesh cube()
{
  typedef K::Point_3 P;
  Mesh m;
  CGAL::make_hexahedron(P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0), P(0, 1, 1), P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), m);
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  return m;
}

Mesh noisy(Mesh m, double sigma, unsigned seed = 1)
{
  quality::add_gaussian_noise(m, sigma, seed);
  return m;
}

// A closed prism of n sides and height h whose sides are single quads split in two: the long thin
// triangles of a CAD tessellation (STL export of a cylinder).
Mesh thin_prism(std::size_t n, double h)
{
  test_meshes::Soup s;
  for(std::size_t k = 0; k < 2; ++k)
    for(std::size_t i = 0; i < n; ++i) {
      const double u = 2 * M_PI * double(i) / double(n);
      s.points.push_back({std::cos(u), std::sin(u), h * double(k)});
    }
  s.points.push_back({0., 0., 0.});
  s.points.push_back({0., 0., h});
  const std::size_t bottom = 2 * n, top = 2 * n + 1;
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    s.triangles.push_back({i, j, n + j});
    s.triangles.push_back({i, n + j, n + i});
    s.triangles.push_back({bottom, j, i});
    s.triangles.push_back({top, n + i, n + j});
  }
  return test_meshes::to_mesh<Mesh>(s);
}

// A sheet over [0, 2] x [0, 1], a grid of squares of side 1/n split in two, flat but where it turns across
// x at grid line i by `bends[k].second` degrees (each i = `bends[k].first` in [1, 2n)).
Mesh sheet_bent_at(const std::vector<std::pair<std::size_t, double> >& bends, std::size_t n = 60)
{
  test_meshes::Soup s;
  const std::size_t nx = 2 * n, ny = n;
  const double h = 1. / double(n);
  std::vector<std::array<double, 2> > profile(1, {0., 0.}); // (x, z) at each grid line
  double heading = 0.;
  for(std::size_t i = 1; i <= nx; ++i) {
    for(const auto& b : bends)
      if(b.first + 1 == i) heading += b.second * CGAL_PI / 180.;
    profile.push_back({profile.back()[0] + h * std::cos(heading), profile.back()[1] + h * std::sin(heading)});
  }
  for(std::size_t j = 0; j <= ny; ++j)
    for(const auto& p : profile) s.points.push_back({p[0], double(j) * h, p[1]});
  auto id = [&](std::size_t i, std::size_t j) { return j * (nx + 1) + i; };
  for(std::size_t j = 0; j < ny; ++j)
    for(std::size_t i = 0; i < nx; ++i) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return test_meshes::to_mesh<Mesh>(s);
}

// The sheet above, flat up to x = 1, then turning by `turn_degrees`, split equally over `bends` grid lines
// one square apart (1: a crease along one line; more: a fillet tessellated by flat strips), then flat again.
Mesh bent_sheet(double turn_degrees, std::size_t bends, std::size_t n = 60)
{
  std::vector<std::pair<std::size_t, double> > lines;
  for(std::size_t k = 0; k < bends; ++k) lines.emplace_back(n + k, turn_degrees / double(bends));
  return sheet_bent_at(lines, n);
}

// The lines of a clean analysis on the input's edges.
std::vector<std::vector<I::Vec3> > clean_lines(const Mesh& m, const I::Analysis_request& request = {})
{
  const Geometry g(m, get(CGAL::vertex_point, m));
  const I::Input_analysis a = I::analyze_input(I::Mesh_statistics<Geometry>(g), request);
  EXPECT_EQ(a.regime, I::Regime::CLEAN_COARSE);
  return I::input_edge_lines(g, I::input_edges_without_canyon(g, a.statistics.refinement_levels), a, I::Valley_options());
}

} // namespace

TEST(InputAnalysis, FineCleanCadTessellationHasItsLinesOnItsEdges)
{
  // Fine (mean edge under 1% of the diagonal) and made of exactly coplanar triangles.
  const I::Input_analysis a = analyze(bent_sheet(15., 1));
  EXPECT_EQ(a.regime, I::Regime::CLEAN_COARSE);
  EXPECT_EQ(a.statistics.refinement_levels, 0);
  EXPECT_GT(a.statistics.flat_edge_share, 0.9);
  EXPECT_FALSE(a.reads_canyon());
  EXPECT_FALSE(a.refines());
  // A smooth fine surface has no exactly flat edges: valley lines of z, as before.
  const I::Input_analysis sphere = analyze(test_meshes::to_mesh<Mesh>(test_meshes::icosphere(5)), {0.02, -1.});
  EXPECT_EQ(sphere.regime, I::Regime::FINE);
  EXPECT_LT(sphere.statistics.flat_edge_share, 0.01);
}

TEST(InputAnalysis, LowAngleCreaseThatBendsAloneIsALine)
{
  // 15 degrees, under the crease angle of the histogram (which has no gap: no angle but 0 and 15): one
  // line, the crease.
  EXPECT_GT(analyze(bent_sheet(15., 1)).statistics.crease_angle_degrees, 15.);
  const auto lines = clean_lines(bent_sheet(15., 1));
  ASSERT_EQ(lines.size(), 1u);
  const I::Vec3 a = lines[0].front(), b = lines[0].back();
  EXPECT_NEAR(std::abs(b.y() - a.y()), 1., 1e-9);
  EXPECT_NEAR(a.x(), 1., 1e-9);
  EXPECT_NEAR(b.x(), 1., 1e-9);
  // The user's explicit angle overrides the lone creases.
  EXPECT_TRUE(clean_lines(bent_sheet(15., 1), {0.01, 20.}).empty());
  // Under lone_crease_degrees it is not a crease.
  EXPECT_TRUE(clean_lines(bent_sheet(0.8 * I::Regime_thresholds().lone_crease_degrees, 1)).empty());
}

TEST(InputAnalysis, TessellatedFilletIsNoLineEvenWhereItsStripsBendLikeACrease)
{
  // 90 degrees over 6 strips: 15 degrees per grid line, as the crease above, but each beside the next.
  EXPECT_TRUE(clean_lines(bent_sheet(90., 6)).empty());
  // The same turn in one line is a crease.
  EXPECT_EQ(clean_lines(bent_sheet(90., 1)).size(), 1u);
}

TEST(InputAnalysis, UnevenlyTessellatedFilletIsNoLineWhereItsStripsBendMoreBesideIt)
{
  // A 90-degree crease (which puts the histogram's gap above 33 degrees) and a fillet tessellated by four
  // strips that bend unequally, 16, 33, 33 and 16 degrees: its outer lines bend less than half as much as
  // the strips beside them, which are no creases, so they share the fillet's turn and none is a line.
  const Mesh fillet = sheet_bent_at({{30, 90.}, {80, 16.}, {81, 33.}, {82, 33.}, {83, 16.}});
  EXPECT_GT(analyze(fillet).statistics.crease_angle_degrees, 33.);
  const auto lines = clean_lines(fillet);
  ASSERT_EQ(lines.size(), 1u);
  for(const I::Vec3& p : lines[0]) EXPECT_NEAR(p.x(), 0.5, 1e-9); // the crease at grid line 30
  // A 16-degree crease beside the 90-degree one (a narrow chamfer) still bends alone: its neighbour is a crease.
  const Mesh chamfer = sheet_bent_at({{30, 90.}, {31, 16.}});
  EXPECT_GT(analyze(chamfer).statistics.crease_angle_degrees, 16.);
  EXPECT_EQ(clean_lines(chamfer).size(), 2u);
}

TEST(CanyonOnGradedMesh, CoarseFacesScaleTheGradientByTheirAreaRatio)
{
  // A unit-height strip of squares split in two: 40 columns of width 1/40, then 10 of width 4/40, so that
  // the coarse faces have 4 times the area of the fine ones and the mean face area is 1.6 fine faces.
  test_meshes::Soup s;
  const std::size_t rows = 40, fine = 40, coarse = 10;
  const double h = 1. / double(fine);
  std::vector<double> x(1, 0.);
  for(std::size_t i = 0; i < fine + coarse; ++i) x.push_back(x.back() + (i < fine ? h : 4. * h));
  for(std::size_t j = 0; j <= rows; ++j)
    for(double xi : x) s.points.push_back({xi, double(j) / double(rows), 0.});
  auto id = [&](std::size_t i, std::size_t j) { return j * x.size() + i; };
  for(std::size_t j = 0; j < rows; ++j)
    for(std::size_t i = 0; i + 1 < x.size(); ++i) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const Mesh m = test_meshes::to_mesh<Mesh>(s);
  const Geometry g(m, get(CGAL::vertex_point, m));
  const std::vector<double> factor = I::coarse_face_gradient_factors(g);
  ASSERT_EQ(factor.size(), g.number_of_vertices());
  const double fine_area = 0.5 * h / double(rows), mean_area = 1.6 * fine_area;
  const double coarse_factor = 4. * fine_area / (I::coarse_face_area_ratio * mean_area);
  std::size_t fine_vertices = 0, coarse_vertices = 0;
  for(std::size_t v = 0; v < g.number_of_vertices(); ++v) {
    const double px = g.input_points[v].x();
    if(px < x[fine] - 0.5 * h) { EXPECT_EQ(factor[v], 1.); ++fine_vertices; }
    // beyond the first coarse column, whose vertices have neighbours with fine faces
    if(px > x[fine] + 5. * h) { EXPECT_NEAR(factor[v], coarse_factor, 1e-9); ++coarse_vertices; }
  }
  EXPECT_GT(coarse_factor, 1.2);
  EXPECT_GT(fine_vertices, 1000u);
  EXPECT_GT(coarse_vertices, 300u);
  // Even faces: 1 everywhere.
  Mesh sphere = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(3));
  for(double f : I::coarse_face_gradient_factors(Geometry(sphere, get(CGAL::vertex_point, sphere)))) EXPECT_EQ(f, 1.);
  // One vertex moved out, as noise does: its own faces average more than the coarse area, but its
  // neighbours' rings do not, and it is not a coarse part.
  const auto moved = *vertices(sphere).begin();
  const auto p = get(CGAL::vertex_point, sphere, moved);
  put(CGAL::vertex_point, sphere, moved, CGAL::ORIGIN + 1.3 * (p - CGAL::ORIGIN));
  const Geometry stretched(sphere, get(CGAL::vertex_point, sphere));
  double total = 0.;
  for(double a : stretched.face_area) total += a;
  std::size_t i = 0; // the moved vertex, in the geometry's index order
  for(std::size_t v = 1; v < stretched.number_of_vertices(); ++v)
    if(stretched.input_points[v].norm() > stretched.input_points[i].norm()) i = v;
  ASSERT_NEAR(stretched.input_points[i].norm(), 1.3, 1e-9);
  const double own = stretched.ring_area[i] / double(stretched.vertex_faces[i].size());
  EXPECT_GT(own, I::coarse_face_area_ratio * total / double(stretched.face_area.size()));
  EXPECT_EQ(I::coarse_face_gradient_factors(stretched)[i], 1.);
}

TEST(InputAnalysis, FineMeshIsNotRefined)
{
  const Mesh sphere = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(5)); // mean edge ~1% of the diagonal
  const I::Input_analysis a = analyze(sphere, {0.02, -1.});
  EXPECT_EQ(a.regime, I::Regime::FINE);
  EXPECT_EQ(a.statistics.refinement_levels, 0);
  EXPECT_LE(a.statistics.mean_edge_fraction, 0.02);
  EXPECT_TRUE(std::isnan(a.statistics.noise_floor_radians)); // not needed, not computed
  EXPECT_EQ(a.beta_factor, 1.);
  EXPECT_EQ(a.measure_factor, 1.);
  EXPECT_TRUE(a.reads_canyon());
  // A finer target refines the same sphere; refinement 0 keeps even a coarse mesh as it is.
  const I::Input_analysis finer = analyze(sphere, {0.005, -1.});
  EXPECT_NE(finer.regime, I::Regime::FINE);
  EXPECT_GE(finer.statistics.refinement_levels, 1);
  // ... and a clean CAD tessellation has its lines on its edges, refined or not.
  const I::Input_analysis unrefined = analyze(cube(), {0., -1.});
  EXPECT_EQ(unrefined.regime, I::Regime::CLEAN_COARSE);
  EXPECT_FALSE(unrefined.refines());
}

TEST(InputAnalysis, CleanCubeIsCleanCoarseWithItsCreaseAngleInTheGap)
{
  const I::Input_analysis a = analyze(cube());
  EXPECT_EQ(a.regime, I::Regime::CLEAN_COARSE);
  EXPECT_GT(a.statistics.refinement_levels, 0);
  EXPECT_FALSE(a.reads_canyon());
  EXPECT_TRUE(a.on_input_edges());
  // Its angles are 0 (face diagonals) and 90 (creases): the crease angle lies between them.
  EXPECT_GT(a.statistics.crease_angle_degrees, 10.);
  EXPECT_LT(a.statistics.crease_angle_degrees, 90.);
  EXPECT_NEAR(a.crease_angle_radians, a.statistics.crease_angle_degrees * CGAL_PI / 180., 1e-15);
  // An explicit angle is used as it is; 0 traces valley lines on the refined mesh.
  EXPECT_EQ(analyze(cube(), {0.01, 45.}).statistics.crease_angle_degrees, 45.);
  const I::Input_analysis valleys = analyze(cube(), {0.01, 0.});
  EXPECT_EQ(valleys.regime, I::Regime::REFINED);
  EXPECT_EQ(valleys.beta_factor, I::Regime_thresholds().refined_beta_factor);
}

TEST(InputAnalysis, NoisyThinTrianglesAreNoisyCoarseWithAFoldTest)
{
  const Mesh clean = thin_prism(48, 2.);
  EXPECT_EQ(analyze(clean).regime, I::Regime::CLEAN_COARSE);
  const I::Input_analysis a = analyze(noisy(clean, 0.2));
  ASSERT_EQ(a.regime, I::Regime::NOISY_COARSE_THIN) << a;
  EXPECT_GE(a.statistics.noise_floor_radians, I::Regime_thresholds().flipped_noise_floor_degrees * CGAL_PI / 180.);
  EXPECT_LT(a.statistics.face_quality_quartile, I::Regime_thresholds().thin_face_quality);
  EXPECT_GT(a.min_fold, 0.);
  EXPECT_LE(a.min_fold, I::Regime_thresholds().edge_fold_factor * a.statistics.median_fold);
  EXPECT_TRUE(a.reads_canyon());
  EXPECT_TRUE(a.on_input_edges());
}

TEST(InputAnalysis, NoisyWellShapedCoarseMeshHasNoFoldTest)
{
  Mesh icosahedron;
  CGAL::make_icosahedron(icosahedron, K::Point_3(0, 0, 0), 1.);
  EXPECT_EQ(analyze(icosahedron).regime, I::Regime::CLEAN_COARSE); // every edge a crease of 41.8°
  const I::Input_analysis a = analyze(noisy(icosahedron, 0.2));
  ASSERT_EQ(a.regime, I::Regime::NOISY_COARSE) << a;
  EXPECT_GE(a.statistics.face_quality_quartile, I::Regime_thresholds().thin_face_quality);
  EXPECT_EQ(a.min_fold, 0.);
  // the bends spread from 0 as noise makes them: the crease angle is 1.5 noise floors, within [30°, 60°]
  const I::Regime_thresholds th;
  const double floor = a.statistics.noise_floor_radians * 180. / CGAL_PI;
  EXPECT_DOUBLE_EQ(a.statistics.crease_angle_degrees,
                   std::clamp(th.noisy_coarse_crease_floors * floor, th.default_sharp_edge_angle_degrees, th.noisy_coarse_max_crease_degrees));
  EXPECT_GT(a.statistics.crease_angle_degrees, th.default_sharp_edge_angle_degrees) << a;
  // under weak noise every edge is still a crease of about 41.8°: their median is not noise, the angle stays 30°
  const I::Input_analysis weak = analyze(noisy(icosahedron, 0.05));
  ASSERT_EQ(weak.regime, I::Regime::NOISY_COARSE) << weak;
  EXPECT_EQ(weak.statistics.crease_angle_degrees, th.default_sharp_edge_angle_degrees);
}

TEST(InputAnalysis, BendsSpreadLikeNoiseWhereSomeLieBelowHalfTheirMedian)
{
  // a tenth or more of the angles below half the median (20.5°): noise on flat edges
  EXPECT_TRUE(I::spreads_like_noise({5., 12., 20., 30., 41., 45., 50., 60., 70., 80.}, 41.));
  // the creases of a polyhedron: all near their median
  EXPECT_FALSE(I::spreads_like_noise({38., 39., 40., 41., 42., 43., 44., 45., 46., 47.}, 42.));
  EXPECT_FALSE(I::spreads_like_noise({}, 0.));
}

TEST(InputAnalysis, MildlyNoisyModeratelyCoarseSphereIsRefined)
{
  // A level-3 icosphere: mean edge ~4% of the diagonal (not coarse enough for the fold path); under
  // noise of 0.2 mean edges its dihedral angles spread over [5°, 30°) with hardly any flat edge: not clean.
  const I::Input_analysis a = analyze(noisy(test_meshes::to_mesh<Mesh>(test_meshes::icosphere(3)), 0.2));
  EXPECT_EQ(a.regime, I::Regime::REFINED) << a;
  EXPECT_LT(a.statistics.mean_edge_fraction, I::Regime_thresholds().coarse_mean_edge_fraction);
  EXPECT_FALSE(a.on_input_edges());
}

// The mean edge, bounding-box diagonal and face count that the number of subdivisions depends on.
struct Edge_scale
{
  double mean_edge_length, bbox_diagonal;
  std::size_t faces;
  std::size_t number_of_faces() const { return faces; }
};

TEST(InputAnalysis, RefinementLevelsEndAtMostAtTheTargetOrNearestItOnALogScale)
{
  const std::size_t max_faces = I::Regime_thresholds().max_refined_faces;
  // 5% of the diagonal for a target of 1%: 3 halvings end at .625%, 2 at 1.25%, the nearer (ratio 1.25 < 1.6).
  const Edge_scale five{0.05, 1., 100};
  EXPECT_EQ(I::refinement_levels(five, 0.01, max_faces), 3);
  EXPECT_EQ(I::nearer_refinement_levels(five, 0.01, 3), 2);
  // 3.5%: 2 halvings end at .875%, nearer than 1.75% (ratio 1.14 against 1.75).
  const Edge_scale three_and_a_half{0.035, 1., 100};
  EXPECT_EQ(I::refinement_levels(three_and_a_half, 0.01, max_faces), 2);
  EXPECT_EQ(I::nearer_refinement_levels(three_and_a_half, 0.01, 2), 2);
  // 1.5%: one halving, kept (at least one where the mean edge is longer than the target).
  const Edge_scale one_and_a_half{0.015, 1., 100};
  EXPECT_EQ(I::refinement_levels(one_and_a_half, 0.01, max_faces), 1);
  EXPECT_EQ(I::nearer_refinement_levels(one_and_a_half, 0.01, 1), 1);
  // Stopped by the face limit above the target: no level less.
  const Edge_scale many_faces{0.05, 1., max_faces / 20};
  EXPECT_EQ(I::refinement_levels(many_faces, 0.01, max_faces), 2);
  EXPECT_EQ(I::nearer_refinement_levels(many_faces, 0.01, 2), 2);
}

TEST(InputAnalysis, NoisierInputTakesTheNearerNumberOfRefinements)
{
  // A level-2 icosphere (mean edge ~8.6% of the diagonal: 4 halvings to at most 1% end at .54%, 3 at
  // 1.08%, the nearer).
  const Mesh sphere = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(2));
  const Geometry g(sphere, get(CGAL::vertex_point, sphere));
  const int at_most = I::refinement_levels(g, 0.01, I::Regime_thresholds().max_refined_faces);
  const int nearer = I::nearer_refinement_levels(g, 0.01, at_most);
  ASSERT_EQ(nearer, at_most - 1);
  const double gate = I::Regime_thresholds().coarser_refinement_noise_floor_degrees * CGAL_PI / 180.;
  for(double sigma : {0.05, 0.4}) {
    const I::Input_analysis a = analyze(noisy(sphere, sigma));
    ASSERT_FALSE(std::isnan(a.statistics.noise_floor_radians)) << a;
    ASSERT_NE(a.regime, I::Regime::CLEAN_COARSE) << a;
    EXPECT_EQ(a.statistics.refinement_levels, a.statistics.noise_floor_radians >= gate ? nearer : at_most) << a;
  }
  // Under the gate the ROI threshold is widened, above it not.
  EXPECT_EQ(analyze(noisy(sphere, 0.05)).roi_factor, I::Regime_thresholds().refined_mild_noise_roi_factor);
  EXPECT_EQ(analyze(noisy(sphere, 0.4)).roi_factor, 1.);
  // Both cases occur: the sphere's own angles (about 11°) under the gate, and noise of .4 mean edges above it.
  EXPECT_LT(analyze(noisy(sphere, 0.05)).statistics.noise_floor_radians, gate);
  EXPECT_GE(analyze(noisy(sphere, 0.4)).statistics.noise_floor_radians, gate);
}

// The refinement that one subdivision answers, for a mean edge `ratio` times the target.
I::Analysis_request request_for(const Mesh& m, double ratio)
{
  const Geometry g(m, get(CGAL::vertex_point, m));
  return {g.mean_edge_length / g.bbox_diagonal / ratio, -1.};
}

TEST(InputAnalysis, MildNoiseOnAUniformMeshNearTheTargetIsNotRefined)
{
  const I::Regime_thresholds th;
  const double gate = th.single_refinement_noise_floor_degrees * CGAL_PI / 180.;
  const Mesh sphere = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(4));
  const Mesh mild = noisy(sphere, 0.1), heavy = noisy(sphere, 0.8);
  // A mean edge 1.2 times the target: none is the nearer level, and the run is fine with no factors.
  const I::Input_analysis a = analyze(mild, request_for(mild, 1.2));
  ASSERT_LT(a.statistics.noise_floor_radians, gate) << a;
  EXPECT_EQ(a.statistics.refinement_levels, 0) << a;
  EXPECT_EQ(a.regime, I::Regime::FINE) << a;
  EXPECT_EQ(a.beta_factor, 1.);
  EXPECT_EQ(a.measure_factor, 1.);
  EXPECT_EQ(a.roi_factor, 1.);
  // 1.6 times the target: one subdivision is the nearer level.
  EXPECT_EQ(analyze(mild, request_for(mild, 1.6)).statistics.refinement_levels, 1);
  // Heavy noise keeps the subdivision.
  const I::Input_analysis b = analyze(heavy, request_for(heavy, 1.2));
  ASSERT_GE(b.statistics.noise_floor_radians, gate) << b;
  EXPECT_EQ(b.statistics.refinement_levels, 1) << b;
  EXPECT_EQ(b.regime, I::Regime::REFINED) << b;
  // ... with the heavy-noise β, which two subdivisions do not get.
  ASSERT_GE(b.statistics.noise_floor_radians, th.heavy_noise_floor_degrees * CGAL_PI / 180.) << b;
  EXPECT_EQ(b.beta_factor, th.heavy_noise_refined_beta_factor);
  const I::Input_analysis twice = analyze(heavy, request_for(heavy, 3.5));
  ASSERT_EQ(twice.statistics.refinement_levels, 2) << twice;
  EXPECT_EQ(twice.beta_factor, th.refined_beta_factor);
  // So does a graded mesh (a level-3 and a level-5 sphere side by side: the mean edge 1.2 times the median).
  test_meshes::Soup two = test_meshes::icosphere(3), fine = test_meshes::icosphere(5);
  const std::size_t offset = two.points.size();
  for(const auto& p : fine.points) two.points.push_back({p[0] + 3., p[1], p[2]});
  for(const auto& t : fine.triangles) two.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const Mesh graded = noisy(test_meshes::to_mesh<Mesh>(two), 0.1);
  const Geometry gg(graded, get(CGAL::vertex_point, graded));
  ASSERT_GT(gg.mean_edge_length, th.uniform_edge_ratio * I::Mesh_statistics<Geometry>(gg).median_edge_length());
  const I::Input_analysis c = analyze(graded, request_for(graded, 1.2));
  ASSERT_LT(c.statistics.noise_floor_radians, gate) << c;
  EXPECT_EQ(c.statistics.refinement_levels, 1) << c;
}

// The ROI of unrefined (FINE) input is raised where its noise floor is in [clean_noise_floor_degrees,
// fine_roi_max_noise_floor_degrees): not on clean meshes, nor under heavy noise, nor on refined input, nor
// where the floor is not measured (-1: the contrast filter is off).
TEST(InputAnalysis, RoiIsRaisedOnFineInputBetweenTheCleanAndTheHeavyNoiseFloors)
{
  const I::Regime_thresholds th;
  const double degree = CGAL_PI / 180., lo = th.clean_noise_floor_degrees, hi = th.fine_roi_max_noise_floor_degrees;
  ASSERT_LT(lo, hi);
  I::Input_analysis fine, refined;
  refined.regime = I::Regime::REFINED;
  ASSERT_EQ(fine.regime, I::Regime::FINE);
  for(double floor : {lo, 0.5 * (lo + hi), 0.999 * hi}) {
    EXPECT_EQ(I::roi_median_fraction(fine, floor * degree), th.fine_roi_median_fraction) << floor;
    EXPECT_EQ(I::roi_median_fraction(refined, floor * degree), 0.) << floor;
  }
  for(double floor : {0., 0.999 * lo, hi, 48.})
    EXPECT_EQ(I::roi_median_fraction(fine, floor * degree), 0.) << floor;
  EXPECT_EQ(I::roi_median_fraction(fine, -1.), 0.);
}

TEST(InputAnalysis, WithoutRefinementIsFineExceptCleanCoarse)
{
  const I::Input_analysis a = I::without_refinement(analyze(cube(), {0.01, 0.})); // refined valley lines
  EXPECT_EQ(a.regime, I::Regime::FINE);
  EXPECT_EQ(a.statistics.refinement_levels, 0);
  EXPECT_EQ(a.beta_factor, 1.);
  EXPECT_TRUE(a.reads_canyon());
  const I::Input_analysis clean = I::without_refinement(analyze(cube())); // its lines are its own edges
  EXPECT_EQ(clean.regime, I::Regime::CLEAN_COARSE);
  EXPECT_EQ(clean.crease_angle_radians, analyze(cube()).crease_angle_radians);
  EXPECT_EQ(clean.beta_factor, 1.); // z, if asked for, is computed on the input
  EXPECT_EQ(clean.measure_factor, 1.);
}

TEST(RefinedSurface, TransfersLinearFunctionsExactlyBothWays)
{
  const Mesh m = cube();
  const Geometry g(m, get(CGAL::vertex_point, m));
  const int levels = 2;
  const auto fine = I::refine_surface(g, levels, 0.);
  ASSERT_TRUE(fine);
  const auto& fg = fine->geometry();
  EXPECT_EQ(fg.number_of_faces(), g.number_of_faces() * 16);
  auto f = [](const I::Vec3& p) { return 1. + 2. * p.x() - 3. * p.y() + 0.5 * p.z(); };
  Eigen::MatrixXd at_input(Eigen::Index(g.number_of_vertices()), 1);
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i) at_input(Eigen::Index(i), 0) = f(g.input_points[i]);
  const Eigen::MatrixXd at_fine = fine->to_fine(at_input);
  ASSERT_EQ(std::size_t(at_fine.rows()), fg.number_of_vertices());
  for(std::size_t i = 0; i < fg.number_of_vertices(); ++i) EXPECT_NEAR(at_fine(Eigen::Index(i), 0), f(fg.input_points[i]), 1e-12);
  EXPECT_EQ(fine->to_input(at_fine), at_input); // the input vertices are kept
  // Inside each input edge lie 2^levels - 1 refined vertices, symmetric about its midpoint.
  std::vector<double> values(at_fine.data(), at_fine.data() + at_fine.size());
  const auto means = fine->mean_inside_input_edges(values);
  EXPECT_EQ(means.size(), std::size_t(num_edges(m)));
  for(const auto& e : means) {
    const I::Vec3 mid = 0.5 * (g.input_points[std::size_t(e.first.first)] + g.input_points[std::size_t(e.first.second)]);
    EXPECT_NEAR(e.second, f(mid), 1e-12);
  }
  // Clean coarse input takes its edges without refining: the same edges, and the refined mean edge length.
  const I::Input_edge_samples without = I::input_edges_without_canyon(g, levels);
  ASSERT_EQ(without.edge_z.size(), means.size());
  for(auto a = without.edge_z.begin(), b = means.begin(); a != without.edge_z.end(); ++a, ++b) EXPECT_EQ(a->first, b->first);
  EXPECT_NEAR(without.h, fg.mean_edge_length, 1e-12 * fg.mean_edge_length);
  std::size_t inside_edges = 0;
  for(const auto& s : fine->support()) inside_edges += s.first >= 0 && s.first != s.second;
  EXPECT_EQ(inside_edges, std::size_t(num_edges(m)) * ((1u << levels) - 1));
}
