// CGAL Ridges_3 crest lines as a baseline of the benchmarks (issue 5).
//
// Pipeline: per-vertex Monge form by jet fitting (CGAL::Monge_via_jet_fitting) on a ring
// neighbourhood, then CGAL::Ridge_approximation::compute_crest_ridges (Ridge_order_3).
//
// Threshold: CGAL gives each ridge line a strength, the integral of |k| (the principal curvature
// that defines the ridge) along the line. It is dimensionless (curvature x length), so it does not
// depend on the mesh's scale, but its range depends on the mesh's resolution and noise; we keep the
// lines whose strength is at least a fraction of the strongest line of the same mesh
// (strong_ridges()); the quality benchmark scores a few fractions and reports the best one, as it
// does for the angles of detect_sharp_edges.
//
// CAD meshes: CGAL's own example stops with "too few points to perform the fitting" when a vertex
// has fewer neighbours than the jet needs. Here the neighbourhood grows ring by ring until it holds
// enough points; a vertex whose connected component is too small, or whose fit is not finite, is
// counted as failed. A failed vertex takes the Monge data of a fitted vertex of its component
// (flood fill), or keeps zero curvatures and directions when its whole component failed: zeros
// are never crossed by a ridge, but a triangle mixing a zero vertex with fitted ones could show a
// single crossed edge, which Ridge_approximation does not handle (a postcondition in Debug,
// uninitialised halfedges in Release).
#ifndef FEATURE_LINES_BENCHMARK_RIDGES_BASELINE_H
#define FEATURE_LINES_BENCHMARK_RIDGES_BASELINE_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Ridges.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

namespace ridges_baseline {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef std::vector<std::vector<Point> > Polylines;

struct Options
{
  // Ridge_order_3 reads the third-order Monge coefficients b0, b3: d_monge = 3, so d_fitting >= 3.
  // Chosen on the quality benchmark's crease cases (clean and sigma = 0.2, best threshold each):
  // a cubic jet on >= 30 points scores best on average; a quartic jet gains on the cube and fandisk
  // (+.02-.14 F1) but loses the capped cylinder's circular creases (F1 .13 against .99).
  std::size_t d_fitting = 3;
  std::size_t d_monge = 3;
  // Least squares needs at least (d+1)(d+2)/2 points (CGAL's precondition, 10 for d = 3); three
  // times that keeps the fit over-determined on irregular rings, and fewer points fitted noise
  // (F1 .65 -> .51-.57 on the cube at sigma = 0.2).
  std::size_t min_points_factor = 3;
};

struct Result
{
  Polylines lines;                // every crest line, in Ridge_approximation's order
  std::vector<double> strength;   // of each line
  std::size_t failed_vertices = 0;
  double seconds_fitting = 0., seconds_ridges = 0.;
};

namespace internal {

// Read-only property map over a vector indexed by Surface_mesh vertex indices, with the key_type
// and value_type typedefs that Ridge_approximation checks.
template <class T>
struct Vertex_vector_map
{
  typedef Vertex key_type;
  typedef T value_type;
  typedef const T& reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<T>* data;
  friend reference get(const Vertex_vector_map& m, Vertex v) { return (*m.data)[std::size_t(v)]; }
};

// Vertices of the smallest number of whole rings around v with at least `wanted` vertices (v
// included); fewer when v's connected component is smaller.
inline void collect_rings(const Mesh& m, Vertex v, std::size_t wanted, std::vector<int>& mark, int stamp,
                          std::vector<Vertex>& out)
{
  out.assign(1, v);
  mark[std::size_t(v)] = stamp;
  std::size_t ring_begin = 0;
  while(out.size() < wanted && ring_begin < out.size()) {
    const std::size_t ring_end = out.size();
    for(std::size_t i = ring_begin; i < ring_end; ++i) {
      if(m.is_isolated(out[i])) continue;  // no halfedge to turn around
      for(Vertex w : CGAL::vertices_around_target(m.halfedge(out[i]), m))
        if(mark[std::size_t(w)] != stamp) {
          mark[std::size_t(w)] = stamp;
          out.push_back(w);
        }
    }
    ring_begin = ring_end;
  }
}

inline bool finite(double x) { return std::isfinite(x); }
inline bool finite(const Vector& v) { return finite(v.x()) && finite(v.y()) && finite(v.z()); }

// Monge_via_jet_fitting scales the points by their largest distance to the first one: points that
// (nearly) coincide give a division by zero, then an SVD of NaNs that crashes inside Eigen.
inline bool spread_enough(const std::vector<Point>& points, double min_distance)
{
  double far2 = 0.;
  for(const Point& p : points) {
    if(!finite(p - CGAL::ORIGIN)) return false;
    far2 = (std::max)(far2, CGAL::squared_distance(points.front(), p));
  }
  return far2 > min_distance * min_distance;
}

} // namespace internal

// Crest lines of m with their strengths. m must be a triangle mesh without garbage.
inline Result crest_ridges(const Mesh& m, const Options& opt = Options())
{
  typedef std::chrono::steady_clock Clock;
  typedef CGAL::Monge_via_jet_fitting<K> Fitting;
  Result r;
  const std::size_t n = m.num_vertices();
  std::vector<double> k1(n, 0.), k2(n, 0.), b0(n, 0.), b3(n, 0.), p1(n, 0.), p2(n, 0.);
  std::vector<Vector> d1(n, CGAL::NULL_VECTOR), d2(n, CGAL::NULL_VECTOR);
  std::vector<char> fitted(n, 0);

  auto t = Clock::now();
  const std::size_t unknowns = (opt.d_fitting + 1) * (opt.d_fitting + 2) / 2;
  const std::size_t wanted = opt.min_points_factor * unknowns;
  std::vector<int> mark(n, -1);
  std::vector<Vertex> ring;
  std::vector<Point> points;
  const CGAL::Bbox_3 box = CGAL::bbox_3(m.points().begin(), m.points().end());
  const double tiny = 1e-9 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                       CGAL::square(box.zmax() - box.zmin()));
  for(Vertex v : m.vertices()) {
    const std::size_t i = std::size_t(v);
    internal::collect_rings(m, v, wanted, mark, int(i), ring);
    if(ring.size() < unknowns) {  // too small a component: no solvable fit
      ++r.failed_vertices;
      continue;
    }
    points.clear();
    for(Vertex w : ring) points.push_back(m.point(w));
    if(!internal::spread_enough(points, tiny)) {  // collapsed neighbourhood
      ++r.failed_vertices;
      continue;
    }
    Fitting fitting;
    Fitting::Monge_form f = fitting(points.begin(), points.end(), opt.d_fitting, opt.d_monge);
    // Orient by the mesh normal so that k1 >= k2 mean the same on both sides of an edge.
    const Vector normal = CGAL::Polygon_mesh_processing::compute_vertex_normal(v, m);
    if(internal::finite(normal) && normal != CGAL::NULL_VECTOR) f.comply_wrt_given_normal(normal);
    const double c[4] = {f.principal_curvatures(0), f.principal_curvatures(1), f.third_order_coefficients(0),
                         f.third_order_coefficients(3)};
    if(!std::all_of(c, c + 4, [](double x) { return internal::finite(x); }) ||
       !internal::finite(f.maximal_principal_direction()) || !internal::finite(f.minimal_principal_direction())) {
      ++r.failed_vertices;  // degenerate neighbourhood (e.g. all points on a line)
      continue;
    }
    k1[i] = c[0]; k2[i] = c[1]; b0[i] = c[2]; b3[i] = c[3];
    d1[i] = f.maximal_principal_direction();
    d2[i] = f.minimal_principal_direction();
    fitted[i] = 1;
  }
  // Failed vertices copy a fitted neighbour, breadth first from the fitted vertices.
  if(r.failed_vertices > 0) {
    std::vector<Vertex> queue;
    for(Vertex v : m.vertices())
      if(fitted[std::size_t(v)]) queue.push_back(v);
    for(std::size_t q = 0; q < queue.size(); ++q) {
      const std::size_t i = std::size_t(queue[q]);
      for(Vertex w : CGAL::vertices_around_target(m.halfedge(queue[q]), m)) {
        const std::size_t j = std::size_t(w);
        if(fitted[j]) continue;
        fitted[j] = 1;
        k1[j] = k1[i]; k2[j] = k2[i]; b0[j] = b0[i]; b3[j] = b3[i]; d1[j] = d1[i]; d2[j] = d2[i];
        queue.push_back(w);
      }
    }
  }
  r.seconds_fitting = std::chrono::duration<double>(Clock::now() - t).count();

