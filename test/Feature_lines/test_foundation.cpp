// Discrete operators, measure functions and named parameters (issue: package foundation).
#include <CGAL/Feature_lines/measure_functions.h>
#include <CGAL/Feature_lines/named_parameters.h>
#include <CGAL/Feature_lines/internal/huge_pages.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/exceptions.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <gtest/gtest.h>

#include "test_meshes.h"

namespace FL = CGAL::Feature_lines;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef CGAL::Simple_cartesian<double> SC;
typedef CGAL::Surface_mesh<SC::Point_3> SC_mesh;
typedef FL::internal::Discrete_geometry<Mesh> Geometry;
using FL::internal::Vec3;

namespace {

std::vector<double> mean_curvature_of(Mesh m)
{
  auto h = m.add_property_map<Mesh::Vertex_index, double>("v:h", 0.).first;
  FL::compute_mean_curvature(m, h);
  std::vector<double> out;
  for(auto v : m.vertices()) out.push_back(h[v]);
  return out;
}

} // namespace

TEST(MeanCurvature, SphereIsOneOverRadiusAtEveryVertex)
{
  const double R = 2.5;
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(5, R));
  ASSERT_GE(m.number_of_vertices(), 10000u);
  for(double h : mean_curvature_of(m)) EXPECT_NEAR(h, 1. / R, 0.01 / R);
}

TEST(MeanCurvature, CylinderIsOneOverTwoRadiusAwayFromTheBorder)
{
  const double r = 0.5;
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::cylinder(64, 40, r, 2.));
  auto h = mean_curvature_of(m);
  std::size_t i = 0, checked = 0;
  for(auto v : m.vertices()) {
    const double z = m.point(v).z();
    if(z > 0.2 && z < 1.8) { EXPECT_NEAR(h[i], 1. / (2 * r), 0.02 / (2 * r)); ++checked; }
    ++i;
  }
  EXPECT_GT(checked, 1000u);
}

TEST(MeanCurvature, SignFlipsWithOrientation)
{
  auto soup = test_meshes::icosphere(3);
  const auto outward = mean_curvature_of(test_meshes::to_mesh<Mesh>(soup));
  test_meshes::reverse_orientation(soup);
  const auto inward = mean_curvature_of(test_meshes::to_mesh<Mesh>(soup));
  ASSERT_EQ(outward.size(), inward.size());
  for(std::size_t i = 0; i < outward.size(); ++i) {
    EXPECT_GT(outward[i], 0.9);
    EXPECT_NEAR(inward[i], -outward[i], 1e-12);
  }
}

TEST(GaussianCurvature, GaussBonnetGenusZeroAndOne)
{
  for(int genus = 0; genus <= 1; ++genus) {
    Mesh m = test_meshes::to_mesh<Mesh>(genus == 0 ? test_meshes::icosphere(3) : test_meshes::torus(40, 24));
    const Geometry g(m, get(CGAL::vertex_point, m));
    const auto k = FL::internal::gaussian_curvature(g);
    double total = 0.;
    for(std::size_t i = 0; i < k.size(); ++i) total += k[i] * g.mixed_area[i];
    EXPECT_NEAR(total, 2 * CGAL_PI * (2 - 2 * genus), 1e-9) << "genus " << genus;
  }
}

TEST(GaussianCurvature, SphereIsOneOverRadiusSquared)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(4, 2.));
  auto k = m.add_property_map<Mesh::Vertex_index, double>("v:k", 0.).first;
  FL::compute_gaussian_curvature(m, k);
  for(auto v : m.vertices()) EXPECT_NEAR(k[v], 0.25, 0.25 * 0.05);
}

TEST(Areas, MixedAndRingAreasSumToTheSurfaceArea)
{
  for(const auto& soup : {test_meshes::icosphere(3), test_meshes::jittered_grid(12, 0.3), test_meshes::torus(20, 9)}) {
    Mesh m = test_meshes::to_mesh<Mesh>(soup);
    const Geometry g(m, get(CGAL::vertex_point, m));
    const double area = CGAL::Polygon_mesh_processing::area(m);
    double mixed = 0., faces = 0., ring = 0.;
    for(double a : g.mixed_area) mixed += a;
    for(double a : g.face_area) faces += a;
    for(double a : g.ring_area) ring += a;
    EXPECT_NEAR(mixed, area, 1e-12 * area);
    EXPECT_NEAR(faces, area, 1e-12 * area);
    EXPECT_NEAR(ring, 3 * area, 1e-12 * area); // each face counted by its three corners
  }
}

