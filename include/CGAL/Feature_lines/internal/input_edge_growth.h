// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Lines on input edges continued along the input edges that carry their crease on. Under noise the valley
// of z along a crease breaks wherever the noise bends the surface nearly as much as the crease, while the
// crease's own input edges still bend well above the noise floor: a line is the evidence that a crease
// runs there, so the edges that continue it need less of it than a line needs alone (hysteresis).

#ifndef CGAL_FEATURE_LINES_INTERNAL_INPUT_EDGE_GROWTH_H
#define CGAL_FEATURE_LINES_INTERNAL_INPUT_EDGE_GROWTH_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/dihedral_angles.h>
#include <CGAL/Feature_lines/internal/input_edge_routes.h>
#include <CGAL/Feature_lines/internal/order_statistics.h>
#include <CGAL/Feature_lines/internal/Surface_geometry.h>
#include <CGAL/Feature_lines/internal/valley_tuning.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

template <class InputGeometry>
class Input_edge_growth
{
public:
  Input_edge_growth(const InputGeometry& input, double noise_floor_radians, double bent_floors)
    : input_(input), points_(input.input_points), floor_(noise_floor_radians), bent_floors_(bent_floors)
  {
    for(std::size_t v = 0; v < points_.size(); ++v) vertex_of_[key(points_[v])] = v;
  }

  // `lines` with each free end on input edges continued along the input edges that carry its crease on: an end
  // inside an input edge to the edge's far vertex (`far_end_of_half_edge()`), then each end at an input vertex
  // that no other line reaches (`grown_end()`). A continuation that reaches another line stops there; where it
  // reaches a free end of a line that goes on in its direction (within `growth_turn_degrees`), the two are one.
  std::vector<std::vector<Vec3> > operator()(std::vector<std::vector<Vec3> > lines) const
  {
    for(auto& l : lines) // the ends inside input edges first, so that ends meet at vertices
      if(is_open(l)) complete_half_edges(l);
    std::set<std::size_t> on_lines;              // the input vertices of the input edges that lines run on
    std::map<std::size_t, std::size_t> free_end; // input vertex: the line that ends there, on no other line
    find_line_vertices(lines, on_lines, free_end);

    std::vector<bool> merged_away(lines.size(), false);
    std::vector<std::pair<std::size_t, bool> > todo; // a line and whether its back is grown, last first
    for(std::size_t i = lines.size(); i-- > 0;) {
      todo.emplace_back(i, true);
      todo.emplace_back(i, false);
    }
    while(!todo.empty()) {
      const auto [i, back] = todo.back();
      todo.pop_back();
      if(merged_away[i] || !is_open(lines[i])) continue;
      std::vector<Vec3>& l = lines[i];
      if(!back) std::reverse(l.begin(), l.end()); // grown at its back
      const std::size_t end_vertex = vertex_at(l.back());
      const auto owner = free_end.find(end_vertex);
      std::vector<std::size_t> grown;
      if(owner != free_end.end() && owner->second == i) grown = grown_end(l, on_lines);
      if(!grown.empty()) {
        free_end.erase(end_vertex);
        const std::size_t reached = grown.back();
        const bool touches = on_lines.count(reached) > 0;
        for(std::size_t v : grown) {
          l.push_back(points_[v]);
          on_lines.insert(v);
        }
        const auto other = free_end.find(reached);
        if(other != free_end.end() && other->second != i && goes_on(l, lines[other->second], reached)) {
          const std::size_t j = other->second;
          free_end.erase(other);
          std::vector<Vec3> next = std::move(lines[j]);
          if(vertex_at(next.back()) == reached) std::reverse(next.begin(), next.end());
          l.insert(l.end(), next.begin() + 1, next.end());
          merged_away[j] = true;
          const auto far = free_end.find(vertex_at(l.back()));
          if(far != free_end.end()) far->second = i;
          todo.emplace_back(i, back); // its new end, which may not have been grown
        } else if(other != free_end.end() && other->second == i) {
          free_end.erase(other); // closed
        } else if(!touches) {
          free_end[reached] = i; // a dead end, where another line's continuation may arrive
        }
      }
      if(!back) std::reverse(l.begin(), l.end());
    }
    std::vector<std::vector<Vec3> > out;
    for(std::size_t i = 0; i < lines.size(); ++i)
      if(!merged_away[i]) out.push_back(std::move(lines[i]));
    return out;
  }

