// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Valley points and segments from the fitted frames: the edge tests (4.3)-(4.4) with the linear or
// nearest interpolation of §4.3, or valley points snapped to vertices that are minima of z across ẽ1.

#ifndef CGAL_FEATURE_LINES_INTERNAL_VALLEY_TRACING_H
#define CGAL_FEATURE_LINES_INTERNAL_VALLEY_TRACING_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/valley_graph.h>
#include <CGAL/Feature_lines/internal/valley_roi.h>
#include <CGAL/Feature_lines/internal/valley_tuning.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// The node of ROI vertex i.
template <class Geometry>
std::size_t vertex_node(Valley_graph& vg, const Geometry& g, const Valley_roi& t, const std::vector<double>& z,
                        std::size_t i)
{
  return vg.node({0, i, i}, {g.input_points[i], z[i], {i, i, i}, 1, t.frame(i).along});
}

// (4.3)-(4.4) on edge (i, j), then the linear or nearest interpolation; returns the node or -1.
template <class Geometry>
long edge_valley_point(Valley_graph& vg, const Geometry& g, const Valley_roi& t, const std::vector<double>& z,
                       std::size_t i, std::size_t j, bool nearest)
{
  const Valley_frame &fi = t.frame(i), &fj = t.frame(j);
  if(!fi.valid || !fj.valid) return -1; // λ1 ≥ 0 (guarded) at both ends
  const double mi = fi.mu1;
  const double mj = fi.e1.dot(fj.e1) < 0 ? -fj.mu1 : fj.mu1;  // coherent ẽ1^j
  const Vec3 ej = fi.e1.dot(fj.e1) < 0 ? Vec3(-fj.e1) : fj.e1;
  const Vec3 d = g.point(j) - g.point(i);
  if(mi * mj > 0) return -1;                                   // (4.3)
  if(mi * d.dot(fi.e1) > 0 || mj * (-d).dot(ej) > 0) return -1; // (4.4)
  const double wi = std::abs(mj), wj = std::abs(mi);          // weight of v_i is |μ1^j|
  if(nearest) return long(vertex_node(vg, g, t, z, std::abs(mi) < std::abs(mj) ? i : j));
  const double s = wi + wj > 0 ? wj / (wi + wj) : 0.5;         // position along [v_i, v_j]
  if(s <= 0.) return long(vertex_node(vg, g, t, z, i));
  if(s >= 1.) return long(vertex_node(vg, g, t, z, j));
  const Vec3 p = (1 - s) * g.input_points[i] + s * g.input_points[j];
  return long(vg.node({1, i, j}, {p, (1 - s) * z[i] + s * z[j], {i, j, j}, 2, fi.along}));
}

// Valley points on edges; two in a triangle are joined, three meet at the centroid (§4.3).
template <class Geometry>
void trace_edge_valleys(Valley_graph& vg, const Geometry& g, const Valley_roi& t,
                        const std::vector<double>& z, bool nearest)
{
  std::vector<long> edge_node(t.number_of_edge_indices(), -1);
  t.for_each_edge([&](std::size_t e, std::size_t i, std::size_t j) {
    edge_node[e] = edge_valley_point(vg, g, t, z, i, j, nearest);
  });
  // a face with two valley points on its edges has three valid corners
  for(std::size_t f : faces_inside(g, t, [&](std::size_t i) { return t.frame(i).valid; })) {
    const auto& c = g.faces[f];
    std::vector<std::size_t> p;
    for(int k = 0; k < 3; ++k) {
      const long n = edge_node[t.edge(c[k], c[(k + 1) % 3])];
      if(n >= 0 && std::find(p.begin(), p.end(), std::size_t(n)) == p.end()) p.push_back(std::size_t(n));
    }
    if(p.size() == 2) vg.add_segment(p[0], p[1]);
    if(p.size() == 3) {
      const Vec3 centroid = (g.input_points[c[0]] + g.input_points[c[1]] + g.input_points[c[2]]) / 3.;
      const std::size_t m = vg.node({2, f, f}, {centroid, (z[c[0]] + z[c[1]] + z[c[2]]) / 3., {c[0], c[1], c[2]}, 3, Vec3::Zero()});
      for(std::size_t q : p) vg.add_segment(q, m);
    }
  }
}

// ---- valley points snapped to vertices -------------------------------------------------