TEST(Laplacian, OfConstantIsZero)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::torus(30, 12));
  const Geometry g(m, get(CGAL::vertex_point, m));
  const Eigen::VectorXd l = g.laplacian(Eigen::VectorXd::Constant(g.number_of_vertices(), 3.7));
  EXPECT_LT(l.cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Laplacian, OfLinearFunctionIsZeroInsideAnIrregularPlanarMesh)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::jittered_grid(16, 0.35));
  const Geometry g(m, get(CGAL::vertex_point, m));
  Eigen::VectorXd f(g.number_of_vertices());
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i) f[i] = 2 * g.point(i).x() - 3 * g.point(i).y() + 1;
  const Eigen::VectorXd l = g.laplacian(f);
  std::size_t inner = 0;
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i)
    if(!g.vertex_is_border[i]) { EXPECT_NEAR(l[i], 0., 1e-9); ++inner; }
  EXPECT_EQ(inner, 15u * 15u);
}

TEST(Gradient, OfLinearFunctionIsExactOnEveryFace)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(2));
  const Geometry g(m, get(CGAL::vertex_point, m));
  const Vec3 a(0.3, -1.2, 2.);
  std::vector<double> f;
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i) f.push_back(a.dot(g.point(i)) + 5.);
  for(std::size_t t = 0; t < g.number_of_faces(); ++t) {
    const Vec3 n = g.face_normal(t);
    const Vec3 expected = a - a.dot(n) * n; // tangential part of the ambient gradient
    EXPECT_LT((g.face_gradient(t, f) - expected).norm(), 1e-12);
  }
  // The vertex gradient (3.5) of a linear function on a planar mesh is exact too.
  Mesh plane = test_meshes::to_mesh<Mesh>(test_meshes::jittered_grid(8, 0.3));
  const Geometry gp(plane, get(CGAL::vertex_point, plane));
  std::vector<double> fp;
  for(std::size_t i = 0; i < gp.number_of_vertices(); ++i) fp.push_back(a.dot(gp.point(i)));
  for(const Vec3& grad : gp.vertex_gradients(fp)) EXPECT_LT((grad - Vec3(a.x(), a.y(), 0.)).norm(), 1e-12);
}

// The stiffness is assembled in place; it must equal, bit for bit, the matrix of the triplet list
// it replaced, and be symmetric bit for bit (the systems read its columns as rows).
TEST(Laplacian, StiffnessIsTheTripletMatrixBitForBit)
{
  auto soup = test_meshes::jittered_grid(12, 0.35);
  soup.points.push_back({0.5, -0.5, 0.});
  soup.points.push_back({1.5, -0.5, 0.});
  soup.points.push_back({2.5, -0.5, 0.}); // a zero-area triangle
  const std::size_t n = soup.points.size();
  soup.triangles.push_back({n - 3, n - 2, n - 1});
  Mesh m = test_meshes::to_mesh<Mesh>(soup);
  const Geometry g(m, get(CGAL::vertex_point, m));
  std::vector<Eigen::Triplet<double> > t;
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i) t.emplace_back(int(i), int(i), 0.);
  for(std::size_t f = 0; f < g.number_of_faces(); ++f)
    for(int c = 0; c < 3; ++c) {
      const int i = int(g.faces[f][(c + 1) % 3]), j = int(g.faces[f][(c + 2) % 3]);
      const double w = 0.5 * g.corner_cotangents(f)[c];
      t.emplace_back(i, j, -w);
      t.emplace_back(j, i, -w);
      t.emplace_back(i, i, w);
      t.emplace_back(j, j, w);
    }
  Eigen::SparseMatrix<double> expected(g.stiffness.rows(), g.stiffness.cols());
  expected.setFromTriplets(t.begin(), t.end());
  const Eigen::SparseMatrix<double>& K = g.stiffness;
  ASSERT_TRUE(K.isCompressed());
  ASSERT_EQ(K.nonZeros(), expected.nonZeros());
  EXPECT_TRUE(std::equal(K.outerIndexPtr(), K.outerIndexPtr() + K.outerSize() + 1, expected.outerIndexPtr()));
  EXPECT_TRUE(std::equal(K.innerIndexPtr(), K.innerIndexPtr() + K.nonZeros(), expected.innerIndexPtr()));
  EXPECT_EQ(std::memcmp(K.valuePtr(), expected.valuePtr(), sizeof(double) * std::size_t(K.nonZeros())), 0);
  const Eigen::SparseMatrix<double> transposed = K.transpose();
  EXPECT_EQ(std::memcmp(K.valuePtr(), transposed.valuePtr(), sizeof(double) * std::size_t(K.nonZeros())), 0);
}

