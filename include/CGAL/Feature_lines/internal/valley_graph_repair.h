// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Connection of the dashed valley lines the literal tests (4.3)/(4.4) give: cycle breaking, gap
// bridging, joining of touching lines, contraction of short links and spur pruning.

#ifndef CGAL_FEATURE_LINES_INTERNAL_VALLEY_GRAPH_REPAIR_H
#define CGAL_FEATURE_LINES_INTERNAL_VALLEY_GRAPH_REPAIR_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/valley_graph.h>
#include <CGAL/Feature_lines/internal/valley_roi.h>
#include <CGAL/Feature_lines/internal/valley_tuning.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <numeric>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// Where valley points form a band two vertices wide, their segments make small cycles
// (a ladder); breaking each cycle of at most `ladder_cycle_segments` segments at its highest-z
// segment leaves the path along the valley bottom, and the rungs become spurs.
inline void break_small_cycles(Valley_graph& vg)
{
  std::vector<std::pair<double, std::pair<std::size_t, std::size_t> > > segs;
  for(std::size_t a = 0; a < vg.nodes.size(); ++a)
    for(std::size_t b : vg.adjacency[a]) if(a < b) segs.push_back({vg.nodes[a].z + vg.nodes[b].z, {a, b}});
  std::sort(segs.begin(), segs.end(), [](const auto& x, const auto& y) { return x > y; });
  for(const auto& s : segs)
    if(short_detour(vg, s.second.first, s.second.second, Valley_tuning::ladder_cycle_segments - 1))
      vg.remove_segment(s.second.first, s.second.second);
}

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
    if(s > Valley_tuning::bridge_crossing_min_fraction && s < Valley_tuning::bridge_crossing_max_fraction && d < best_d) { best_d = d; best = long(n); }
  }
  return best;
}

// Whether a bridge leaving node `a` in the unit direction `w` continues the line at `a`: within
// `bridge_cone_cosine` of its end direction, or of the valley direction at an isolated point.
inline bool continues_line(const Valley_graph& vg, std::size_t a, const Vec3& w)
{
  const double cos_cone = Valley_tuning::bridge_cone_cosine;
  if(vg.degree(a) == 1) return end_direction(vg, a).dot(w) >= cos_cone;
  const Vec3& along = vg.nodes[a].along;
  return vg.degree(a) == 0 && (along.squaredNorm() == 0. || std::abs(along.dot(w)) >= cos_cone * along.norm());
}

// The visit marks of nodes_near(), one per ROI vertex, kept from one call to the next.
struct Roi_marks
{
  std::vector<std::size_t> stamp;
  std::size_t tag = 0;
  explicit Roi_marks(const Valley_roi& t) : stamp(t.vertices.size(), 0) {}
};

// Nodes lying on ROI vertices at most `rings` rings away from the support of node `a`.
inline std::vector<std::size_t> nodes_near(const Valley_graph& vg, const Valley_roi& t,
                                    const std::vector<std::vector<std::size_t> >& nodes_at,
                                    std::size_t a, int rings, Roi_marks& marks)
{
  std::vector<std::size_t> front(vg.nodes[a].support.begin(), vg.nodes[a].support.begin() + vg.nodes[a].support_size), near;
  const std::size_t tag = ++marks.tag;
  for(std::size_t v : front) marks.stamp[t.local[v]] = tag;
  for(int r = 0; r <= rings && !front.empty(); ++r) {
    std::vector<std::size_t> next;
    for(std::size_t v : front) {
      near.insert(near.end(), nodes_at[t.local[v]].begin(), nodes_at[t.local[v]].end());
      for(std::size_t w : t.neighbours(v))
        if(t.contains(w) && marks.stamp[t.local[w]] != tag) { marks.stamp[t.local[w]] = tag; next.push_back(w); }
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
  const int rings = int(std::ceil(gap)) + Valley_tuning::bridge_extra_rings;
  std::vector<std::vector<std::size_t> > nodes_at(t.vertices.size()); // of each ROI vertex
  for(std::size_t n = 0; n < vg.nodes.size(); ++n) // the supports are ROI vertices
    for(int k = 0; k < vg.nodes[n].support_size; ++k) nodes_at[t.local[vg.nodes[n].support[k]]].push_back(n);
  Union_find comp(vg.nodes.size());
  for(std::size_t a = 0; a < vg.nodes.size(); ++a) for(std::size_t b : vg.adjacency[a]) comp.unite(a, b);

  struct Candidate { bool to_line; double dist; std::size_t a, b; };
  std::vector<Candidate> cand;
  std::map<std::size_t, std::vector<std::size_t> > near_end;
  Roi_marks marks(t);
  for(std::size_t a = 0; a < vg.nodes.size(); ++a) {
    if(vg.degree(a) > 1) continue;
    near_end[a] = nodes_near(vg, t, nodes_at, a, rings, marks);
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
    if(comp.find(c.a) == comp.find(c.b) &&
       (c.to_line || short_detour(vg, c.a, c.b, Valley_tuning::loop_detour_segments_per_ring * (rings + 1))))
      continue;
    // A bridge across another line goes through it: crossing lines meet at a junction.
    const long via = line_crossed(vg, comp, near_end[c.a], c.a, c.b, Valley_tuning::bridge_crossing_distance_edges * h);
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
  for(int pass = 0; pass < Valley_tuning::spur_pruning_passes; ++pass) {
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

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_VALLEY_GRAPH_REPAIR_H