  static constexpr std::size_t no_vertex() { return std::numeric_limits<std::size_t>::max(); }

private:
  typedef std::array<double, 3> Key;
  static Key key(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

  std::size_t vertex_at(const Vec3& p) const
  {
    const auto it = vertex_of_.find(key(p));
    return it == vertex_of_.end() ? no_vertex() : it->second;
  }

  static bool is_open(const std::vector<Vec3>& l) { return l.size() >= 2 && l.front() != l.back(); }

  bool adjacent(std::size_t a, std::size_t b) const
  {
    if(a == no_vertex() || b == no_vertex()) return false;
    for(int j : stiffness_column(input_, a))
      if(std::size_t(j) == b && b != a) return true;
    return false;
  }

  // Each end of l inside an input edge moved to the edge's far vertex, where `far_end_of_half_edge()` has one.
  void complete_half_edges(std::vector<Vec3>& l) const
  {
    const double least = least_bend(l);
    for(int side = 0; side < 2; ++side) {
      std::reverse(l.begin(), l.end());
      const std::size_t far = far_end_of_half_edge(l, least);
      if(far != no_vertex()) l.back() = points_[far];
    }
  }

  // The input vertices of the input edges that `lines` run on, and those where one line ends and no other
  // passes (its free ends), with the line.
  void find_line_vertices(const std::vector<std::vector<Vec3> >& lines, std::set<std::size_t>& on_lines,
                          std::map<std::size_t, std::size_t>& free_end) const
  {
    std::map<std::size_t, int> appearances; // of each input vertex on the lines
    for(const auto& l : lines)
      for(std::size_t k = 0; k < l.size(); ++k) {
        const std::size_t v = vertex_at(l[k]);
        ++appearances[v];
        for(std::size_t n : {k - 1, k + 1})
          if(n < l.size() && adjacent(v, vertex_at(l[n]))) on_lines.insert(v);
      }
    for(std::size_t i = 0; i < lines.size(); ++i)
      if(is_open(lines[i]))
        for(const Vec3* p : {&lines[i].front(), &lines[i].back()}) {
          const std::size_t v = vertex_at(*p);
          if(v != no_vertex() && appearances[v] == 1) free_end[v] = i;
        }
  }

  // The median dihedral angle of the input edges l runs on (0 if none).
  double median_bend(const std::vector<Vec3>& l) const
  {
    std::vector<double> bends;
    for(std::size_t k = 0; k + 1 < l.size(); ++k) {
      const std::size_t a = vertex_at(l[k]), b = vertex_at(l[k + 1]);
      if(a != no_vertex() && b != no_vertex() && adjacent(a, b)) bends.push_back(edge_dihedral_angle(input_, a, b));
    }
    return median_in_place(bends);
  }

  // The least bend of the input edges that continue l: `bent_floors_` noise floors and
  // `growth_crease_share` of the line's median bend.
  double least_bend(const std::vector<Vec3>& l) const
  {
    return (std::max)(bent_floors_ * floor_, Valley_tuning::growth_crease_share * median_bend(l));
  }

  // Where l's back lies inside an input edge that continues its last input edge (its first half is l's last
  // segment), the edge's far vertex if the edge bends by `least` or more; else `no_vertex()`.
  std::size_t far_end_of_half_edge(const std::vector<Vec3>& l, double least) const
  {
    if(l.size() < 3 || vertex_at(l.back()) != no_vertex()) return no_vertex();
    const std::size_t before = vertex_at(l[l.size() - 3]), prev = vertex_at(l[l.size() - 2]);
    if(before == no_vertex() || prev == no_vertex()) return no_vertex();
    for(int j : stiffness_column(input_, prev)) {
      const std::size_t w = std::size_t(j);
      if(w != prev && lies_on_input_edge(l.back(), points_[prev], points_[w], input_.mean_edge_length))
        return edge_dihedral_angle(input_, prev, w) >= least && turns_within(points_[prev] - points_[before], points_[w] - points_[prev], min_cos())
                   ? w
                   : no_vertex();
    }
    return no_vertex();
  }

  static double min_cos() { return std::cos(Valley_tuning::growth_turn_degrees * CGAL_PI / 180.); }

  // The input vertices that continue l at its last input edge, one `next_on_crease()` after the other, up to the
  // first vertex on a line (`on_lines`). Empty where l does not end on an input edge.
  std::vector<std::size_t> grown_end(const std::vector<Vec3>& l, const std::set<std::size_t>& on_lines) const
  {
    if(l.size() < 2 || !(floor_ > 0)) return {};
    std::size_t prev = vertex_at(l[l.size() - 2]), cur = vertex_at(l.back());
    if(prev == no_vertex() || cur == no_vertex() || !adjacent(prev, cur)) return {};
    const double least = least_bend(l);
    std::vector<std::size_t> grown;
    std::set<std::size_t> visited{prev, cur};
    while(true) {
      const std::size_t best = next_on_crease(prev, cur, least, visited);
      if(best == no_vertex()) return grown;
      grown.push_back(best);
      visited.insert(best);
      if(on_lines.count(best)) return grown;
      prev = cur;
      cur = best;
    }
  }

  // The vertex after cur (reached from prev) of the continuation: of the input edges at cur that turn by at most
  // `growth_turn_degrees`, the one that bends most if one bends by `least` or more; else one that bends by a
  // noise floor or more and is followed by such an edge, the two bending by `least` on average (a crease edge
  // that the noise bends less is passed).
  std::size_t next_on_crease(std::size_t prev, std::size_t cur, double least, const std::set<std::size_t>& visited) const
  {
    // the edge (at, w) that bends most, at least by `at_least`, of those that continue (from, at)
    auto most_bent_after = [&](std::size_t from, std::size_t at, double at_least) {
      std::pair<double, std::size_t> best{at_least, no_vertex()};
      for(int j : stiffness_column(input_, at)) {
        const std::size_t w = std::size_t(j);
        if(w == at || w == from || visited.count(w) || !turns_within(points_[at] - points_[from], points_[w] - points_[at], min_cos()))
          continue;
        const double b = edge_dihedral_angle(input_, at, w);
        if(b >= best.first) best = {b, w};
      }
      return best;
    };
    const std::size_t direct = most_bent_after(prev, cur, least).second;
    if(direct != no_vertex()) return direct;
    const auto weak = most_bent_after(prev, cur, floor_); // the weak edge that bends most...
    if(weak.second == no_vertex()) return no_vertex();
    const auto after = most_bent_after(cur, weak.second, least); // ...followed by a crease edge
    return after.second != no_vertex() && weak.first + after.first >= 2. * least ? weak.second : no_vertex();
  }

  // Whether direction e turns from direction d by an angle whose cosine is at least min_cos.
  static bool turns_within(const Vec3& d, const Vec3& e, double min_cos)
  {
    const double n = d.norm() * e.norm();
    return n > 0 && d.dot(e) >= min_cos * n;
  }

  // Whether line m, one of whose ends is input vertex v where l's back is, continues l's last segment within
  // `growth_turn_degrees`.
  bool goes_on(const std::vector<Vec3>& l, const std::vector<Vec3>& m, std::size_t v) const
  {
    if(l.size() < 2 || m.size() < 2) return false;
    const bool m_back = vertex_at(m.back()) == v;
    return turns_within(l.back() - l[l.size() - 2], m_back ? m[m.size() - 2] - m.back() : m[1] - m.front(), min_cos());
  }

  const InputGeometry& input_;
  const std::vector<Vec3>& points_;
  double floor_, bent_floors_;
  std::map<Key, std::size_t> vertex_of_;
};

// `lines` (in input coordinates, some of them on the input's edges) continued along the input edges that carry
// their creases on (`Input_edge_growth`).
template <class InputGeometry>
std::vector<std::vector<Vec3> > grown_along_input_creases(const InputGeometry& input, std::vector<std::vector<Vec3> > lines,
                                                          double noise_floor_radians, int refinement_levels)
{
  if(lines.empty() || input.input_points.empty() || !(noise_floor_radians > 0)) return lines;
  return Input_edge_growth<InputGeometry>(input, noise_floor_radians, Valley_tuning::crease_bent_floors(refinement_levels))(std::move(lines));
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_INPUT_EDGE_GROWTH_H
