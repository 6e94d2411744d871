// The scoring library of the quality benchmark (issue 5): resampling, precision/recall/F1,
// Chamfer, fragmentation, crease ground truth, noise, the detect_sharp_edges baseline and the
// generated CAD-like meshes.
#include "cad_meshes.h"
#include "quality_metrics.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <string>

typedef CGAL::Surface_mesh<quality::Point> Mesh;
using quality::Point;
using quality::Polyline;
using quality::Polylines;

namespace {

Mesh cube_mesh() { return test_meshes::to_mesh<Mesh>(cad_meshes::irregular_cube().soup); }

quality::Protocol protocol_of(const Mesh& m) { return quality::Protocol{quality::bbox_diagonal(m)}; }

Polylines translated(const Polylines& ps, const quality::Vector& t)
{
  Polylines out = ps;
  for(Polyline& p : out)
    for(Point& q : p) q = q + t;
  return out;
}

// Each polyline cut into `k` pieces of equal arc length (resampled finely first).
Polylines split(const Polylines& ps, std::size_t k, double step)
{
  Polylines out;
  for(const Polyline& p : quality::resample(ps, step)) {
    const std::size_t n = p.size() - 1;
    for(std::size_t i = 0; i < k; ++i)
      out.emplace_back(p.begin() + std::ptrdiff_t(i * n / k), p.begin() + std::ptrdiff_t((i + 1) * n / k + 1));
  }
  return out;
}

bool is_straight(const Polyline& p, double tol)
{
  const quality::K::Line_3 l(p.front(), p.back());
  for(const Point& q : p)
    if(CGAL::squared_distance(q, l) > tol * tol) return false;
  return true;
}

std::string fandisk_path()
{
  const std::string path = std::string(FEATURE_LINES_DATA_DIR) + "/meshes/fandisk.off";
  return std::ifstream(path).good() ? path : std::string();
}

} // namespace

// ------------------------------------------------------------------------------------------------
// Resampling

TEST(Resample, EqualSpacingAtMostStepWithBothEndpoints)
{
  // A straight line of length 1 given by irregular vertices.
  const Polyline p = {Point(0, 0, 0), Point(0.13, 0, 0), Point(0.2, 0, 0), Point(0.77, 0, 0), Point(1, 0, 0)};
  const Polyline r = quality::resample(p, 0.15);
  ASSERT_EQ(r.size(), 8u);  // ceil(1 / 0.15) = 7 intervals
  EXPECT_EQ(r.front(), p.front());
  EXPECT_EQ(r.back(), p.back());
  for(std::size_t i = 1; i < r.size(); ++i) EXPECT_NEAR(std::sqrt(CGAL::squared_distance(r[i - 1], r[i])), 1. / 7., 1e-12);
}

TEST(Resample, BentPolylineSamplesLieOnItAtEqualArcLength)
{
  const Polyline p = {Point(0, 0, 0), Point(0.3, 0, 0), Point(0.3, 0.7, 0)};
  const Polyline r = quality::resample(p, 0.1);
  ASSERT_EQ(r.size(), 11u);
  for(std::size_t i = 0; i < r.size(); ++i) {
    const double s = 0.1 * double(i);  // expected arc length
    const Point expected = s <= 0.3 ? Point(s, 0, 0) : Point(0.3, s - 0.3, 0);
    EXPECT_NEAR(std::sqrt(CGAL::squared_distance(r[i], expected)), 0., 1e-12) << i;
  }
}

TEST(Resample, ShortAndDegenerateInputs)
{
  EXPECT_EQ(quality::resample(Polyline{Point(0, 0, 0), Point(0.01, 0, 0)}, 1.).size(), 2u);
  EXPECT_EQ(quality::resample(Polyline{Point(1, 2, 3)}, 1.).size(), 1u);
  EXPECT_EQ(quality::resample(Polyline{Point(1, 2, 3), Point(1, 2, 3)}, 1.).size(), 1u);
  const Polyline square = {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 0, 0)};
  const Polyline r = quality::resample(square, 0.25);
  EXPECT_EQ(r.size(), 17u);
  EXPECT_TRUE(quality::is_closed(r));
}

// ------------------------------------------------------------------------------------------------
// Scores

