// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// §4 of the paper: feature lines as the valley lines of the canyon function z inside the
// ROI z < ϵ. Stages, each in its own function below:
//   fit_valley_frame     (4.1)-(4.2) quadratic fit, eigen-decomposition, μ1 ← μ1/(2λ1)
//   edge_valley_point    (4.3)-(4.4) edge tests and the linear / nearest interpolation
//   trace_edge_valleys   segments per triangle (2 points: a segment, 3: through the centroid)
//   trace_vertex_valleys valley points snapped to vertices that are minima of z across the valley
//   bridge_gaps, prune_spurs   connection of the dashed lines the literal tests give (DESIGN §4.8)
//   chain_polylines, saliency  polylines split at junctions, closed loops, T(C) filter
// All lengths are measured in mean edge lengths h, so results do not depend on the units.
// Only the ROI is visited (Valley_roi): on a big mesh it is a few % of the vertices.

#ifndef CGAL_FEATURE_LINES_INTERNAL_VALLEY_EXTRACTION_H
#define CGAL_FEATURE_LINES_INTERNAL_VALLEY_EXTRACTION_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/parallel.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

struct Valley_options
{
  double roi_threshold = 0.15;     // ϵ of §4.4: the ROI is z < ϵ
  double saliency_threshold = 5.;  // T(C) in mean edge lengths; 0 keeps every line
  bool nearest_interpolation = false;
  bool snap_to_vertices = true;    // vertex-based tracing instead of the edge tests (4.3)-(4.4)
  double gap_bridging = 2.5;       // longest bridged gap, in mean edge lengths; 0: off
  double spur_length = 2.;         // dangling branches shorter than this are removed; 0: off
  // Contrast filter (k; 0: off): a line is dropped when the normal jump across it is below
  // min(45°, k × the noise floor), the floor being the median dihedral angle of the input's edges.
  // On noisy coarse CAD meshes the refined mesh turns noisy edges into lines as long as the creases
  // (the T(C) filter cannot tell them apart); their normal jump is lower. 0 here, 1 in
  // detect_feature_lines with Measure::NORMALS (see default_contrast_threshold).
  double contrast_threshold = 0.;
  double noise_floor = -1.;        // that median, in radians; < 0: of the mesh the lines are traced on
};

// Default of `contrast_threshold` in detect_feature_lines with the normals measure; chosen on the quality benchmark.
constexpr double default_contrast_threshold = 1.;

inline void check_valley_options(const Valley_options& o, const char* function)
{
  auto check = [&](double x, const char* name) {
    if(!(x >= 0) || !std::isfinite(x))
      throw std::invalid_argument(std::string("CGAL::Feature_lines::") + function + ": `" + name +
                                  "` must be a finite number >= 0, got " + std::to_string(x));
  };
  check(o.roi_threshold, "roi_threshold");
  check(o.saliency_threshold, "saliency_threshold");
  check(o.gap_bridging, "gap_bridging");
  check(o.spur_length, "spur_length");
  check(o.contrast_threshold, "contrast_threshold");
}

// ---- (4.1)-(4.2): quadratic fit in the tangent frame ----------------------------------

struct Valley_frame
{
  bool valid = false;   // fitted and λ1 > 0: a candidate valley vertex
  double lambda1 = 0., lambda2 = 0.;
  double mu1 = 0.;      // μ1/(2λ1), in mean edge lengths: the minimum across is at v - μ1 ẽ1
  Vec3 e1 = Vec3::Zero(); // ẽ1, the direction across the valley
  Vec3 along = Vec3::Zero(); // ẽ2 = n × ẽ1, along the valley; 0 unless valid
  Vec3 t1 = Vec3::Zero(), t2 = Vec3::Zero(); // the tangent frame {e1, e2} of the fit
};

// ---- the ROI and its topology ----------------------------------------------------------

struct Index_range
{
  const std::size_t *first, *last;
  const std::size_t* begin() const { return first; }
  const std::size_t* end() const { return last; }
  std::size_t size() const { return std::size_t(last - first); }
};

// The ROI vertices with their sorted 1-rings (compressed rows) and fitted frames. Every stage
// below works on these only, so that the cost follows the ROI, not the mesh; edges between ROI
// vertices are indexed by their position in these rows.
struct Valley_roi
{
  static constexpr std::size_t npos = std::size_t(-1);
  std::vector<std::size_t> vertices;   // the ROI, ascending
  std::vector<std::size_t> local;      // position in `vertices` of each mesh vertex, or npos
  std::vector<std::size_t> ring_begin; // 1-ring of vertices[a]: ring[ring_begin[a] .. ring_begin[a + 1])
  std::vector<std::size_t> ring;
  std::vector<Valley_frame> frames;    // of each ROI vertex
  Valley_frame none;                   // of the other vertices

