// The tests of the generic mesh types (issue 21), instantiated for the cases of
// generic_mesh_cases.h by test_generic_meshes.cpp and generic_meshes_polyhedron_and_lcc.cpp (two
// translation units, to halve the compile memory): the cube's creases with the default parameters
// and with user maps for u0, u and z.
#ifndef FEATURE_LINES_TEST_GENERIC_MESH_TESTS_H
#define FEATURE_LINES_TEST_GENERIC_MESH_TESTS_H

#include "generic_mesh_cases.h"

#include <CGAL/Feature_lines/detect_feature_lines.h>
#include <CGAL/Feature_lines/measure_functions.h>

#include <CGAL/Dynamic_property_map.h>
#include <boost/iterator/function_output_iterator.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

namespace generic_mesh_tests {

namespace FL = CGAL::Feature_lines;
using namespace generic_mesh_cases;

// The cube's sampling step and tolerance tau (1% of its diagonal).
inline const quality::Protocol protocol{quality::bbox_diagonal(test_meshes::to_mesh<CGAL::Surface_mesh<Epick::Point_3> >(cube().soup))};

// The lines of `g`, in double coordinates whatever the kernel of the mesh.
template <class Graph, class NP>
quality::Polylines detect(const Graph& g, const NP& np)
{
  quality::Polylines lines;
  FL::detect_feature_lines(g, boost::make_function_output_iterator([&](const auto& line) {
                             quality::Polyline l;
                             for(const auto& p : line) l.push_back(to_point(p));
                             lines.push_back(l);
                           }),
                           np);
  return lines;
}

// Within tau of `crease` at every point.
inline bool lies_on(const quality::Polyline& line, const quality::Polyline& crease)
{
  const quality::K::Segment_3 s(crease.front(), crease.back());
  for(const quality::Point& p : line)
    if(std::sqrt(CGAL::squared_distance(p, s)) > protocol.tau()) return false;
  return true;
}

// The lines are the creases: each one on a single crease, 95% of each crease covered, the same total length within 5%.
inline void expect_lines_on_creases(const quality::Polylines& lines, const quality::Polylines& creases)
{
  ASSERT_FALSE(lines.empty());
  for(const quality::Polyline& line : lines) {
    bool on_a_crease = false;
    for(const quality::Polyline& c : creases) on_a_crease = on_a_crease || lies_on(line, c);
    EXPECT_TRUE(on_a_crease) << "a line of " << line.size() << " points from (" << line.front() << ") to (" << line.back()
                             << ") is on no crease";
  }
  for(const quality::Polyline& c : creases) {
    const quality::Scores s = quality::score(lines, {c}, protocol.tau(), protocol.step());
    EXPECT_GE(s.recall, 0.95) << "crease from (" << c.front() << ") to (" << c.back() << ")";
  }
  EXPECT_NEAR(quality::total_length(lines), quality::total_length(creases), 0.05 * quality::total_length(creases));
}

template <class Case>
class Generic_mesh : public ::testing::Test
{
protected:
  Case mesh_case;
};

struct Case_name
{
  template <class Case>
  static std::string GetName(int) { return Case::name(); }
};

TYPED_TEST_SUITE_P(Generic_mesh);

} // namespace generic_mesh_tests

using namespace generic_mesh_tests;

TYPED_TEST_P(Generic_mesh, DefaultParametersGiveTheCreases)
{
  const auto& c = this->mesh_case;
  expect_lines_on_creases(detect(c.graph(), FL::parameters::extend(c.parameters())), c.creases());
}

// u0 is the field of vertex normals, computed into a user map, with the scale and the line
// extraction of the built-in normal measure (for a user measure they default to 1 and to valley
// lines without the contrast filter); u and z come back in user maps: u finite, z in [0, 1] (up to
// rounding), low on the creases and about 1 away from them.
TYPED_TEST_P(Generic_mesh, UserMapsForMeasureSmoothedAndCanyon)
{
  const auto& c = this->mesh_case;
  typedef typename TypeParam::Graph Graph;
  typedef std::array<double, 3> Normal;
  const Graph& g = c.graph();
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(c.parameters(), CGAL::internal_np::vertex_point),
                                                      CGAL::get_const_property_map(CGAL::vertex_point, g));
  auto u0 = get(CGAL::dynamic_vertex_property_t<Normal>(), g);
  auto u = get(CGAL::dynamic_vertex_property_t<Normal>(), g);
  auto z = get(CGAL::dynamic_vertex_property_t<double>(), g);
  for(auto v : vertices(g)) put(u0, v, area_weighted_normal(g, vpm, v));
  const quality::Polylines lines =
      detect(g, FL::parameters::extend(c.parameters()).vertex_measure_map(u0).measure_scale(0.5 / FL::default_edge_length_unit)
                    .sharp_edge_angle(-1.).contrast_threshold(1.).vertex_smoothed_map(u).vertex_canyon_map(z));
  expect_lines_on_creases(lines, c.creases());

  const quality::Polyline_distance to_creases(c.creases());
  double z_on_creases = 0., z_away = 0.;
  std::size_t on_creases = 0, away = 0;
  for(auto v : vertices(g)) {
    for(double x : get(u, v)) EXPECT_TRUE(std::isfinite(x));
    EXPECT_GE(get(z, v), 0.);
    EXPECT_LE(get(z, v), 1. + 1e-9);
    const double d = to_creases.nearest(to_point(get(vpm, v))).first;
    if(d < 1e-6) {
      z_on_creases += get(z, v);
      ++on_creases;
    } else if(d > 0.2) {
      z_away += get(z, v);
      ++away;
    }
  }
  ASSERT_GT(on_creases, 0u);
  ASSERT_GT(away, 0u);
  EXPECT_LT(z_on_creases / double(on_creases), 0.5);
  EXPECT_GT(z_away / double(away), 0.9);
}

REGISTER_TYPED_TEST_SUITE_P(Generic_mesh, DefaultParametersGiveTheCreases, UserMapsForMeasureSmoothedAndCanyon);

#endif