TEST(Divergence, OfGradientIsTheLaplacian)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::torus(24, 10));
  const Geometry g(m, get(CGAL::vertex_point, m));
  Eigen::VectorXd f(g.number_of_vertices());
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i) f[i] = std::sin(3 * g.point(i).x()) + g.point(i).z();
  std::vector<Vec3> grad;
  for(std::size_t t = 0; t < g.number_of_faces(); ++t) grad.push_back(g.face_gradient(t, f));
  const Eigen::VectorXd d = g.divergence(grad), l = g.laplacian(f);
  EXPECT_LT((d - l).cwiseAbs().maxCoeff(), 1e-9 * (1 + l.cwiseAbs().maxCoeff()));
}

TEST(Contour, FlagsExactlyTheVerticesWithSmallViewAlignment)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(4));
  const K::Point_3 camera(0.3, -4., 1.);
  auto c = m.add_property_map<Mesh::Vertex_index, double>("v:c", -1.).first;
  auto a = m.add_property_map<Mesh::Vertex_index, double>("v:a", -1.).first;
  FL::compute_contour_intensity(m, camera, c);
  FL::compute_view_alignment(m, camera, a);
  const double delta = std::cos(3 * CGAL_PI / 8);
  std::size_t flagged = 0;
  const Geometry g(m, get(CGAL::vertex_point, m));
  for(auto v : m.vertices()) {
    const Vec3 n = g.vertex_normal(g.index(v));
    const Vec3 p(m.point(v).x(), m.point(v).y(), m.point(v).z());
    const double expected = n.dot((Vec3(0.3, -4., 1.) - p).normalized());
    EXPECT_NEAR(a[v], expected, 1e-12);
    EXPECT_EQ(c[v], std::abs(expected) < delta ? 1. : 0.);
    flagged += c[v] == 1.;
  }
  EXPECT_GT(flagged, 100u);
  EXPECT_LT(flagged, m.number_of_vertices() / 2);
  EXPECT_THROW(FL::compute_contour_intensity(m, camera, c, FL::parameters::contour_threshold(0.)),
               std::invalid_argument);
}

TEST(Lightness, MatchesCieValuesOfBlackWhiteAndPrimaries)
{
  EXPECT_NEAR(FL::internal::cie_lightness(0, 0, 0), 0., 1e-9);
  EXPECT_NEAR(FL::internal::cie_lightness(1, 1, 1), 100., 1e-6);
  EXPECT_NEAR(FL::internal::cie_lightness(1, 0, 0), 53.24, 0.01);
  EXPECT_NEAR(FL::internal::cie_lightness(0, 1, 0), 87.73, 0.01);
  EXPECT_NEAR(FL::internal::cie_lightness(0, 0, 1), 32.30, 0.01);
  EXPECT_NEAR(FL::internal::cie_lightness(0.5, 0.5, 0.5), 53.39, 0.01);
}

TEST(Lightness, ReadsASurfaceMeshColorMap)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(1));
  auto col = m.add_property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
  auto l = m.add_property_map<Mesh::Vertex_index, double>("v:l", -1.).first;
  for(auto v : m.vertices()) col[v] = m.point(v).z() > 0 ? CGAL::IO::Color(255, 0, 0) : CGAL::IO::Color(0, 0, 255);
  FL::compute_lightness(m, col, l);
  for(auto v : m.vertices()) EXPECT_NEAR(l[v], m.point(v).z() > 0 ? 53.24 : 32.30, 0.01);
}

TEST(UserScalar, IsCopiedAndNaNIsRejected)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(1));
  auto in = m.add_property_map<Mesh::Vertex_index, float>("v:in", 0.f).first;
  auto out = m.add_property_map<Mesh::Vertex_index, double>("v:out", 0.).first;
  for(auto v : m.vertices()) in[v] = float(m.point(v).x());
  FL::copy_measure(m, in, out);
  for(auto v : m.vertices()) EXPECT_EQ(out[v], double(in[v]));
  in[*m.vertices().begin()] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(FL::copy_measure(m, in, out), std::invalid_argument);
}