  bool contains(std::size_t i) const { return local[i] != npos; }
  const Valley_frame& frame(std::size_t i) const { return contains(i) ? frames[local[i]] : none; }
  Index_range neighbours(std::size_t i) const // i in the ROI
  {
    const std::size_t a = local[i];
    return {ring.data() + ring_begin[a], ring.data() + ring_begin[a + 1]};
  }
  // Index of the edge (i, j) between two ROI vertices: where the larger one is in the ring of the smaller.
  std::size_t edge(std::size_t i, std::size_t j) const
  {
    if(i > j) std::swap(i, j);
    const Index_range r = neighbours(i);
    return std::size_t(std::lower_bound(r.begin(), r.end(), j) - ring.data());
  }
  std::size_t number_of_edge_indices() const { return ring.size(); }
  // f(e, i, j) on the edges (i < j) between ROI vertices, in lexicographic order (the order in
  // which nodes and segments are made, so it fixes the output).
  template <class F>
  void for_each_edge(const F& f) const
  {
    for(std::size_t a = 0; a < vertices.size(); ++a)
      for(std::size_t e = ring_begin[a]; e < ring_begin[a + 1]; ++e)
        if(ring[e] > vertices[a] && contains(ring[e])) f(e, vertices[a], ring[e]);
  }
};

// The sorted 1-ring of any mesh vertex, from the faces around it.
template <class Geometry>
void one_ring(const Geometry& g, std::size_t i, std::vector<std::size_t>& r)
{
  r.clear();
  for(std::size_t f : g.vertex_faces[i])
    for(int c = 0; c < 3; ++c)
      if(g.faces[f][c] == i) {
        r.push_back(g.faces[f][(c + 1) % 3]);
        r.push_back(g.faces[f][(c + 2) % 3]);
      }
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
}

template <class Geometry>
Valley_roi valley_roi(const Geometry& g, const std::vector<double>& z, double roi_threshold)
{
  Valley_roi t;
  t.local.assign(g.number_of_vertices(), Valley_roi::npos);
  for(std::size_t i = 0; i < z.size(); ++i)
    if(z[i] < roi_threshold) { // §4.4
      t.local[i] = t.vertices.size();
      t.vertices.push_back(i);
    }
  t.ring_begin.reserve(t.vertices.size() + 1);
  t.ring_begin.push_back(0);
  std::vector<std::size_t> r;
  for(std::size_t i : t.vertices) {
    one_ring(g, i, r);
    t.ring.insert(t.ring.end(), r.begin(), r.end());
    t.ring_begin.push_back(t.ring.size());
  }
  return t;
}