  t = Clock::now();
  typedef internal::Vertex_vector_map<double> FT_map;
  typedef internal::Vertex_vector_map<Vector> Vector_map;
  const FT_map mk1{&k1}, mk2{&k2}, mb0{&b0}, mb3{&b3}, mp1{&p1}, mp2{&p2};
  const Vector_map md1{&d1}, md2{&d2};
  typedef CGAL::Ridge_approximation<Mesh, FT_map, Vector_map> Ridges;
  Ridges ridges(m, mk1, mk2, mb0, mb3, md1, md2, mp1, mp2);  // P1, P2 unused with Ridge_order_3
  std::vector<typename Ridges::Ridge_line*> found;
  ridges.compute_crest_ridges(std::back_inserter(found), CGAL::Ridge_order_3);
  for(typename Ridges::Ridge_line* raw : found) {
    const std::unique_ptr<typename Ridges::Ridge_line> line(raw);  // Ridge_approximation hands us ownership
    std::vector<Point> poly;
    for(const auto& crossing : *line->line()) {  // (halfedge p->q, weight of p)
      const Point p = m.point(m.source(crossing.first)), q = m.point(m.target(crossing.first));
      poly.push_back(CGAL::barycenter(p, crossing.second, q));
    }
    r.lines.push_back(std::move(poly));
    r.strength.push_back(line->strength());
  }
  r.seconds_ridges = std::chrono::duration<double>(Clock::now() - t).count();
  return r;
}

// Lines of r with strength >= fraction x the largest strength in r.
inline Polylines strong_ridges(const Result& r, double fraction)
{
  const double top = r.strength.empty() ? 0. : *std::max_element(r.strength.begin(), r.strength.end());
  Polylines out;
  for(std::size_t i = 0; i < r.lines.size(); ++i)
    if(r.strength[i] >= fraction * top) out.push_back(r.lines[i]);
  return out;
}

} // namespace ridges_baseline

#endif // FEATURE_LINES_BENCHMARK_RIDGES_BASELINE_H