TEST(Genericity, SurfaceMeshPolyhedronAndSecondKernelAgree)
{
  const auto soup = test_meshes::torus(20, 10);
  Mesh sm = test_meshes::to_mesh<Mesh>(soup);
  Polyhedron ph = test_meshes::to_mesh<Polyhedron>(soup);
  SC_mesh sc = test_meshes::to_mesh<SC_mesh>(soup);
  const auto h = mean_curvature_of(sm);
  // Polyhedron_3: a dynamic map, values in the same vertex order.
  auto hp = get(CGAL::dynamic_vertex_property_t<double>(), ph);
  FL::compute_mean_curvature(ph, hp);
  auto ks = get(CGAL::dynamic_vertex_property_t<double>(), ph);
  FL::compute_gaussian_curvature(ph, ks);
  std::size_t i = 0;
  for(auto v : vertices(ph)) EXPECT_NEAR(get(hp, v), h[i++], 1e-12);
  auto hs = sc.add_property_map<SC_mesh::Vertex_index, double>("v:h", 0.).first;
  FL::compute_mean_curvature(sc, hs);
  i = 0;
  for(auto v : sc.vertices()) EXPECT_NEAR(hs[v], h[i++], 1e-12);
}

TEST(Genericity, UserVertexPointMapIsUsed)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(3));
  auto scaled = m.add_property_map<Mesh::Vertex_index, K::Point_3>("v:scaled").first;
  for(auto v : m.vertices()) scaled[v] = CGAL::ORIGIN + 3. * (m.point(v) - CGAL::ORIGIN);
  auto h = m.add_property_map<Mesh::Vertex_index, double>("v:h", 0.).first;
  FL::compute_mean_curvature(m, h, FL::parameters::vertex_point_map(scaled));
  for(auto v : m.vertices()) EXPECT_NEAR(h[v], 1. / 3., 0.01);
}

TEST(Normalization, NormalizedQuantitiesDoNotDependOnScale)
{
  const auto soup = test_meshes::torus(30, 12);
  Mesh a = test_meshes::to_mesh<Mesh>(soup);
  Mesh b = a;
  for(auto v : b.vertices()) b.point(v) = K::Point_3(1e4 * a.point(v).x() + 7, 1e4 * a.point(v).y(), 1e4 * a.point(v).z());
  const Geometry ga(a, get(CGAL::vertex_point, a), 0.07), gb(b, get(CGAL::vertex_point, b), 0.07);
  const auto ha = FL::internal::mean_curvature(ga), hb = FL::internal::mean_curvature(gb);
  for(auto v : a.vertices()) { // b has a's vertex handles; each geometry numbers them its own way
    const std::size_t i = ga.index(v), j = gb.index(v);
    EXPECT_NEAR(ha[i], hb[j], 1e-9 * std::abs(ha[i]));
    EXPECT_NEAR(ga.mixed_area[i], gb.mixed_area[j], 1e-9 * ga.mixed_area[i]);
  }
  EXPECT_NEAR(gb.mean_edge_length * gb.scale, 0.07, 1e-12);
}

TEST(Robustness, MeshWithRemovedElementsGetsContiguousIndices)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(3));
  const std::size_t before = m.number_of_vertices();
  // Removing a vertex leaves a polygon, triangulated again: the mesh now has garbage.
  const auto h0 = CGAL::Euler::remove_center_vertex(halfedge(*m.vertices().begin(), m), m);
  CGAL::Polygon_mesh_processing::triangulate_face(face(h0, m), m);
  ASSERT_TRUE(m.has_garbage());
  ASSERT_EQ(m.number_of_vertices(), before - 1);
  const Geometry g(m, get(CGAL::vertex_point, m));
  EXPECT_EQ(g.number_of_vertices(), before - 1);
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i) EXPECT_EQ(g.index(g.vertex_handles[i]), i);
  for(const auto& t : g.faces) for(std::size_t c : t) EXPECT_LT(c, g.number_of_vertices());
  auto h = m.add_property_map<Mesh::Vertex_index, double>("v:h", 0.).first;
  FL::compute_mean_curvature(m, h);
  for(auto v : m.vertices()) EXPECT_TRUE(std::isfinite(h[v]));
}

