// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The region of interest z < ϵ of §4.4: its vertices, their rings and the frame fitted at each.

#ifndef CGAL_FEATURE_LINES_INTERNAL_VALLEY_ROI_H
#define CGAL_FEATURE_LINES_INTERNAL_VALLEY_ROI_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// The quadratic fit (4.1)-(4.2) of z at one vertex (valley_fit.h).
struct Valley_frame
{
  bool valid = false;   // fitted and λ1 > 0: a candidate valley vertex
  double lambda1 = 0., lambda2 = 0.;
  double mu1 = 0.;      // μ1/(2λ1), in mean edge lengths: the minimum across is at v - μ1 ẽ1
  Vec3 e1 = Vec3::Zero(); // ẽ1, the direction across the valley
  Vec3 along = Vec3::Zero(); // ẽ2 = n × ẽ1, along the valley; 0 unless valid
  Vec3 t1 = Vec3::Zero(), t2 = Vec3::Zero(); // the tangent frame {e1, e2} of the fit
};

// A range of vertex indices in the rows of Valley_roi.
struct Index_range
{
  const std::size_t *first, *last;
  const std::size_t* begin() const { return first; }
  const std::size_t* end() const { return last; }
  std::size_t size() const { return std::size_t(last - first); }
};

// The ROI vertices with their sorted 1-rings (compressed rows) and fitted frames. Every stage
// of the extraction works on these only, so that the cost follows the ROI, not the mesh; edges between ROI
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

// The sorted 1-ring of any mesh vertex: its stiffness column less itself.
template <class Geometry>
void one_ring(const Geometry& g, std::size_t i, std::vector<std::size_t>& r)
{
  r.clear();
  for(int j : stiffness_column(g, i))
    if(std::size_t(j) != i) r.push_back(std::size_t(j));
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

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_VALLEY_ROI_H
