// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Dropping of the short lines that run beside others: under noise the valley of z along a crease
// leaves short branches and small loops next to the crease's line, which cut it at their junctions.

#ifndef CGAL_FEATURE_LINES_INTERNAL_REDUNDANT_LINES_H
#define CGAL_FEATURE_LINES_INTERNAL_REDUNDANT_LINES_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/gap_join.h>
#include <CGAL/Feature_lines/internal/valley_graph.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

inline double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? (std::max)(0., (std::min)(1., (p - a).dot(ab) / l2)) : 0.;
  return (p - (a + t * ab)).norm();
}

// Removes from `vg`, shortest first, the chains (as from `chain_polylines()`) of length at most
// `max_length` whose every node lies within `offset` of a segment of another chain still in `vg`; the lines
// they touched at a junction then continue through it. Nothing is removed if either bound is not positive.
inline void drop_redundant_lines(Valley_graph& vg, double offset, double max_length)
{
  if(!(offset > 0) || !(max_length > 0)) return;
  std::vector<std::pair<double, std::vector<std::size_t> > > by_length;
  for(auto& c : chain_polylines(vg))
    if(const double length = chain_length(vg, c); length <= max_length) by_length.emplace_back(length, std::move(c));
  if(by_length.empty()) return;
  std::stable_sort(by_length.begin(), by_length.end(), [](const auto& a, const auto& b) { return a.first < b.first; });

  // The nodes, and points at most `offset` apart along the longer segments (owned by their first node): a
  // segment within `offset` of a node then has one of these within 1.5 `offset` of it.
  std::vector<Vec3> points;
  std::vector<std::size_t> owner;
  std::vector<char> is_node;
  for(std::size_t a = 0; a < vg.adjacency.size(); ++a) {
    if(vg.adjacency[a].empty()) continue;
    points.push_back(vg.nodes[a].point);
    owner.push_back(a);
    is_node.push_back(1);
    for(std::size_t b : vg.adjacency[a]) {
      if(b < a) continue;
      const Vec3 ab = vg.nodes[b].point - vg.nodes[a].point;
      const int pieces = int((std::min)(1e6, std::ceil(ab.norm() / offset)));
      for(int k = 1; k < pieces; ++k) {
        points.push_back(vg.nodes[a].point + (double(k) / pieces) * ab);
        owner.push_back(a);
        is_node.push_back(0);
      }
    }
  }
  std::vector<char> in_candidate(vg.nodes.size(), 0);
  for(const auto& [length, c] : by_length)
    for(std::size_t n : c) in_candidate[n] = 1;
  std::vector<std::size_t> items(points.size());
  for(std::size_t i = 0; i < items.size(); ++i) items[i] = i;
  std::vector<std::vector<std::size_t> > near(vg.nodes.size()); // nodes whose segments may pass near a candidate's
  for_pairs_within(items, [&](std::size_t i) -> const Vec3& { return points[i]; }, 1.5 * offset, [&](std::size_t i, std::size_t j) {
    if(is_node[i] && in_candidate[owner[i]]) near[owner[i]].push_back(owner[j]);
    if(is_node[j] && in_candidate[owner[j]]) near[owner[j]].push_back(owner[i]);
  });

  for(const auto& [length, c] : by_length) {
    std::vector<std::pair<std::size_t, std::size_t> > own;
    for(std::size_t k = 0; k + 1 < c.size(); ++k) own.emplace_back((std::min)(c[k], c[k + 1]), (std::max)(c[k], c[k + 1]));
    std::sort(own.begin(), own.end());
    if(own.empty()) continue;
    auto is_own = [&](std::size_t a, std::size_t b) {
      return std::binary_search(own.begin(), own.end(), std::make_pair((std::min)(a, b), (std::max)(a, b)));
    };
    auto covered = [&](std::size_t p) {
      auto near_segment_at = [&](std::size_t q) {
        for(std::size_t r : vg.adjacency[q])
          if(!is_own(q, r) && point_segment_distance(vg.nodes[p].point, vg.nodes[q].point, vg.nodes[r].point) <= offset)
            return true;
        return false;
      };
      if(near_segment_at(p)) return true; // a junction of c
      for(std::size_t q : near[p])
        if(near_segment_at(q)) return true;
      return false;
    };
    if(!std::all_of(c.begin(), c.end(), covered)) continue;
    for(const auto& [a, b] : own) vg.remove_segment(a, b);
  }
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_REDUNDANT_LINES_H