TEST(Robustness, QuadMeshIsRejectedWithAClearMessage)
{
  Mesh m;
  auto v0 = m.add_vertex(K::Point_3(0, 0, 0)), v1 = m.add_vertex(K::Point_3(1, 0, 0));
  auto v2 = m.add_vertex(K::Point_3(1, 1, 0)), v3 = m.add_vertex(K::Point_3(0, 1, 0));
  m.add_face(v0, v1, v2, v3);
  auto h = m.add_property_map<Mesh::Vertex_index, double>("v:h", 0.).first;
  try {
    FL::compute_mean_curvature(m, h);
    FAIL() << "a quad mesh was accepted";
  } catch(const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("non-triangle"), std::string::npos);
  }
}

TEST(Robustness, ZeroAreaTriangleGivesNoNaN)
{
  auto soup = test_meshes::jittered_grid(4, 0.);
  soup.points.push_back({0.5, -0.5, 0.});
  soup.points.push_back({1.5, -0.5, 0.});
  soup.points.push_back({2.5, -0.5, 0.}); // collinear: a zero-area triangle attached to nothing else
  const std::size_t n = soup.points.size();
  soup.triangles.push_back({n - 3, n - 2, n - 1});
  Mesh m = test_meshes::to_mesh<Mesh>(soup);
  ASSERT_EQ(m.number_of_faces(), soup.triangles.size());
  const Geometry g(m, get(CGAL::vertex_point, m));
  // The geometry renumbers vertices and faces; find the collinear face by its vertices.
  std::vector<std::size_t> collinear;
  for(std::size_t i = n - 3; i < n; ++i) collinear.push_back(g.index(Mesh::Vertex_index(Mesh::size_type(i))));
  std::size_t f = 0;
  while(f < g.number_of_faces() && std::find(collinear.begin(), collinear.end(), g.faces[f][0]) == collinear.end()) ++f;
  ASSERT_LT(f, g.number_of_faces());
  EXPECT_EQ(g.face_area[f], 0.);
  EXPECT_TRUE(g.face_is_degenerate[f]);
  auto h = m.add_property_map<Mesh::Vertex_index, double>("v:h", 0.).first;
  auto k = m.add_property_map<Mesh::Vertex_index, double>("v:k", 0.).first;
  FL::compute_mean_curvature(m, h);
  FL::compute_gaussian_curvature(m, k);
  for(auto v : m.vertices()) { EXPECT_TRUE(std::isfinite(h[v])); EXPECT_TRUE(std::isfinite(k[v])); }
  for(std::size_t i : collinear) EXPECT_EQ(g.mixed_area[i], 0.); // documented: no area, value 0
}

TEST(Robustness, EmptyMeshReturnsCleanly)
{
  Mesh m;
  auto h = m.add_property_map<Mesh::Vertex_index, double>("v:h", 0.).first;
  EXPECT_NO_THROW(FL::compute_mean_curvature(m, h));
  const Geometry g(m, get(CGAL::vertex_point, m), 0.07);
  EXPECT_EQ(g.number_of_vertices(), 0u);
  EXPECT_EQ(g.scale, 1.);
}

TEST(Robustness, NaNCoordinateIsRejected)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(1));
  m.point(*m.vertices().begin()) = K::Point_3(std::nan(""), 0, 0);
  auto h = m.add_property_map<Mesh::Vertex_index, double>("v:h", 0.).first;
  EXPECT_THROW(FL::compute_mean_curvature(m, h), std::invalid_argument);
}

// ---- named parameters ------------------------------------------------------------------
namespace {
template <class NP>
double read_alpha(const NP& np) { return FL::parameters::choose_parameter(FL::parameters::get_parameter(np, FL::internal_np::alpha), -1.); }
template <class NP>
double read_beta(const NP& np) { return FL::parameters::choose_parameter(FL::parameters::get_parameter(np, FL::internal_np::beta), -1.); }
template <class NP>
unsigned read_iterations(const NP& np)
{ return FL::parameters::choose_parameter(FL::parameters::get_parameter(np, CGAL::internal_np::number_of_iterations), 0u); }
template <class NP>
bool has_vpm(const NP&) { return !FL::parameters::is_default_parameter<NP, CGAL::internal_np::vertex_point_t>::value; }
} // namespace

