// Line-quality scoring against ground truth, crease ground truth, vertex noise and the
// detect_sharp_edges baseline, for the tests and the quality benchmark (issue 5).
//
// Polylines are std::vector<std::vector<Point>> with Point = Epick::Point_3; a polyline is closed
// when front() == back(). Meshes are any CGAL FaceListGraph with a vertex_point map whose points
// have x(), y(), z() (tested with CGAL::Surface_mesh<Epick::Point_3>).
//
// Vertex indices used by the chains below are positions in the iteration order of vertices(tm).
// A copy of a mesh (Surface_mesh copy, or add_gaussian_noise on a copy) keeps that order, which
// is what lets carry_polylines() move the clean truth onto the noisy positions.
#ifndef FEATURE_LINES_TEST_QUALITY_METRICS_H
#define FEATURE_LINES_TEST_QUALITY_METRICS_H

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace quality {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef std::vector<Point> Polyline;
typedef std::vector<Polyline> Polylines;

// A chain of mesh vertices, by index in vertices(tm) order; closed when front() == back().
typedef std::vector<std::size_t> Vertex_chain;
typedef std::vector<Vertex_chain> Vertex_chains;
typedef std::pair<std::size_t, std::size_t> Vertex_pair;

inline bool is_closed(const Polyline& p) { return p.size() > 2 && p.front() == p.back(); }

inline double length(const Polyline& p)
{
  double l = 0.;
  for(std::size_t i = 1; i < p.size(); ++i) l += std::sqrt(CGAL::squared_distance(p[i - 1], p[i]));
  return l;
}

inline double total_length(const Polylines& ps)
{
  double l = 0.;
  for(const Polyline& p : ps) l += length(p);
  return l;
}

// ---------------------------------------------------------------------------------------------
// Resampling

// Samples a polyline at equal arc-length spacing, both endpoints included. The spacing is
// L / ceil(L / step), so it is at most `step` and every part of the curve weighs the same in the
// scores (a fixed `step` with a short last interval would over-weight curve ends).
inline Polyline resample(const Polyline& p, double step)
{
  if(p.size() < 2) return p;
  const double l = length(p);
  if(l == 0.) return Polyline(1, p.front());
  const std::size_t n = (std::max)(std::size_t(1), std::size_t(std::ceil(l / step)));
  const double spacing = l / double(n);
  Polyline out;
  out.reserve(n + 1);
  out.push_back(p.front());
  std::size_t seg = 1;
  double seg_start = 0.;  // arc length at p[seg - 1]
  for(std::size_t k = 1; k < n; ++k) {
    const double s = spacing * double(k);
    double seg_len = std::sqrt(CGAL::squared_distance(p[seg - 1], p[seg]));
    while(seg_start + seg_len < s && seg + 1 < p.size()) {
      seg_start += seg_len;
      ++seg;
      seg_len = std::sqrt(CGAL::squared_distance(p[seg - 1], p[seg]));
    }
    const double t = seg_len > 0. ? (std::min)(1., (s - seg_start) / seg_len) : 0.;
    out.push_back(p[seg - 1] + t * (p[seg] - p[seg - 1]));
  }
  out.push_back(p.back());
  return out;
}

inline Polylines resample(const Polylines& ps, double step)
{
  Polylines out;
  out.reserve(ps.size());
  for(const Polyline& p : ps) out.push_back(resample(p, step));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Distances to a set of polylines

// Nearest-segment queries on an AABB tree; the polyline owning each segment is remembered so
// that fragmentation can ask "near which truth polyline?".
class Polyline_distance
{
  typedef std::vector<K::Segment_3>::const_iterator Iterator;
  typedef CGAL::AABB_segment_primitive<K, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

public:
  explicit Polyline_distance(const Polylines& ps)
  {
    for(std::size_t i = 0; i < ps.size(); ++i) {
      // A one-point polyline becomes a degenerate segment so that it still counts.
      if(ps[i].size() == 1) add(ps[i][0], ps[i][0], i);
      for(std::size_t j = 1; j < ps[i].size(); ++j) add(ps[i][j - 1], ps[i][j], i);
    }
    if(!segments_.empty()) {
      tree_.insert(segments_.cbegin(), segments_.cend());
      tree_.accelerate_distance_queries();
    }
  }

  // The tree holds iterators into segments_: no copies.
  Polyline_distance(const Polyline_distance&) = delete;
  Polyline_distance& operator=(const Polyline_distance&) = delete;

  bool empty() const { return segments_.empty(); }

  // Distance to the nearest segment and the index of its polyline; infinity and -1 when empty.
  std::pair<double, std::ptrdiff_t> nearest(const Point& q) const
  {
    if(empty()) return {std::numeric_limits<double>::infinity(), -1};
    const auto hit = tree_.closest_point_and_primitive(q);
    const std::size_t seg = std::size_t(hit.second - segments_.cbegin());
    return {std::sqrt(CGAL::squared_distance(q, hit.first)), std::ptrdiff_t(owner_[seg])};
  }

private:
  void add(const Point& a, const Point& b, std::size_t owner)
  {
    segments_.emplace_back(a, b);
    owner_.push_back(owner);
  }

  std::vector<K::Segment_3> segments_;
  std::vector<std::size_t> owner_;
  Tree tree_;
};

// ---------------------------------------------------------------------------------------------
// Scores

struct Scores
{
  double precision = 0.;          // share of predicted samples within tau of the truth
  double recall = 0.;             // share of truth samples within tau of the prediction
  double f1 = 0.;
  double chamfer = 0.;            // (chamfer_predicted + chamfer_truth) / 2
  double chamfer_predicted = 0.;  // mean distance predicted sample -> truth curves
  double chamfer_truth = 0.;      // mean distance truth sample -> predicted curves
  std::size_t predicted_polylines = 0;
  std::size_t truth_polylines = 0;
  std::size_t matched_polylines = 0;  // predicted polylines with >= 50% of samples within tau of ONE truth polyline
  double fragmentation = 0.;          // matched_polylines / truth_polylines (1 = one piece per true feature)
  std::size_t predicted_samples = 0;
  std::size_t truth_samples = 0;
};

namespace internal {

// Samples of a polyline that carry weight: the repeated endpoint of a closed polyline is dropped.
inline std::size_t weighted_count(const Polyline& samples)
{
  return is_closed(samples) ? samples.size() - 1 : samples.size();
}

struct Direction_stats
{
  std::size_t samples = 0, within = 0, matched_polylines = 0;
  double distance_sum = 0.;
};

// Distances from the samples of `from` to the curves of `to`. A polyline of `from` is "matched"
// when at least half of its samples are within tau of one and the same polyline of `to`.
inline Direction_stats one_direction(const Polylines& from_samples, const Polyline_distance& to,
                                     std::size_t to_count, double tau)
{
  Direction_stats st;
  std::vector<std::size_t> near_count(to_count);
  for(const Polyline& p : from_samples) {
    std::fill(near_count.begin(), near_count.end(), std::size_t(0));
    const std::size_t n = weighted_count(p);
    for(std::size_t i = 0; i < n; ++i) {
      const auto d = to.nearest(p[i]);
      st.distance_sum += d.first;
      if(d.first <= tau) {
        ++st.within;
        ++near_count[std::size_t(d.second)];
      }
    }
    st.samples += n;
    const std::size_t best = near_count.empty() ? 0 : *std::max_element(near_count.begin(), near_count.end());
    if(n > 0 && 2 * best >= n) ++st.matched_polylines;
  }
  return st;
}

inline double ratio(std::size_t a, std::size_t b) { return b == 0 ? 0. : double(a) / double(b); }

} // namespace internal

// Scores `predicted` against `truth`: both are resampled every `step`, and a sample is a hit when
// its distance to the other set's segments is at most `tau`.
// Conventions for empty input (a ratio with an empty denominator is 0): an empty prediction has
// precision 0, recall 0, F1 0 and an infinite Chamfer distance (likewise for an empty truth), so
// "detect nothing" never scores well.
inline Scores score(const Polylines& predicted, const Polylines& truth, double tau, double step)
{
  const Polylines ps = resample(predicted, step), ts = resample(truth, step);
  const Polyline_distance to_truth(truth), to_predicted(predicted);
  const internal::Direction_stats p = internal::one_direction(ps, to_truth, truth.size(), tau);
  const internal::Direction_stats t = internal::one_direction(ts, to_predicted, predicted.size(), tau);

  Scores s;
  s.predicted_samples = p.samples;
  s.truth_samples = t.samples;
  s.precision = internal::ratio(p.within, p.samples);
  s.recall = internal::ratio(t.within, t.samples);
  s.f1 = s.precision + s.recall > 0. ? 2. * s.precision * s.recall / (s.precision + s.recall) : 0.;
  const double inf = std::numeric_limits<double>::infinity();
  s.chamfer_predicted = p.samples > 0 && !to_truth.empty() ? p.distance_sum / double(p.samples) : inf;
  s.chamfer_truth = t.samples > 0 && !to_predicted.empty() ? t.distance_sum / double(t.samples) : inf;
  s.chamfer = 0.5 * (s.chamfer_predicted + s.chamfer_truth);
  s.predicted_polylines = predicted.size();
  s.truth_polylines = truth.size();
  s.matched_polylines = p.matched_polylines;
  s.fragmentation = internal::ratio(p.matched_polylines, truth.size());
  return s;
}

// ---------------------------------------------------------------------------------------------
// Mesh helpers

template <class Mesh>
Point point_of(const Mesh& tm, typename boost::graph_traits<Mesh>::vertex_descriptor v)
{
  const auto& p = get(CGAL::vertex_point, tm, v);
  return Point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// Positions in vertices(tm) order (the indexing of Vertex_chain).
template <class Mesh>
std::vector<Point> vertex_positions(const Mesh& tm)
{
  std::vector<Point> out;
  for(auto v : vertices(tm)) out.push_back(point_of(tm, v));
  return out;
}

// A contiguous vertex index (vertices(tm) order), independent of the graph's own index map.
template <class Mesh>
typename boost::property_map<Mesh, CGAL::dynamic_vertex_property_t<std::size_t> >::const_type
contiguous_vertex_index(const Mesh& tm)
{
  auto vid = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::size_t i = 0;
  for(auto v : vertices(tm)) put(vid, v, i++);
  return vid;
}

template <class Mesh>
CGAL::Bbox_3 bbox(const Mesh& tm)
{
  CGAL::Bbox_3 b;
  for(auto v : vertices(tm)) b += point_of(tm, v).bbox();
  return b;
}

inline double diagonal(const CGAL::Bbox_3& b)
{
  const double dx = b.xmax() - b.xmin(), dy = b.ymax() - b.ymin(), dz = b.zmax() - b.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

template <class Mesh>
double bbox_diagonal(const Mesh& tm) { return diagonal(bbox(tm)); }

template <class Mesh>
double mean_edge_length(const Mesh& tm)
{
  double sum = 0.;
  std::size_t n = 0;
  for(auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    sum += std::sqrt(CGAL::squared_distance(point_of(tm, source(h, tm)), point_of(tm, target(h, tm))));
    ++n;
  }
  return n == 0 ? 0. : sum / double(n);
}

// The quality-benchmark protocol (issue 5): samples every 0.2% of the bbox diagonal,
// tau = 0.5% or 1% of it.
struct Protocol
{
  double diagonal;
  double step() const { return 0.002 * diagonal; }
  double tau_fine() const { return 0.005 * diagonal; }
  double tau() const { return 0.01 * diagonal; }
};

// ---------------------------------------------------------------------------------------------
// Chaining flagged edges into polylines (shared by the ground truth and the baseline)

namespace internal {

struct Edge_graph
{
  // adjacency[v] = (neighbour, edge id)
  std::vector<std::vector<std::pair<std::size_t, std::size_t> > > adjacency;
  std::vector<Vertex_pair> edges;
};

inline Edge_graph make_edge_graph(const std::vector<Vertex_pair>& edges, std::size_t n_vertices)
{
  Edge_graph g;
  g.edges = edges;
  g.adjacency.resize(n_vertices);
  for(std::size_t e = 0; e < edges.size(); ++e) {
    g.adjacency[edges[e].first].emplace_back(edges[e].second, e);
    g.adjacency[edges[e].second].emplace_back(edges[e].first, e);
  }
  return g;
}

// Walks from `start` along `first_edge` through degree-2 vertices until a vertex of degree != 2
// or the start again (a closed loop, so the chain ends with front()).
inline Vertex_chain walk(const Edge_graph& g, std::size_t start, std::size_t first_edge,
                         std::vector<bool>& used)
{
  Vertex_chain chain(1, start);
  std::size_t v = start, e = first_edge;
  while(true) {
    used[e] = true;
    const Vertex_pair& ed = g.edges[e];
    v = (ed.first == v) ? ed.second : ed.first;
    chain.push_back(v);
    if(v == start || g.adjacency[v].size() != 2) return chain;
    const auto& adj = g.adjacency[v];
    e = (adj[0].second == e) ? adj[1].second : adj[0].second;
    if(used[e]) return chain;
  }
}

} // namespace internal

// Chains edges (vertex-index pairs) into polylines split at vertices of degree != 2 (junctions
// and free ends); cycles of degree-2 vertices become closed chains with front() == back().
inline Vertex_chains chain_edges(const std::vector<Vertex_pair>& edges, std::size_t n_vertices)
{
  const internal::Edge_graph g = internal::make_edge_graph(edges, n_vertices);
  std::vector<bool> used(edges.size(), false);
  Vertex_chains chains;
  for(std::size_t v = 0; v < n_vertices; ++v) {
    if(g.adjacency[v].empty() || g.adjacency[v].size() == 2) continue;
    for(const auto& ne : g.adjacency[v])
      if(!used[ne.second]) chains.push_back(internal::walk(g, v, ne.second, used));
  }
  for(std::size_t e = 0; e < edges.size(); ++e)  // only loops are left
    if(!used[e]) chains.push_back(internal::walk(g, edges[e].first, e, used));
  return chains;
}

// The chains with the positions of `tm` (e.g. the clean truth carried to a noisy copy).
template <class Mesh>
Polylines carry_polylines(const Vertex_chains& chains, const Mesh& tm)
{
  const std::vector<Point> pos = vertex_positions(tm);
  Polylines out;
  out.reserve(chains.size());
  for(const Vertex_chain& c : chains) {
    Polyline p;
    p.reserve(c.size());
    for(std::size_t v : c) p.push_back(pos[v]);
    out.push_back(p);
  }
  return out;
}

// Interior edges for which `is_flagged(edge)` holds, as vertex-index pairs. Border edges are
// never creases: there is no second face to bend against.
template <class Mesh, class Predicate>
std::vector<Vertex_pair> flagged_interior_edges(const Mesh& tm, Predicate is_flagged)
{
  const auto vid = contiguous_vertex_index(tm);
  std::vector<Vertex_pair> out;
  for(auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    if(is_border_edge(h, tm) || !is_flagged(e)) continue;
    out.emplace_back(get(vid, source(h, tm)), get(vid, target(h, tm)));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Dihedral angles and the crease ground truth

// Angle in degrees between the normals of the two faces of an interior edge (0 = flat);
// 0 for border edges and for edges next to a degenerate face.
template <class Mesh>
double dihedral_angle_deg(const Mesh& tm, typename boost::graph_traits<Mesh>::halfedge_descriptor h)
{
  if(is_border_edge(h, tm)) return 0.;
  const Point a = point_of(tm, source(h, tm)), b = point_of(tm, target(h, tm));
  const Point c = point_of(tm, target(next(h, tm), tm));
  const Point d = point_of(tm, target(next(opposite(h, tm), tm), tm));
  const Vector n1 = CGAL::cross_product(b - a, c - a);
  const Vector n2 = CGAL::cross_product(d - a, b - a);
  const double l = std::sqrt(n1.squared_length() * n2.squared_length());
  if(l == 0.) return 0.;
  const double c12 = (std::max)(-1., (std::min)(1., (n1 * n2) / l));
  return std::acos(c12) * 180. / CGAL_PI;
}

// Crease threshold from the angle histogram, in degrees.
//
// Why not simply "the widest gap between consecutive sorted angles": on fandisk the creases
// include two curves whose angle fades continuously from ~77° down to ~24°, so the sorted angles
// have no empty stretch between the smooth part and the creases, and the widest raw gap (69.6° to
// 76.1°) would cut those curves. What separates the populations are *dense* clusters: smooth parts
// (< 14°) and the rulings of coarsely tessellated fillets (6 parallel lines at ~22°) below, the
// straight creases (~80° and ~90°) above, and only a sparse trickle of angles between.
//
// Rule: 1° bins over [floor_deg, 180°); a bin is *populated* when it holds at least
// max(3, 0.5% of the angles >= floor_deg). A gap is a run of unpopulated bins with a populated bin
// above it and a populated bin or the floor below it; the gap chosen is the one with the most
// *empty* bins (an empty stretch is stronger evidence than a sparse one of the same width: on
// anchor.off an empty 11°-44° beats a sparse 46°-88° trickle). The threshold sits one tenth of the
// way up the gap: the sparse angles inside a gap belong to fading creases, so it stays near the
// cluster below. Returns 180 (no creases) when no bin is populated.
// Measured (CGAL data set): fandisk 29.4° (gap 24°-78°), anchor 14.4°, joint 17.9°, couplingdown
// 50.3°; the generated cube and capped cylinder 17.9° (gap from the 10° floor to 89°).
inline double histogram_gap_threshold(const std::vector<double>& angles_deg, double floor_deg = 10.)
{
  const std::size_t n_bins = std::size_t(std::ceil(180. - floor_deg));
  std::vector<std::size_t> count(n_bins, 0);
  std::size_t n_top = 0;
  for(double a : angles_deg)
    if(a >= floor_deg) {
      ++count[(std::min)(n_bins - 1, std::size_t(a - floor_deg))];
      ++n_top;
    }
  const std::size_t populated = (std::max)(std::size_t(3), std::size_t(std::ceil(0.005 * double(n_top))));
  double gap_low = floor_deg, best_low = 0., best_width = -1.;
  std::size_t empty_bins = 0;
  long best_empty = -1;
  for(std::size_t i = 0; i < n_bins; ++i) {
    if(count[i] < populated) {
      empty_bins += count[i] == 0;
      continue;
    }
    const double bin_low = floor_deg + double(i);
    if(long(empty_bins) > best_empty) {
      best_empty = long(empty_bins);
      best_width = bin_low - gap_low;
      best_low = gap_low;
    }
    gap_low = bin_low + 1.;
    empty_bins = 0;
  }
  return best_empty < 0 ? 180. : best_low + 0.1 * best_width;
}

struct Crease_truth
{
  double threshold_deg = 180.;        // edges with a dihedral angle above it are creases
  std::vector<Vertex_pair> edges;     // crease edges, vertex indices in vertices(tm) order
  Vertex_chains chains;               // edges chained, split at junctions and ends
  Polylines polylines;                // chains with the mesh positions
};

// Ground truth of a CAD-like mesh: interior edges whose dihedral angle lies above the gap of the
// mesh's angle histogram (histogram_gap_threshold), chained into polylines. Carry it to a noisy
// copy with carry_polylines(truth.chains, noisy).
template <class Mesh>
Crease_truth crease_ground_truth(const Mesh& tm, double floor_deg = 10.)
{
  std::vector<double> angles;
  for(auto e : edges(tm)) angles.push_back(dihedral_angle_deg(tm, halfedge(e, tm)));
  Crease_truth t;
  t.threshold_deg = histogram_gap_threshold(angles, floor_deg);
  t.edges = flagged_interior_edges(tm, [&](typename boost::graph_traits<Mesh>::edge_descriptor e) {
    return dihedral_angle_deg(tm, halfedge(e, tm)) > t.threshold_deg;
  });
  t.chains = chain_edges(t.edges, vertices(tm).size());
  t.polylines = carry_polylines(t.chains, tm);
  return t;
}

// ---------------------------------------------------------------------------------------------
// Baseline: CGAL's detect_sharp_edges, chained

// Edges that PMP::detect_sharp_edges flags at `angle_deg` (angle between face normals), chained
// like the ground truth. detect_sharp_edges also flags border edges; they are dropped here, as in
// the ground truth (no effect on closed meshes).
template <class Mesh>
Vertex_chains sharp_edge_chains(const Mesh& tm, double angle_deg)
{
  auto is_sharp = get(CGAL::dynamic_edge_property_t<bool>(), tm);
  for(auto e : edges(tm)) put(is_sharp, e, false);  // detect_sharp_edges only writes `true`
  CGAL::Polygon_mesh_processing::detect_sharp_edges(tm, angle_deg, is_sharp);
  const auto flagged = flagged_interior_edges(
      tm, [&](typename boost::graph_traits<Mesh>::edge_descriptor e) { return bool(get(is_sharp, e)); });
  return chain_edges(flagged, vertices(tm).size());
}

template <class Mesh>
Polylines sharp_edge_polylines(const Mesh& tm, double angle_deg)
{
  return carry_polylines(sharp_edge_chains(tm, angle_deg), tm);
}

// ---------------------------------------------------------------------------------------------
// Vertex noise

namespace internal {

// Standard normal deviates from std::mt19937 with our own uniform conversion and Box–Muller, so
// the same seed gives the same noise with every standard library (std::normal_distribution and
// std::uniform_real_distribution are implementation-defined).
class Portable_normal
{
public:
  explicit Portable_normal(std::uint32_t seed) : rng_(seed) {}
  double operator()()
  {
    if(has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = uniform_open(), u2 = uniform_open();
    const double r = std::sqrt(-2. * std::log(u1));
    spare_ = r * std::sin(2. * CGAL_PI * u2);
    has_spare_ = true;
    return r * std::cos(2. * CGAL_PI * u2);
  }

private:
  double uniform_open() { return (double(rng_()) + 0.5) / 4294967296.; }  // in (0, 1)
  std::mt19937 rng_;
  double spare_ = 0.;
  bool has_spare_ = false;
};

} // namespace internal

// Displaces every vertex by an isotropic Gaussian of standard deviation
// sigma_in_mean_edge_lengths * (mean edge length of tm) per coordinate, reproducibly from `seed`.
// Returns that absolute standard deviation.
template <class Mesh>
double add_gaussian_noise(Mesh& tm, double sigma_in_mean_edge_lengths, std::uint32_t seed)
{
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type
      Mesh_point;
  const double sigma = sigma_in_mean_edge_lengths * mean_edge_length(tm);
  internal::Portable_normal normal(seed);
  auto vpm = get(CGAL::vertex_point, tm);
  for(auto v : vertices(tm)) {
    const Point p = point_of(tm, v);
    const double dx = sigma * normal(), dy = sigma * normal(), dz = sigma * normal();
    put(vpm, v, Mesh_point(p.x() + dx, p.y() + dy, p.z() + dz));
  }
  return sigma;
}

} // namespace quality

#endif
