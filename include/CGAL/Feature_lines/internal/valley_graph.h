// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The graph of valley points and segments, its chaining into polylines, and their saliency T(C) (§4.3).

#ifndef CGAL_FEATURE_LINES_INTERNAL_VALLEY_GRAPH_H
#define CGAL_FEATURE_LINES_INTERNAL_VALLEY_GRAPH_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// Points on the surface joined by segments.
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

// The chains of segments between junctions and free ends, as node sequences; a closed loop repeats
// its first node at the end (front()==back()).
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

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_VALLEY_GRAPH_H