TEST(Score, TruthAgainstItselfIsPerfect)
{
  const cad_meshes::Cad_mesh cube = cad_meshes::irregular_cube();
  const quality::Protocol pr = protocol_of(cube_mesh());
  const quality::Scores s = quality::score(cube.creases, cube.creases, pr.tau_fine(), pr.step());
  EXPECT_DOUBLE_EQ(s.precision, 1.);
  EXPECT_DOUBLE_EQ(s.recall, 1.);
  EXPECT_DOUBLE_EQ(s.f1, 1.);
  EXPECT_NEAR(s.chamfer, 0., 1e-12);
  EXPECT_EQ(s.predicted_polylines, 12u);
  EXPECT_EQ(s.matched_polylines, 12u);
  EXPECT_DOUBLE_EQ(s.fragmentation, 1.);
}

TEST(Score, CopyShiftedByTwoTauScoresZero)
{
  const cad_meshes::Cad_mesh cube = cad_meshes::irregular_cube();
  const quality::Protocol pr = protocol_of(cube_mesh());
  // Along a cube diagonal (in the cube's rotated frame) so that every edge moves by at least
  // 2 tau sin(54.7°) = 1.63 tau away from its line.
  // The three cube edge directions are those of creases 0, 4 and 8.
  quality::Vector d = (cube.creases[0][1] - cube.creases[0][0]) + (cube.creases[4][1] - cube.creases[4][0]) +
                      (cube.creases[8][1] - cube.creases[8][0]);
  d = d / std::sqrt(d.squared_length());
  const double tau = pr.tau();
  const quality::Scores s = quality::score(translated(cube.creases, 2. * tau * d), cube.creases, tau, pr.step());
  EXPECT_LT(s.precision, 0.01);
  EXPECT_LT(s.recall, 0.01);
  EXPECT_LT(s.f1, 0.01);
  EXPECT_NEAR(s.chamfer, 2. * tau * std::sqrt(2. / 3.), 0.1 * tau);
  EXPECT_EQ(s.matched_polylines, 0u);
}

TEST(Score, HalfOfTheTruthHasRecallOneHalfAndPrecisionOne)
{
  const cad_meshes::Cad_mesh cube = cad_meshes::irregular_cube();
  const quality::Protocol pr = protocol_of(cube_mesh());
  // The middle half of each edge (quarters 2 and 3), away from the corners where other edges meet.
  const Polylines quarters = split(cube.creases, 4, pr.step());
  Polylines half;
  for(std::size_t i = 0; i < quarters.size(); i += 4) {
    half.push_back(quarters[i + 1]);
    half.push_back(quarters[i + 2]);
  }
  const quality::Scores s = quality::score(half, cube.creases, pr.tau(), pr.step());
  EXPECT_DOUBLE_EQ(s.precision, 1.);
  // Truth within tau beyond both ends of the prediction also counts: 0.5 + 2 tau / (edge length 2).
  EXPECT_NEAR(s.recall, 0.5 + 2. * pr.tau() / 2., 0.01);
  EXPECT_GT(s.chamfer, 0.);
}

TEST(Score, EmptyPredictionScoresZero)
{
  const cad_meshes::Cad_mesh cube = cad_meshes::irregular_cube();
  const quality::Scores s = quality::score(Polylines(), cube.creases, 0.01, 0.005);
  EXPECT_EQ(s.precision, 0.);
  EXPECT_EQ(s.recall, 0.);
  EXPECT_EQ(s.f1, 0.);
  EXPECT_TRUE(std::isinf(s.chamfer));
  EXPECT_EQ(s.fragmentation, 0.);
}

TEST(Score, FragmentationCountsPiecesPerTrueFeature)
{
  const cad_meshes::Cad_mesh cube = cad_meshes::irregular_cube();
  const quality::Protocol pr = protocol_of(cube_mesh());
  const quality::Scores s = quality::score(split(cube.creases, 3, pr.step()), cube.creases, pr.tau(), pr.step());
  EXPECT_EQ(s.predicted_polylines, 36u);
  EXPECT_EQ(s.matched_polylines, 36u);
  EXPECT_DOUBLE_EQ(s.fragmentation, 3.);
  EXPECT_DOUBLE_EQ(s.f1, 1.);
  // A stray polyline far from the truth is not a fragment, and costs precision.
  Polylines with_stray = cube.creases;
  with_stray.push_back({Point(5, 5, 5), Point(6, 5, 5)});
  const quality::Scores t = quality::score(with_stray, cube.creases, pr.tau(), pr.step());
  EXPECT_EQ(t.matched_polylines, 12u);
  EXPECT_LT(t.precision, 0.98);
  EXPECT_DOUBLE_EQ(t.recall, 1.);
}

// ------------------------------------------------------------------------------------------------
// Chaining

