// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Joining of the lines whose free ends face each other across a short gap: under noise a crease
// comes out as pieces that stop and start again along it (the gaps the graph's bridges did not close,
// as the noise branches around them, since filtered, made other ends as near).

#ifndef CGAL_FEATURE_LINES_INTERNAL_GAP_JOIN_H
#define CGAL_FEATURE_LINES_INTERNAL_GAP_JOIN_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/valley_graph.h>
#include <CGAL/Feature_lines/internal/valley_tuning.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// Calls `f(a, b)` with a < b for every pair of `items` whose points (`point(item)`) may lie at most
// `radius` apart, and for no pair farther apart than 2√3 `radius`: the items are sorted into cubic cells
// of side `radius`, and each is paired with those of its own and the 26 neighbouring cells, so that the
// cost follows the number of near pairs, not the square of the number of items.
template <class Point_of, class Pair_function>
void for_pairs_within(const std::vector<std::size_t>& items, const Point_of& point, double radius, const Pair_function& f)
{
  if(items.empty() || !(radius > 0)) return;
  Vec3 low = point(items.front());
  for(std::size_t i : items) low = low.cwiseMin(point(i));
  using Cell = std::array<long long, 3>;
  // Far beyond any cell of a real input; keeps the index in range for any coordinates.
  const double max_cell = 1e15;
  auto cell_of = [&](std::size_t i) {
    const Vec3 c = (point(i) - low) / radius;
    Cell k;
    for(int d = 0; d < 3; ++d) k[std::size_t(d)] = (long long)((std::min)(max_cell, std::floor(c[d])));
    return k;
  };
  std::vector<std::pair<Cell, std::size_t> > sorted;
  sorted.reserve(items.size());
  for(std::size_t i : items) sorted.emplace_back(cell_of(i), i);
  std::sort(sorted.begin(), sorted.end());
  for(const auto& [cell, a] : sorted)
    for(long long dx = -1; dx <= 1; ++dx)
      for(long long dy = -1; dy <= 1; ++dy)
        for(long long dz = -1; dz <= 1; ++dz) {
          const Cell next{cell[0] + dx, cell[1] + dy, cell[2] + dz};
          auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(next, std::size_t(0)));
          for(; it != sorted.end() && it->first == next; ++it)
            if(a < it->second) f(a, it->second);
        }
}

// `chains` (node sequences of `vg`, as from `chain_polylines()`) with the chains joined whose free ends
// (nodes of degree 1) are at most `max_gap_edges` mean edge lengths `h` apart and face each other: the gap
// lies within `gap_join_cone_degrees` of the direction in which each line leaves its end (the chord from
// the point `corner_chord_edges` back along it), or, across at most `gap_join_near_edges`, the two
// directions are within that cone of opposite. The nearest pairs are joined first; a joined line goes
// straight across the gap (consecutive nodes that are not a segment of `vg`).
inline std::vector<std::vector<std::size_t> > join_across_gaps(const Valley_graph& vg,
                                                               const std::vector<std::vector<std::size_t> >& chains,
                                                               double h, double max_gap_edges)
{
  // End e = 2 × chain + side (side 0: front, 1: back).
  const std::size_t ends = 2 * chains.size(), none = ends;
  auto node_at = [&](std::size_t e) { const auto& c = chains[e / 2]; return e % 2 == 0 ? c.front() : c.back(); };
  // The unit direction in which the line leaves end e.
  auto outward = [&](std::size_t e) {
    const auto& c = chains[e / 2];
    const Vec3& end = vg.nodes[node_at(e)].point;
    Vec3 back = end;
    double arc = 0.;
    for(std::size_t k = 1; k < c.size() && arc < Valley_tuning::corner_chord_edges * h; ++k) {
      const Vec3& next = vg.nodes[e % 2 == 0 ? c[k] : c[c.size() - 1 - k]].point;
      arc += (next - back).norm();
      back = next;
    }
    const Vec3 d = end - back;
    const double l = d.norm();
    return l > 0 ? Vec3(d / l) : Vec3::Zero();
  };

  std::vector<std::size_t> free_ends;
  std::vector<Vec3> out(ends, Vec3::Zero());
  for(std::size_t e = 0; e < ends; ++e)
    if(chains[e / 2].size() > 1 && chains[e / 2].front() != chains[e / 2].back() && vg.degree(node_at(e)) == 1) {
      free_ends.push_back(e);
      out[e] = outward(e);
    }
  const double max_gap = max_gap_edges * h;
  const double min_cosine = std::cos(Valley_tuning::gap_join_cone_degrees * CGAL_PI / 180.);
  std::vector<std::tuple<double, std::size_t, std::size_t> > pairs; // (gap, end, end), the first end the lower
  for_pairs_within(free_ends, [&](std::size_t e) -> const Vec3& { return vg.nodes[node_at(e)].point; }, max_gap,
                   [&](std::size_t ea, std::size_t eb) {
    const Vec3 gap = vg.nodes[node_at(eb)].point - vg.nodes[node_at(ea)].point;
    const double length = gap.norm();
    if(!(length > 0) || length > max_gap) return;
    const bool facing = out[ea].dot(gap) >= min_cosine * length && out[eb].dot(-gap) >= min_cosine * length;
    const bool near_and_opposite = length <= Valley_tuning::gap_join_near_edges * h && -out[ea].dot(out[eb]) >= min_cosine;
    if(facing || near_and_opposite) pairs.emplace_back(length, ea, eb);
  });
  std::sort(pairs.begin(), pairs.end());
  std::vector<std::size_t> partner(ends, none);
  for(const auto& p : pairs) {
    const std::size_t a = std::get<1>(p), b = std::get<2>(p);
    if(partner[a] == none && partner[b] == none) { partner[a] = b; partner[b] = a; }
  }

  // Walks from end e through its chain and the chains joined after it.
  std::vector<char> used(chains.size(), 0);
  auto walk = [&](std::size_t e) {
    std::vector<std::size_t> line;
    while(e != none && !used[e / 2]) {
      used[e / 2] = 1;
      const auto& c = chains[e / 2];
      if(e % 2 == 0) line.insert(line.end(), c.begin(), c.end());
      else line.insert(line.end(), c.rbegin(), c.rend());
      e = partner[e ^ 1]; // across the gap at the chain's other end
    }
    if(e != none && line.size() > 1) line.push_back(line.front()); // back to the first chain: a closed line
    return line;
  };
  std::vector<std::vector<std::size_t> > joined;
  for(std::size_t e = 0; e < ends; ++e) // open lines start at an end without a partner
    if(!used[e / 2] && partner[e] == none) joined.push_back(walk(e));
  for(std::size_t c = 0; c < chains.size(); ++c) // what is left are rings of joined chains
    if(!used[c]) joined.push_back(walk(2 * c));
  return joined;
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_GAP_JOIN_H