// The faces whose three corners pass `inside` (a test on ROI vertices), ascending.
template <class Geometry, class Inside>
std::vector<std::size_t> faces_inside(const Geometry& g, const Valley_roi& t, const Inside& inside)
{
  std::vector<std::size_t> faces;
  auto in = [&](std::size_t i) { return t.contains(i) && inside(i); };
  for(std::size_t i : t.vertices)
    if(inside(i))
      for(std::size_t f : g.vertex_faces[i]) {
        const auto& c = g.faces[f];
        if(i == (std::min)({c[0], c[1], c[2]}) && in(c[0]) && in(c[1]) && in(c[2])) faces.push_back(f);
      }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

// 1-ring and 2-ring of ROI vertex i, sorted.
template <class Geometry>
std::vector<std::size_t> two_ring(const Geometry& g, const Valley_roi& t, std::size_t i)
{
  std::vector<std::size_t> r, rj;
  for(std::size_t j : t.neighbours(i)) {
    r.push_back(j);
    one_ring(g, j, rj); // j may be outside the ROI
    for(std::size_t k : rj) if(k != i) r.push_back(k);
  }
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  return r;
}

// Least squares (4.1) over `ring`; false if the 5x5 normal system is rank-deficient.
template <class Geometry, class Ring>
bool fit_quadratic(const Geometry& g, const std::vector<double>& z, std::size_t i,
                   const Ring& ring, const Vec3& t1, const Vec3& t2,
                   double h, Eigen::Matrix<double, 5, 1>& a)
{
  if(ring.size() < 5) return false;
  Eigen::MatrixXd m(ring.size(), 5);
  Eigen::VectorXd rhs(ring.size());
  Eigen::Index r = 0;
  for(std::size_t j : ring) {
    const Vec3 d = (g.point(j) - g.point(i)) / h; // ξ, η in mean edge lengths
    const double xi = d.dot(t1), eta = d.dot(t2);
    m.row(r) << xi * xi, 2 * xi * eta, eta * eta, xi, eta;
    rhs[r++] = z[j] - z[i]; // z̄_j = z_j - z_i
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  qr.setThreshold(1e-8);
  if(qr.rank() < 5) return false;
  a = qr.solve(rhs);
  return a.allFinite();
}

template <class Geometry>
Valley_frame fit_valley_frame(const Geometry& g, const Valley_roi& t, const std::vector<double>& z,
                              std::size_t i, double h)
{
  Valley_frame f;
  const Vec3 n = g.vertex_normal(i);
  if(n.squaredNorm() < 0.5) return f; // no normal, no tangent plane
  const Vec3 axis = std::abs(n[0]) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  f.t1 = n.cross(axis).normalized();
  f.t2 = n.cross(f.t1);
  Eigen::Matrix<double, 5, 1> a;
  // 1-ring first; the 2-ring where the 1-ring is too small or degenerate (DESIGN §4.9).
  if(!fit_quadratic(g, z, i, t.neighbours(i), f.t1, f.t2, h, a) &&
     !fit_quadratic(g, z, i, two_ring(g, t, i), f.t1, f.t2, h, a))
    return f;
  Eigen::Matrix2d A;
  A << a[0], a[1], a[1], a[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(A); // ascending eigenvalues
  f.lambda1 = eig.eigenvalues()[1];
  f.lambda2 = eig.eigenvalues()[0];
  const Eigen::Vector2d u1 = eig.eigenvectors().col(1); // μ2 (along u2) is not needed
  double mu1 = u1.dot(Eigen::Vector2d(a[3], a[4])); // (μ1 μ2) = (u1 u2)^-1 (a1 a2), U orthonormal
  f.e1 = u1[0] * f.t1 + u1[1] * f.t2;
  // A fixed generic reference orients ẽ1 (and μ1 with it) the same way at neighbouring
  // vertices; the edge tests still flip per edge, the vertex tracing uses it to break ties.
  if(f.e1.dot(Vec3(0.8017837, 0.5345225, 0.2672612)) < 0) { f.e1 = -f.e1; mu1 = -mu1; }
  // λ1 ≈ 0 means no valley across (and μ1/(2λ1) would blow up): not a candidate.
  const double lambda_min = 1e-6;
  if(!(f.lambda1 > lambda_min)) return f;
  f.mu1 = mu1 / (2 * f.lambda1); // μ1 ← μ1/(2λ1)
  f.valid = std::isfinite(f.mu1);
  if(f.valid) f.along = n.cross(f.e1);
  return f;
}

// ---- the valley graph: points on the surface joined by segments ------------------------

struct Valley_graph
{
  struct Node
  {
    Vec3 point;                         // input coordinates
    double z;                           // z interpolated at the point, for T(C)
    std::array<std::size_t, 3> support; // the mesh vertices of the edge, face or vertex it lies on
    int support_size;
    Vec3 along;                         // valley direction where known (for bridging), else 0
  };
  std::vector<Node> nodes;
  std::vector<std::vector<std::size_t> > adjacency;
  std::map<std::array<std::size_t, 3>, std::size_t> node_of_key; // (kind, a, b)

  std::size_t node(const std::array<std::size_t, 3>& key, const Node& n)
  {
    auto it = node_of_key.find(key);
    if(it != node_of_key.end()) return it->second;
    nodes.push_back(n);
    adjacency.emplace_back();
    return node_of_key[key] = nodes.size() - 1;
  }
  bool has_segment(std::size_t a, std::size_t b) const
  {
    return std::find(adjacency[a].begin(), adjacency[a].end(), b) != adjacency[a].end();
  }
  // No zero-length and no duplicate segments, by construction.
  void add_segment(std::size_t a, std::size_t b)
  {
    if(a == b || has_segment(a, b) || (nodes[a].point - nodes[b].point).squaredNorm() == 0.) return;
    adjacency[a].push_back(b);
    adjacency[b].push_back(a);
  }
  void remove_segment(std::size_t a, std::size_t b)
  {
    adjacency[a].erase(std::remove(adjacency[a].begin(), adjacency[a].end(), b), adjacency[a].end());
    adjacency[b].erase(std::remove(adjacency[b].begin(), adjacency[b].end(), a), adjacency[b].end());
  }
  std::size_t degree(std::size_t a) const { return adjacency[a].size(); }
};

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
  const double tie = 1e-9;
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
    if(f->lambda1 - f->lambda2 > 0.3 * (std::abs(f->lambda1) + std::abs(f->lambda2)))
      across = (std::max)(across, std::abs(unit_edge.dot(f->e1)));
  return across;
}

// Vertex-based tracing: mesh edges between two valley vertices, running along the valley;
// in a triangle whose three edges qualify, the edge most across the valley is dropped.
template <class Geometry>
void trace_vertex_valleys(Valley_graph& vg, const Geometry& g, const Valley_roi& t,
                          const std::vector<double>& z)
{
  const double max_across = 0.9; // the edge is more than ~26° away from the across direction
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

// Whether b is reachable from a in at most `depth` segments without the segment (a, b).
inline bool short_detour(const Valley_graph& vg, std::size_t a, std::size_t b, int depth)
{
  std::vector<std::size_t> front{a}, seen{a};
  for(int d = 0; d < depth; ++d) {
    std::vector<std::size_t> next;
    for(std::size_t u : front)
      for(std::size_t w : vg.adjacency[u]) {
        if(u == a && w == b) continue;
        if(w == b) return true;
        if(std::find(seen.begin(), seen.end(), w) == seen.end()) { seen.push_back(w); next.push_back(w); }
      }
    front.swap(next);
  }
  return false;
}

// Where valley points form a band two vertices wide, their segments make small cycles
// (a ladder); breaking each cycle of at most 5 segments at its highest-z segment leaves
// the path along the valley bottom, and the rungs become spurs.
inline void break_small_cycles(Valley_graph& vg)
{
  std::vector<std::pair<double, std::pair<std::size_t, std::size_t> > > segs;
  for(std::size_t a = 0; a < vg.nodes.size(); ++a)
    for(std::size_t b : vg.adjacency[a]) if(a < b) segs.push_back({vg.nodes[a].z + vg.nodes[b].z, {a, b}});
  std::sort(segs.begin(), segs.end(), [](const auto& x, const auto& y) { return x > y; });
  for(const auto& s : segs)
    if(short_detour(vg, s.second.first, s.second.second, 4)) vg.remove_segment(s.second.first, s.second.second);
}

// ---- polylines: chains of segments between junctions and free ends ---------------------

// Node sequences; a cycle repeats its first node at the end (front()==back()).
inline std::vector<std::vector<std::size_t> > chain_polylines(const Valley_graph& vg)
{
  std::vector<std::vector<std::size_t> > chains;
  std::map<std::pair<std::size_t, std::size_t>, char> used;
  auto take = [&](std::size_t a, std::size_t b) { return used.emplace(std::minmax(a, b), 1).second; };
  auto walk = [&](std::size_t start, std::size_t next) {
    std::vector<std::size_t> c{start};
    std::size_t prev = start, cur = next;
    while(true) {
      c.push_back(cur);
      if(vg.degree(cur) != 2 || cur == start) break;
      const std::size_t nxt = vg.adjacency[cur][0] == prev ? vg.adjacency[cur][1] : vg.adjacency[cur][0];
      if(!take(cur, nxt)) break;
      prev = cur;
      cur = nxt;
    }
    chains.push_back(c);
  };
  for(std::size_t a = 0; a < vg.nodes.size(); ++a) // chains end at free ends and junctions
    if(vg.degree(a) != 2)
      for(std::size_t b : vg.adjacency[a]) if(take(a, b)) walk(a, b);
  for(std::size_t a = 0; a < vg.nodes.size(); ++a) // what is left are closed loops
    for(std::size_t b : vg.adjacency[a]) if(take(a, b)) walk(a, b);
  return chains;
}

inline double chain_length(const Valley_graph& vg, const std::vector<std::size_t>& c)
{
  double l = 0.;
  for(std::size_t k = 0; k + 1 < c.size(); ++k) l += (vg.nodes[c[k + 1]].point - vg.nodes[c[k]].point).norm();
  return l;
}

// T(C) = Σ |v_{i+1} - v_i| / (1 + (z_i + z_{i+1})/2), in mean edge lengths h (§4.3).
inline double saliency(const Valley_graph& vg, const std::vector<std::size_t>& c, double h)
{
  double s = 0.;
  for(std::size_t k = 0; k + 1 < c.size(); ++k) {
    const auto &a = vg.nodes[c[k]], &b = vg.nodes[c[k + 1]];
    s += (b.point - a.point).norm() / (1. + 0.5 * (a.z + b.z));
  }
  return s / h;
}

// ---- connection ------------------------------------------------------------------------

struct Union_find
{
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t a) { while(parent[a] != a) a = parent[a] = parent[parent[a]]; return a; }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

// Outward direction at free end `a`, from a node up to two segments back along the line.
inline Vec3 end_direction(const Valley_graph& vg, std::size_t a)
{
  std::size_t prev = a, cur = vg.adjacency[a][0];
  if(vg.degree(cur) == 2) {
    const std::size_t nxt = vg.adjacency[cur][0] == prev ? vg.adjacency[cur][1] : vg.adjacency[cur][0];
    cur = nxt;
  }
  const Vec3 d = vg.nodes[a].point - vg.nodes[cur].point;
  return d.norm() > 0 ? Vec3(d.normalized()) : d;
}

// The node of another line closest to the inside of segment [a, b], if closer than `tol`; else -1.
inline long line_crossed(const Valley_graph& vg, Union_find& comp, const std::vector<std::size_t>& near_nodes,
                         std::size_t a, std::size_t b, double tol)
{
  const Vec3 pa = vg.nodes[a].point, ab = vg.nodes[b].point - pa;
  long best = -1;
  double best_d = tol;
  for(std::size_t n : near_nodes) {
    if(vg.degree(n) < 2 || comp.find(n) == comp.find(a) || comp.find(n) == comp.find(b)) continue;
    const double s = (vg.nodes[n].point - pa).dot(ab) / ab.squaredNorm();
    const double d = (vg.nodes[n].point - (pa + s * ab)).norm();
    if(s > 0.1 && s < 0.9 && d < best_d) { best_d = d; best = long(n); }
  }
  return best;
}

// Whether a bridge leaving node `a` in the unit direction `w` continues the line at `a`:
// within 60° of its end direction, or of the valley direction at an isolated point.
inline bool continues_line(const Valley_graph& vg, std::size_t a, const Vec3& w)
{
  const double cos_cone = 0.5;
  if(vg.degree(a) == 1) return end_direction(vg, a).dot(w) >= cos_cone;
  const Vec3& along = vg.nodes[a].along;
  return vg.degree(a) == 0 && (along.squaredNorm() == 0. || std::abs(along.dot(w)) >= cos_cone * along.norm());
}

// Nodes lying on ROI vertices at most `rings` rings away from the support of node `a`.
inline std::vector<std::size_t> nodes_near(const Valley_graph& vg, const Valley_roi& t,
                                    const std::vector<std::vector<std::size_t> >& nodes_at,
                                    std::size_t a, int rings)
{
  std::vector<std::size_t> front(vg.nodes[a].support.begin(), vg.nodes[a].support.begin() + vg.nodes[a].support_size);
  std::vector<std::size_t> visited(front), near;
  for(int r = 0; r <= rings && !front.empty(); ++r) {
    std::vector<std::size_t> next;
    for(std::size_t v : front) {
      near.insert(near.end(), nodes_at[t.local[v]].begin(), nodes_at[t.local[v]].end());
      for(std::size_t w : t.neighbours(v))
        if(t.contains(w) && std::find(visited.begin(), visited.end(), w) == visited.end()) { visited.push_back(w); next.push_back(w); }
    }
    front.swap(next);
  }
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  return near;
}

// Joins line ends (free ends and isolated valley points) to a node ahead of them, across at
// most `gap` mean edge lengths of ROI: first end to end (the shortest first), then end to a
// line (a T-junction). Within one line only the closing of a long loop is allowed.
inline void bridge_gaps(Valley_graph& vg, const Valley_roi& t, double gap, double h)
{
  if(gap <= 0) return;
  const double max_dist = gap * h;
  const int rings = int(std::ceil(gap)) + 1;
  std::vector<std::vector<std::size_t> > nodes_at(t.vertices.size()); // of each ROI vertex
  for(std::size_t n = 0; n < vg.nodes.size(); ++n) // the supports are ROI vertices
    for(int k = 0; k < vg.nodes[n].support_size; ++k) nodes_at[t.local[vg.nodes[n].support[k]]].push_back(n);
  Union_find comp(vg.nodes.size());
  for(std::size_t a = 0; a < vg.nodes.size(); ++a) for(std::size_t b : vg.adjacency[a]) comp.unite(a, b);

  struct Candidate { bool to_line; double dist; std::size_t a, b; };
  std::vector<Candidate> cand;
  std::map<std::size_t, std::vector<std::size_t> > near_end;
  for(std::size_t a = 0; a < vg.nodes.size(); ++a) {
    if(vg.degree(a) > 1) continue;
    near_end[a] = nodes_near(vg, t, nodes_at, a, rings);
    for(std::size_t b : near_end[a]) {
      const double dist = (vg.nodes[b].point - vg.nodes[a].point).norm();
      if(b == a || vg.has_segment(a, b) || dist == 0. || dist > max_dist) continue;
      if(vg.degree(b) <= 1 && b < a) continue; // each pair of ends once
      cand.push_back({vg.degree(b) > 1, dist, a, b});
    }
  }
  std::sort(cand.begin(), cand.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.to_line, x.dist, x.a, x.b) < std::tie(y.to_line, y.dist, y.a, y.b);
  });
  for(const Candidate& c : cand) {
    if(vg.degree(c.a) > 1 || (!c.to_line && vg.degree(c.b) > 1)) continue;
    const Vec3 w = (vg.nodes[c.b].point - vg.nodes[c.a].point) / c.dist;
    if(!continues_line(vg, c.a, w) || (!c.to_line && !continues_line(vg, c.b, -w))) continue;
    // within one line, only the closing of a loop, never a shortcut making a small cycle
    if(comp.find(c.a) == comp.find(c.b) && (c.to_line || short_detour(vg, c.a, c.b, 4 * rings + 4))) continue;
    // A bridge across another line goes through it: crossing lines meet at a junction.
    const long via = line_crossed(vg, comp, near_end[c.a], c.a, c.b, 0.75 * h);
    if(via >= 0) {
      vg.add_segment(c.a, std::size_t(via));
      vg.add_segment(std::size_t(via), c.b);
      comp.unite(c.a, std::size_t(via));
    } else vg.add_segment(c.a, c.b);
    comp.unite(c.a, c.b);
  }
}

// Vertex tracing: two lines that pass through the two ends of one mesh edge touch (typically
// where valleys cross without a valley point at the crossing); the shortest such edge joins them.
inline void join_touching_lines(Valley_graph& vg, const Valley_roi& t)
{
  Union_find comp(vg.nodes.size());
  for(std::size_t a = 0; a < vg.nodes.size(); ++a) for(std::size_t b : vg.adjacency[a]) comp.unite(a, b);
  std::vector<std::pair<double, std::pair<std::size_t, std::size_t> > > links;
  t.for_each_edge([&](std::size_t, std::size_t i, std::size_t j) {
    const auto ia = vg.node_of_key.find({0, i, i}), ib = vg.node_of_key.find({0, j, j});
    if(ia == vg.node_of_key.end() || ib == vg.node_of_key.end()) return;
    const std::size_t a = ia->second, b = ib->second;
    if(vg.degree(a) > 0 && vg.degree(b) > 0 && comp.find(a) != comp.find(b))
      links.push_back({(vg.nodes[a].point - vg.nodes[b].point).norm(), {a, b}});
  });
  std::sort(links.begin(), links.end());
  for(const auto& l : links)
    if(comp.find(l.second.first) != comp.find(l.second.second)) {
      vg.add_segment(l.second.first, l.second.second);
      comp.unite(l.second.first, l.second.second);
    }
}

// A chain shorter than `spur` between two junctions is one junction seen twice: it is
// contracted into its end of lower z, so that crossing lines share one endpoint.
inline void contract_short_links(Valley_graph& vg, double spur, double h)
{
  if(spur <= 0) return;
  for(const auto& c : chain_polylines(vg)) {
    const std::size_t a = c.front(), b = c.back();
    if(a == b || vg.degree(a) < 3 || vg.degree(b) < 3 || chain_length(vg, c) >= spur * h) continue;
    bool intact = true; // an earlier contraction may have changed this chain
    for(std::size_t k = 0; k + 1 < c.size(); ++k) intact = intact && vg.has_segment(c[k], c[k + 1]);
    if(!intact) continue;
    const std::size_t keep = vg.nodes[a].z <= vg.nodes[b].z ? a : b, gone = keep == a ? b : a;
    for(std::size_t k = 0; k + 1 < c.size(); ++k) vg.remove_segment(c[k], c[k + 1]);
    const std::vector<std::size_t> moved = vg.adjacency[gone];
    for(std::size_t n : moved) { vg.remove_segment(gone, n); vg.add_segment(keep, n); }
  }
}

// Removes dangling branches (free end to junction) shorter than `spur` mean edge lengths.
inline void prune_spurs(Valley_graph& vg, double spur, double h)
{
  if(spur <= 0) return;
  for(int pass = 0; pass < 8; ++pass) {
    std::vector<std::pair<double, std::vector<std::size_t> > > spurs;
    for(auto& c : chain_polylines(vg)) {
      if(vg.degree(c.front()) != 1) std::reverse(c.begin(), c.end()); // free end first
      if(vg.degree(c.front()) != 1 || vg.degree(c.back()) < 3) continue;
      const double l = chain_length(vg, c);
      if(l < spur * h) spurs.emplace_back(l, c);
    }
    if(spurs.empty()) break;
    // the shortest first, and one per junction and pass, so that a fork keeps one prong
    std::sort(spurs.begin(), spurs.end());
    std::vector<std::size_t> junctions;
    for(const auto& s : spurs) {
      if(std::find(junctions.begin(), junctions.end(), s.second.back()) != junctions.end()) continue;
      junctions.push_back(s.second.back());
      for(std::size_t k = 0; k + 1 < s.second.size(); ++k) vg.remove_segment(s.second[k], s.second[k + 1]);
    }
  }
}

// ---- corners ----------------------------------------------------------------------------

// Splits chain `c` where it turns by more than 70° (a corner where two creases meet, e.g. when
// the third crease of a cube corner has a gap there): the turn at a node is measured between
// the chords to the points 4 and 8 mean edge lengths before and after it (above the limit at both),
// so that the zigzag of a line along mesh edges or through noise does not count; of consecutive
// nodes above the limit the sharpest is taken. On the quality benchmark: the clean irregular cube
// gives 12 lines for its 12 edges (11 without), a noisy sphere contour still 1 line.
inline std::vector<std::vector<std::size_t> > split_at_corners(const Valley_graph& vg, const std::vector<std::size_t>& c,
                                                               double h)
{
  const bool closed = c.size() > 3 && c.front() == c.back();
  const std::size_t n = closed ? c.size() - 1 : c.size(); // distinct nodes
  auto point = [&](std::ptrdiff_t k) -> const Vec3& {
    return vg.nodes[c[std::size_t(closed ? (k % std::ptrdiff_t(n) + std::ptrdiff_t(n)) % std::ptrdiff_t(n) : k)]].point;
  };
  // Index reached by walking from k (direction step) until the arc is `length` long (on a loop it may
  // be negative or past the end: point() wraps it); `none` past an open end.
  const std::ptrdiff_t none = std::numeric_limits<std::ptrdiff_t>::min();
  auto walk = [&](std::ptrdiff_t k, std::ptrdiff_t step, double length) {
    double arc = 0.;
    for(std::ptrdiff_t j = k; std::size_t(std::abs(j - k)) < n; j += step) {
      const std::ptrdiff_t next = j + step;
      if(!closed && (next < 0 || next >= std::ptrdiff_t(n))) return none;
      arc += (point(next) - point(j)).norm();
      if(arc >= length) return next;
    }
    return none;
  };
  const double cos_limit = std::cos(70. * CGAL_PI / 180.);
  // Cosine of the turn at k between the chords to the points `length` before and after; 2 if not measured.
  auto turn_at = [&](std::size_t k, double length) {
    const std::ptrdiff_t b = walk(std::ptrdiff_t(k), -1, length), f = walk(std::ptrdiff_t(k), 1, length);
    if(b == none || f == none) return 2.;
    const Vec3 in = point(std::ptrdiff_t(k)) - point(b), out = point(f) - point(std::ptrdiff_t(k));
    const double l = in.norm() * out.norm();
    return l > 0 ? in.dot(out) / l : 2.;
  };
  // A corner turns at both scales, 4 and 8 mean edge lengths; a wiggle of a noisy line only at the first.
  std::vector<double> turn(n, 2.);
  for(std::size_t k = closed ? 0 : 1; k + (closed ? 0 : 1) < n; ++k)
    if((turn[k] = turn_at(k, 4. * h)) < cos_limit) {
      const double wide = turn_at(k, 8. * h); // not measured (2) near the end of a short line: no veto
      if(wide < 2. && wide >= cos_limit) turn[k] = 2.;
    }
  auto sharp = [&](std::size_t k) { return turn[k] < cos_limit; };
  std::vector<std::size_t> corners; // the sharpest node of each run of nodes turning more than 70°
  for(std::size_t k = 0; k < n;) {
    if(!sharp(k)) { ++k; continue; }
    std::size_t best = k;
    for(; k < n && sharp(k); ++k) if(turn[k] < turn[best]) best = k;
    corners.push_back(best);
  }
  if(closed && corners.size() > 1 && sharp(0) && sharp(n - 1)) { // one run across the loop's start
    if(turn[corners.back()] < turn[corners.front()]) corners.front() = corners.back();
    corners.pop_back();
    std::sort(corners.begin(), corners.end());
  }
  if(corners.empty()) return {c};
  std::vector<std::vector<std::size_t> > pieces;
  if(!closed) {
    std::size_t start = 0;
    for(std::size_t k : corners) {
      pieces.emplace_back(c.begin() + std::ptrdiff_t(start), c.begin() + std::ptrdiff_t(k) + 1);
      start = k;
    }
    pieces.emplace_back(c.begin() + std::ptrdiff_t(start), c.end());
    return pieces;
  }
  for(std::size_t i = 0; i < corners.size(); ++i) { // a loop: from each corner to the next
    const std::size_t from = corners[i], to = corners[(i + 1) % corners.size()];
    std::vector<std::size_t> piece{c[from]};
    for(std::size_t k = (from + 1) % n;; k = (k + 1) % n) {
      piece.push_back(c[k]);
      if(k == to) break;
    }
    pieces.push_back(piece);
  }
  return pieces;
}

// ---- contrast: normal jump across a line against the noise floor of the mesh ----------

// The faces of edge (i, j), into `face`: returns their number if at most 2, else 3.
template <class Geometry>
int edge_faces(const Geometry& g, std::size_t i, std::size_t j, std::size_t (&face)[2])
{
  int k = 0;
  for(std::size_t f : g.vertex_faces[i]) {
    const auto& c = g.faces[f];
    if(c[0] != j && c[1] != j && c[2] != j) continue;
    if(k == 2) return 3;
    face[k++] = f;
  }
  return k;
}

// Cosine of the dihedral angle of mesh edge (i, j), in [-1, 1] (1: flat); 1 on a border or non-manifold edge.
template <class Geometry>
double edge_dihedral_cosine(const Geometry& g, std::size_t i, std::size_t j)
{
  std::size_t face[2];
  if(edge_faces(g, i, j, face) != 2) return 1.;
  return (std::max)(-1., (std::min)(1., g.face_normal(face[0]).dot(g.face_normal(face[1]))));
}

// Unsigned dihedral angle of mesh edge (i, j) in radians (0: flat); 0 on a border or non-manifold edge.
template <class Geometry>
double edge_dihedral_angle(const Geometry& g, std::size_t i, std::size_t j)
{
  return std::acos(edge_dihedral_cosine(g, i, j));
}

// The noise floor: the median dihedral angle over the edges of g (about 0 on a clean CAD mesh, whose
// flat parts dominate; tens of degrees under vertex noise). The arc cosine decreases, so the median
// angle is that of the median cosine: one arc cosine, not one per edge. The cosines are computed in
// parallel, each edge from the face where it runs from its lower to its higher index.
template <class Geometry>
double median_dihedral_angle(const Geometry& g)
{
  const std::size_t nf = g.faces.size();
  std::vector<double> c(3 * nf);
  parallel_for_each_index(std::ptrdiff_t(nf), [&](std::ptrdiff_t fi) {
    const auto& t = g.faces[std::size_t(fi)];
    for(int k = 0; k < 3; ++k)
      c[3 * std::size_t(fi) + std::size_t(k)] = t[k] < t[(k + 1) % 3] ? edge_dihedral_cosine(g, t[k], t[(k + 1) % 3])
                                                                       : std::numeric_limits<double>::quiet_NaN();
  });
  c.erase(std::remove_if(c.begin(), c.end(), [](double x) { return std::isnan(x); }), c.end());
  if(c.empty()) return 0.;
  const std::size_t m = c.size() - 1 - c.size() / 2; // the (size / 2)-th smallest angle's cosine, from below
  std::nth_element(c.begin(), c.begin() + std::ptrdiff_t(m), c.end());
  return std::acos(c[m]);
}

// Angle between the mean normals (weighted by vertex area) of the vertices within distance r of
// vertex i on either side of the plane through i normal to the tangent `across` (vertices closer
// than r/8 to it are left out); 0 if a side is empty. Averaging over a disc, not one edge, keeps
// the slivers of CAD meshes, whose normals noise flips, from counting.
struct Disc_walk
{
  std::vector<std::size_t> stamp, front, ring;
  std::size_t tag = 0;
  std::vector<Vec3> normal; // the vertex normals, computed once: the discs overlap
};

template <class Geometry>
double normal_jump(const Geometry& g, std::size_t i, const Vec3& across, double r, Disc_walk& w)
{
  Vec3 side[2] = {Vec3::Zero(), Vec3::Zero()};
  w.front.assign(1, i);
  w.stamp[i] = ++w.tag;
  for(std::size_t k = 0; k < w.front.size(); ++k) {
    const std::size_t v = w.front[k];
    const double s = (g.point(v) - g.point(i)).dot(across);
    if(std::abs(s) > r / 8) side[s > 0] += g.ring_area[v] * w.normal[v];
    one_ring(g, v, w.ring);
    for(std::size_t j : w.ring)
      if(w.stamp[j] != w.tag && (g.point(j) - g.point(i)).squaredNorm() <= r * r) { w.stamp[j] = w.tag; w.front.push_back(j); }
  }
  if(side[0].squaredNorm() == 0. || side[1].squaredNorm() == 0.) return 0.;
  return std::acos((std::max)(-1., (std::min)(1., side[0].normalized().dot(side[1].normalized()))));
}

// Contrast of chain c: the 75th percentile of the normal jump across it at its vertex nodes (a
// high quantile: the jump dips at the corners and ends of a true crease); infinite if none is measured.
template <class Geometry>
double line_contrast(const Geometry& g, const Valley_graph& vg, const std::vector<std::size_t>& c, double r, Disc_walk& w)
{
  std::vector<double> jumps;
  for(std::size_t k = 0; k < c.size(); ++k) {
    const Valley_graph::Node& a = vg.nodes[c[k]];
    if(a.support_size != 1) continue;
    const std::size_t i = a.support[0];
    const Vec3 tangent = vg.nodes[c[(std::min)(k + 1, c.size() - 1)]].point - vg.nodes[c[k > 0 ? k - 1 : 0]].point;
    const Vec3 across = w.normal[i].cross(tangent);
    if(across.squaredNorm() > 0.) jumps.push_back(normal_jump(g, i, across.normalized(), r, w));
  }
  if(jumps.empty()) return std::numeric_limits<double>::infinity();
  const std::size_t q = (std::min)(jumps.size() - 1, jumps.size() * 3 / 4);
  std::nth_element(jumps.begin(), jumps.begin() + std::ptrdiff_t(q), jumps.end());
  return jumps[q];
}

// ---- the whole of §4 -------------------------------------------------------------------

// The chains of vg with T(C) >= `saliency_threshold` that `keep` accepts, re-chained (a junction left
// with two lines becomes an inner point) and split at corners; `h`: the mean edge length of T(C).
template <class Keep>
std::vector<std::vector<Vec3> > filtered_polylines(const Valley_graph& vg, double saliency_threshold, double h,
                                                   const Keep& keep, std::vector<double>* saliency_out = nullptr)
{
  Valley_graph kept = vg;
  for(auto& a : kept.adjacency) a.clear();
  for(const auto& c : chain_polylines(vg))
    if(saliency(vg, c, h) >= saliency_threshold && keep(c))
      for(std::size_t k = 0; k + 1 < c.size(); ++k) kept.add_segment(c[k], c[k + 1]);
  std::vector<std::vector<Vec3> > lines;
  for(const auto& chain : chain_polylines(kept))
    for(const auto& c : split_at_corners(kept, chain, h)) {
      std::vector<Vec3> line;
      for(std::size_t n : c) line.push_back(kept.nodes[n].point);
      lines.push_back(line);
      if(saliency_out) saliency_out->push_back(saliency(kept, c, h));
    }
  return lines;
}

inline void check_canyon_values(const std::vector<double>& z, std::size_t n, const char* function)
{
  if(z.size() != n)
    throw std::invalid_argument(std::string("CGAL::Feature_lines::") + function + ": expected " +
                                std::to_string(n) + " canyon values, got " + std::to_string(z.size()));
  for(std::size_t i = 0; i < n; ++i)
    if(!std::isfinite(z[i]))
      throw std::invalid_argument(std::string("CGAL::Feature_lines::") + function +
                                  ": the canyon function z is NaN or infinite at vertex " + std::to_string(i));
}

/// Valley polylines of `z` (one value per contiguous vertex index), in input coordinates;
/// a closed polyline has front()==back(). `saliency` (optional) receives T(C) of each line.
template <class TriangleMesh>
std::vector<std::vector<Vec3> > extract_valley_polylines(const Discrete_geometry<TriangleMesh>& g,
                                                         const std::vector<double>& z, const Valley_options& o,
                                                         std::vector<double>* saliency_out = nullptr)
{
  check_valley_options(o, "extract_valley_lines");
  check_canyon_values(z, g.number_of_vertices(), "extract_valley_lines");
  const double h = g.mean_edge_length;         // input units
  const double h_fit = g.mean_edge_length * g.scale; // the same length in g.point() units
  if(g.faces.empty() || !(h > 0)) return {};

  Valley_roi t = valley_roi(g, z, o.roi_threshold);
  t.frames.resize(t.vertices.size());
  // each fit reads the mesh and writes its own frame: the same with any number of threads
  parallel_for_each_index(std::ptrdiff_t(t.vertices.size()), [&](std::ptrdiff_t a) {
    t.frames[std::size_t(a)] = fit_valley_frame(g, t, z, t.vertices[std::size_t(a)], h_fit);
  });

  Valley_graph vg;
  if(o.snap_to_vertices) {
    trace_vertex_valleys(vg, g, t, z);
    if(o.spur_length > 0) break_small_cycles(vg); // the spurs it leaves need pruning
  } else trace_edge_valleys(vg, g, t, z, o.nearest_interpolation);
  prune_spurs(vg, o.spur_length, h); // first, so that spur ends attract no bridges
  bridge_gaps(vg, t, o.gap_bridging, h);
  if(o.snap_to_vertices && o.gap_bridging > 0) join_touching_lines(vg, t);
  prune_spurs(vg, o.spur_length, h);
  contract_short_links(vg, o.spur_length, h);

  // Contrast filter: the threshold is k × the noise floor, at most 45° (a crease of 45° or more is
  // kept whatever the noise), and none below a floor of 10° (a clean mesh: its weak lines are real).
  double min_contrast = 0.;
  if(o.contrast_threshold > 0) {
    const double floor = o.noise_floor >= 0 ? o.noise_floor : median_dihedral_angle(g);
    if(floor >= 10. * CGAL_PI / 180.) min_contrast = (std::min)(45. * CGAL_PI / 180., o.contrast_threshold * floor);
  }
  Disc_walk walk;
  if(min_contrast > 0) {
    walk.stamp.assign(g.number_of_vertices(), 0);
    walk.normal = g.vertex_normals();
  }
  const double contrast_radius = 4. * h_fit; // in mean edge lengths of g
  return filtered_polylines(vg, o.saliency_threshold, h, [&](const std::vector<std::size_t>& c) {
    return min_contrast <= 0 || line_contrast(g, vg, c, contrast_radius, walk) >= min_contrast;
  }, saliency_out);
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_VALLEY_EXTRACTION_H