TEST(NamedParameters, OursAndCgalsChainInAnyOrder)
{
  Mesh m;
  auto vpm = get(CGAL::vertex_point, m);
  const auto a = FL::parameters::alpha(0.2).vertex_point_map(vpm).number_of_iterations(7u);
  EXPECT_EQ(read_alpha(a), 0.2);
  EXPECT_EQ(read_iterations(a), 7u);
  EXPECT_TRUE(has_vpm(a));
  const auto b = FL::parameters::vertex_point_map(vpm).beta(1.0);
  EXPECT_EQ(read_beta(b), 1.0);
  EXPECT_EQ(read_alpha(b), -1.);
  EXPECT_TRUE(has_vpm(b));
  const auto c = FL::parameters::extend(CGAL::parameters::number_of_iterations(3u)).alpha(0.4);
  EXPECT_EQ(read_alpha(c), 0.4);
  EXPECT_EQ(read_iterations(c), 3u);
  EXPECT_EQ(read_alpha(CGAL::parameters::default_values()), -1.);
  EXPECT_FALSE(has_vpm(CGAL::parameters::default_values()));
}

TEST(NamedParameters, OurPackIsAcceptedByCgalFunctions)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(2));
  // (PMP functions with an overload on a range, like area(), would take the derived pack for the range.)
  const auto f = *m.faces().begin();
  const double a1 = CGAL::Polygon_mesh_processing::face_area(f, m, FL::parameters::alpha(0.3).vertex_point_map(get(CGAL::vertex_point, m)));
  EXPECT_NEAR(a1, CGAL::Polygon_mesh_processing::face_area(f, m), 1e-15);
}

// scripts/test.sh builds Release without NDEBUG so that CGAL's (and Eigen's) assertions stay on; this
// checks that they fire in the build under test (skipped in a build with NDEBUG or CGAL_NDEBUG).
TEST(Build, CgalAssertionsFire)
{
#ifdef CGAL_NDEBUG
  GTEST_SKIP() << "built with NDEBUG or CGAL_NDEBUG: CGAL's assertions are off";
#else
  volatile int two = 2; // not a constant the compiler could fold
  EXPECT_THROW(CGAL_assertion(two == 3), CGAL::Assertion_exception);
  EXPECT_THROW(CGAL_precondition(two == 3), CGAL::Precondition_exception);
  EXPECT_NO_THROW(CGAL_assertion(two == 2));
#endif
}

namespace {

// The flags of the mapping of this process that holds `p`, from /proc/self/smaps ("" if not found).
std::string mapping_flags(const void* p)
{
  std::ifstream smaps("/proc/self/smaps");
  const auto address = reinterpret_cast<std::uintptr_t>(p);
  bool inside = false;
  for(std::string line; std::getline(smaps, line);) {
    unsigned long long begin = 0, end = 0;
    if(std::sscanf(line.c_str(), "%llx-%llx ", &begin, &end) == 2 && line.find(':') > line.find(' '))
      inside = begin <= address && address < end;
    else if(inside && line.rfind("VmFlags:", 0) == 0)
      return line;
  }
  return "";
}

} // namespace

// Large arrays are advised for transparent huge pages before they are written, and keep the values
// asked for; the advice is visible as the mapping's "hg" flag (Linux with transparent huge pages).
TEST(HugePages, LargeArraysAreAdvisedAndKeepTheirValues)
{
  const std::size_t n = 3 * FL::internal::huge_page_array_min_bytes / sizeof(double);
  std::vector<double> v;
  FL::internal::assign_in_huge_pages(v, n, 0.5);
  ASSERT_EQ(v.size(), n);
  EXPECT_TRUE(std::all_of(v.begin(), v.end(), [](double x) { return x == 0.5; }));
  FL::internal::assign_in_huge_pages(v, 10, 2.); // shrinking keeps the memory, and assigns
  EXPECT_EQ(v, std::vector<double>(10, 2.));
  std::vector<int> w;
  FL::internal::reserve_in_huge_pages(w, n);
  EXPECT_TRUE(w.empty());
  EXPECT_GE(w.capacity(), n);
  const Eigen::MatrixXd m = Eigen::MatrixXd::Random(Eigen::Index(n / 3), 3);
  EXPECT_EQ(FL::internal::matrix_in_huge_pages(m), m);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if(!std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"))
    GTEST_SKIP() << "this kernel has no transparent huge pages";
  std::vector<double> big;
  FL::internal::assign_in_huge_pages(big, n, 1.);
  const std::string flags = mapping_flags(big.data() + n / 2);
  ASSERT_FALSE(flags.empty()) << "no mapping in /proc/self/smaps holds the array";
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
#endif
}