TEST(Chaining, SplitsAtJunctionsAndEndsAndClosesLoops)
{
  // A "Y" (junction 0, arms 0-1-2, 0-3, 0-4-5) and a separate triangle loop 6-7-8.
  const std::vector<quality::Vertex_pair> edges = {{0, 1}, {1, 2}, {3, 0}, {0, 4}, {4, 5}, {6, 7}, {8, 7}, {8, 6}};
  const quality::Vertex_chains c = quality::chain_edges(edges, 9);
  ASSERT_EQ(c.size(), 4u);
  std::size_t open = 0, closed = 0, total_edges = 0;
  for(const auto& ch : c) {
    total_edges += ch.size() - 1;
    if(ch.front() == ch.back()) {
      ++closed;
      EXPECT_EQ(ch.size(), 4u);
    } else {
      ++open;
      EXPECT_TRUE(ch.front() == 0 || ch.back() == 0);  // every arm ends at the junction
    }
  }
  EXPECT_EQ(open, 3u);
  EXPECT_EQ(closed, 1u);
  EXPECT_EQ(total_edges, edges.size());
}

// ------------------------------------------------------------------------------------------------
// Generated CAD-like meshes and their ground truth

TEST(CadMeshes, IrregularCubeIsClosedOutwardAndNotAxisAligned)
{
  const Mesh m = cube_mesh();
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(m));
  EXPECT_GE(num_vertices(m), 2000u);
  EXPECT_LE(num_vertices(m), 6000u);
  for(const Polyline& e : cad_meshes::irregular_cube().creases) {
    const quality::Vector d = (e[1] - e[0]) / 2.;
    for(double c : {d.x(), d.y(), d.z()}) EXPECT_LT(std::abs(c), 0.95);  // no edge axis-aligned
  }
}

TEST(CadMeshes, CubeGroundTruthIsItsTwelveEdges)
{
  const cad_meshes::Cad_mesh cube = cad_meshes::irregular_cube();
  const Mesh m = test_meshes::to_mesh<Mesh>(cube.soup);
  const quality::Crease_truth t = quality::crease_ground_truth(m);
  const quality::Protocol pr = protocol_of(m);
  EXPECT_EQ(t.chains.size(), 12u);
  for(const Polyline& p : t.polylines) EXPECT_TRUE(is_straight(p, 1e-9));
  const quality::Scores s = quality::score(t.polylines, cube.creases, pr.tau_fine(), pr.step());
  EXPECT_GE(s.precision, 0.99);
  EXPECT_GE(s.recall, 0.99);
  EXPECT_DOUBLE_EQ(s.fragmentation, 1.);
  EXPECT_LT(s.chamfer, 1e-9);
}

TEST(CadMeshes, CappedCylinderGroundTruthIsItsTwoRims)
{
  const cad_meshes::Cad_mesh cyl = cad_meshes::capped_cylinder();
  const Mesh m = test_meshes::to_mesh<Mesh>(cyl.soup);
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(m));
  const quality::Crease_truth t = quality::crease_ground_truth(m);
  ASSERT_EQ(t.chains.size(), 2u);
  for(const auto& c : t.chains) EXPECT_EQ(c.front(), c.back());  // closed loops
  const quality::Protocol pr = protocol_of(m);
  const quality::Scores s = quality::score(t.polylines, cyl.creases, pr.tau_fine(), pr.step());
  EXPECT_GE(s.precision, 0.99);
  EXPECT_GE(s.recall, 0.99);
  EXPECT_DOUBLE_EQ(s.fragmentation, 1.);
}

TEST(CadMeshes, ThresholdOfFlatFacedMeshesLiesBetweenFloorAndCreases)
{
  const double t = quality::histogram_gap_threshold({0., 0., 0.5, 90., 90., 90., 90.});
  EXPECT_GT(t, 10.);
  EXPECT_LT(t, 89.);
  EXPECT_EQ(quality::histogram_gap_threshold({0., 1., 2.}), 180.);  // nothing above the floor
}

// ------------------------------------------------------------------------------------------------
// Noise and the detect_sharp_edges baseline

TEST(Noise, ReproducibleWithTheSeedAndOfTheRequestedSize)
{
  const Mesh clean = cube_mesh();
  Mesh a = clean, b = clean, c = clean;
  const double sigma = quality::add_gaussian_noise(a, 0.2, 7);
  quality::add_gaussian_noise(b, 0.2, 7);
  quality::add_gaussian_noise(c, 0.2, 8);
  EXPECT_NEAR(sigma, 0.2 * quality::mean_edge_length(clean), 1e-15);
  const auto pc = quality::vertex_positions(clean), pa = quality::vertex_positions(a),
             pb = quality::vertex_positions(b), pd = quality::vertex_positions(c);
  double sum_sq = 0.;
  std::size_t differ = 0;
  for(std::size_t i = 0; i < pc.size(); ++i) {
    EXPECT_EQ(pa[i], pb[i]);
    differ += pa[i] != pd[i];
    sum_sq += (pa[i] - pc[i]).squared_length();
  }
  EXPECT_EQ(differ, pc.size());
  EXPECT_NEAR(std::sqrt(sum_sq / (3. * double(pc.size()))), sigma, 0.05 * sigma);
}