// z where the ray from v_i along `dir` (tangent) leaves the 1-ring; false on the border.
template <class Geometry>
bool ring_exit_value(const Geometry& g, const std::vector<double>& z, const Valley_frame& f,
                     std::size_t i, double sign, double& value)
{
  const Eigen::Vector2d u(sign * f.e1.dot(f.t1), sign * f.e1.dot(f.t2));
  double best = std::numeric_limits<double>::infinity();
  for(std::size_t fi : g.vertex_faces[i]) {
    const auto& c = g.faces[fi];
    const int k = c[0] == i ? 0 : c[1] == i ? 1 : 2;
    const std::size_t a = c[(k + 1) % 3], b = c[(k + 2) % 3];
    const Vec3 da = g.point(a) - g.point(i), db = g.point(b) - g.point(i);
    const Eigen::Vector2d pa(da.dot(f.t1), da.dot(f.t2)), pb(db.dot(f.t1), db.dot(f.t2));
    // s u = pa + r (pb - pa), s > 0, r in [0, 1]
    const Eigen::Vector2d e = pb - pa;
    const double det = -u[0] * e[1] + u[1] * e[0];
    if(std::abs(det) < 1e-300) continue;
    const double s = (-pa[0] * e[1] + pa[1] * e[0]) / det;
    const double r = (u[0] * pa[1] - u[1] * pa[0]) / det;
    if(s > 0 && r >= 0 && r <= 1 && s < best) { best = s; value = (1 - r) * z[a] + r * z[b]; }
  }
  return std::isfinite(best);
}

// A vertex is a valley point when z is minimal there across the valley (along ±ẽ1).
// A valley exactly midway between two rows of vertices (symmetric meshes) ties: only the
// row on the -ẽ1 side wins, so that one line results, not two or none.
template <class Geometry>
bool is_valley_vertex(const Geometry& g, const std::vector<double>& z, const Valley_frame& f, std::size_t i)
{
  if(!f.valid) return false;
  const double tie = Valley_tuning::z_tie;
  double zp = 0., zm = 0.;
  const bool hp = ring_exit_value(g, z, f, i, 1., zp), hm = ring_exit_value(g, z, f, i, -1., zm);
  if(!hp && !hm) return false;
  if(hp && zp < z[i] - tie) return false;  // lower on the + side
  if(hm && zm <= z[i] + tie) return false; // lower or tied on the - side
  return hm || zp > z[i] + tie;            // on the border, strictly lower than the inside
}

inline bool is_ring_minimum(const Valley_roi& t, const std::vector<double>& z, std::size_t i)
{
  bool strict = false;
  for(std::size_t j : t.neighbours(i)) {
    if(z[j] < z[i]) return false;
    strict = strict || z[j] > z[i];
  }
  return strict;
}

// How much an edge direction goes across the valley, judged at the endpoints whose
// Hessian is anisotropic (at a junction ẽ1 is arbitrary and says nothing).
inline double across_valley(const Vec3& unit_edge, const Valley_frame& fi, const Valley_frame& fj)
{
  double across = 0.;
  for(const Valley_frame* f : {&fi, &fj})
    if(f->lambda1 - f->lambda2 > Valley_tuning::min_anisotropy_ratio * (std::abs(f->lambda1) + std::abs(f->lambda2)))
      across = (std::max)(across, std::abs(unit_edge.dot(f->e1)));
  return across;
}

// Vertex-based tracing: mesh edges between two valley vertices, running along the valley;
// in a triangle whose three edges qualify, the edge most across the valley is dropped.
template <class Geometry>
void trace_vertex_valleys(Valley_graph& vg, const Geometry& g, const Valley_roi& t,
                          const std::vector<double>& z)
{
  const double max_across = Valley_tuning::max_across_cosine;
  std::vector<char> valley(t.vertices.size(), 0); // of each ROI vertex
  for(std::size_t a = 0; a < t.vertices.size(); ++a) {
    const std::size_t i = t.vertices[a];
    // a minimum over the whole 1-ring (where valleys cross, ẽ1 says nothing) is one too
    valley[a] = t.frames[a].valid && (is_valley_vertex(g, z, t.frames[a], i) || is_ring_minimum(t, z, i));
    if(valley[a]) vertex_node(vg, g, t, z, i); // isolated valley vertices are kept for bridging
  }
  auto is_valley = [&](std::size_t i) { return bool(valley[t.local[i]]); };
  std::vector<double> across(t.number_of_edge_indices(), 2.);
  t.for_each_edge([&](std::size_t e, std::size_t i, std::size_t j) {
    if(is_valley(i) && is_valley(j))
      across[e] = across_valley((g.point(j) - g.point(i)).normalized(), t.frame(i), t.frame(j));
  });
  for(std::size_t f : faces_inside(g, t, is_valley)) { // only these can have three qualifying edges
    const auto& c = g.faces[f];
    std::array<std::size_t, 3> e;
    for(int k = 0; k < 3; ++k) e[k] = t.edge(c[k], c[(k + 1) % 3]);
    if(across[e[0]] < max_across && across[e[1]] < max_across && across[e[2]] < max_across)
      across[*std::max_element(e.begin(), e.end(), [&](std::size_t a, std::size_t b) { return across[a] < across[b]; })] = 2.;
  }
  t.for_each_edge([&](std::size_t e, std::size_t i, std::size_t j) {
    if(across[e] < max_across) vg.add_segment(vertex_node(vg, g, t, z, i), vertex_node(vg, g, t, z, j));
  });
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_VALLEY_TRACING_H