TEST(Noise, GroundTruthCarriedToTheNoisyCopy)
{
  const Mesh clean = cube_mesh();
  Mesh noisy = clean;
  quality::add_gaussian_noise(noisy, 0.1, 1);
  const quality::Crease_truth t = quality::crease_ground_truth(clean);
  const Polylines carried = quality::carry_polylines(t.chains, noisy);
  ASSERT_EQ(carried.size(), t.polylines.size());
  const auto pos = quality::vertex_positions(noisy);
  for(std::size_t i = 0; i < carried.size(); ++i) {
    ASSERT_EQ(carried[i].size(), t.chains[i].size());
    for(std::size_t j = 0; j < carried[i].size(); ++j) EXPECT_EQ(carried[i][j], pos[t.chains[i][j]]);
  }
}

TEST(Baseline, SharpEdgesOnTheCleanCubeAreThePerfectAnswer)
{
  const Mesh m = cube_mesh();
  const quality::Protocol pr = protocol_of(m);
  const quality::Scores s =
      quality::score(quality::sharp_edge_polylines(m, 30.), quality::crease_ground_truth(m).polylines, pr.tau(), pr.step());
  EXPECT_DOUBLE_EQ(s.f1, 1.);
}

// The known weakness (CGAL/cgal#9306): a dihedral threshold fires on noise.
TEST(Baseline, SharpEdgesLosePrecisionOnTheNoisyCube)
{
  const Mesh clean = cube_mesh();
  Mesh noisy = clean;
  quality::add_gaussian_noise(noisy, 0.2, 1);
  const quality::Protocol pr = protocol_of(clean);
  const quality::Crease_truth t = quality::crease_ground_truth(clean);
  const quality::Scores c = quality::score(quality::sharp_edge_polylines(clean, 30.), t.polylines, pr.tau(), pr.step());
  const quality::Scores n = quality::score(quality::sharp_edge_polylines(noisy, 30.),
                                           quality::carry_polylines(t.chains, noisy), pr.tau(), pr.step());
  std::cout << "[ cube ] detect_sharp_edges 30 deg, clean P/R/F1 " << c.precision << "/" << c.recall << "/" << c.f1
            << ", noise 0.2: " << n.precision << "/" << n.recall << "/" << n.f1 << " (" << n.predicted_polylines
            << " polylines)\n";
  EXPECT_GE(c.precision, 0.99);
  EXPECT_LT(n.precision, c.precision - 0.2);
  EXPECT_GT(n.recall, 0.9);  // it still finds the true creases
}

// ------------------------------------------------------------------------------------------------
// fandisk (CGAL data set)

TEST(Fandisk, GroundTruthIsSensibleAndMatchesSharpEdgesAt30Degrees)
{
  const std::string path = fandisk_path();
  if(path.empty()) GTEST_SKIP() << "fandisk.off not found under FEATURE_LINES_DATA_DIR";
  Mesh m;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path, m));
  const quality::Crease_truth t = quality::crease_ground_truth(m);
  const quality::Protocol pr = protocol_of(m);
  const Polylines sharp = quality::sharp_edge_polylines(m, 30.);
  const auto start = std::chrono::steady_clock::now();
  const quality::Scores s = quality::score(sharp, t.polylines, pr.tau(), pr.step());
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ fandisk ] threshold " << t.threshold_deg << " deg, " << t.edges.size() << " crease edges, "
            << t.chains.size() << " chains; detect_sharp_edges 30 deg P/R/F1 " << s.precision << "/" << s.recall << "/"
            << s.f1 << "; scoring took " << ms << " ms (" << s.predicted_samples + s.truth_samples << " samples)\n";
  EXPECT_GT(t.threshold_deg, 20.);
  EXPECT_LT(t.threshold_deg, 60.);
  EXPECT_GE(t.chains.size(), 20u);
  EXPECT_GE(s.f1, 0.95);
  const quality::Scores self = quality::score(t.polylines, t.polylines, pr.tau(), pr.step());
  EXPECT_DOUBLE_EQ(self.f1, 1.);
  EXPECT_NEAR(self.chamfer, 0., 1e-12);
}
