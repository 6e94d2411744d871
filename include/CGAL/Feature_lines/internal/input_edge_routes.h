// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Valley lines traced on a refined surface, moved onto the chains of input edges they run along. A
// triangle mesh bends only at its edges, so on input coarse enough to be refined a crease is a chain of
// input edges, while the valley line of z, traced on the refined surface, runs beside it, up to a
// refined edge or two away. A line is moved only where the chain found along it is plainly a crease.

#ifndef CGAL_FEATURE_LINES_INTERNAL_INPUT_EDGE_ROUTES_H
#define CGAL_FEATURE_LINES_INTERNAL_INPUT_EDGE_ROUTES_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/dihedral_angles.h>
#include <CGAL/Feature_lines/internal/redundant_lines.h>
#include <CGAL/Feature_lines/internal/Surface_geometry.h>
#include <CGAL/Feature_lines/internal/valley_tuning.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// Distance from p to the polyline l (to its one point if it has one).
inline double distance_to_polyline(const Vec3& p, const std::vector<Vec3>& l)
{
  double best = l.empty() ? std::numeric_limits<double>::infinity() : (p - l[0]).norm();
  for(std::size_t k = 0; k + 1 < l.size(); ++k) best = (std::min)(best, point_segment_distance(p, l[k], l[k + 1]));
  return best;
}

inline double polyline_length(const std::vector<Vec3>& l)
{
  double length = 0.;
  for(std::size_t k = 0; k + 1 < l.size(); ++k) length += (l[k + 1] - l[k]).norm();
  return length;
}

// The input's vertices in cubic cells of side `cell`, for the vertices within a distance of a point.
class Vertex_cells
{
public:
  Vertex_cells(const std::vector<Vec3>& points, double cell) : points_(points), cell_(cell)
  {
    for(std::size_t i = 0; i < points.size(); ++i) cells_[key(points[i])].push_back(i);
  }
  template <class F>
  void for_each_within(const Vec3& p, double r, const F& f) const
  {
    const long long reach = (long long)(std::ceil(r / cell_));
    const Key c = key(p);
    for(long long i = -reach; i <= reach; ++i)
      for(long long j = -reach; j <= reach; ++j)
        for(long long k = -reach; k <= reach; ++k) {
          const auto it = cells_.find({c[0] + i, c[1] + j, c[2] + k});
          if(it == cells_.end()) continue;
          for(std::size_t v : it->second)
            if((points_[v] - p).squaredNorm() <= r * r) f(v);
        }
  }

private:
  typedef std::array<long long, 3> Key;
  Key key(const Vec3& p) const
  {
    // clamped far beyond any cell of a real input (as in for_pairs_within): the cast stays in range
    const double max_cell = 1e15;
    Key k;
    for(int d = 0; d < 3; ++d) k[std::size_t(d)] = (long long)((std::max)(-max_cell, (std::min)(max_cell, std::floor(p[d] / cell_))));
    return k;
  }
  const std::vector<Vec3>& points_;
  double cell_;
  std::map<Key, std::vector<std::size_t> > cells_;
};

// The routes of valley lines (in input coordinates) on the edges of `input`, whose noise floor (median
// dihedral angle) is `noise_floor_radians`.
template <class InputGeometry>
class Input_edge_router
{
public:
  Input_edge_router(const InputGeometry& input, double noise_floor_radians)
    : input_(input), points_(input.input_points), h_(input.mean_edge_length), floor_(noise_floor_radians),
      cells_(input.input_points, input.mean_edge_length)
  {
  }

  // Each line moved onto its route where it has one (`route()`), else as it is. A line whose route runs for
  // `route_redundant_share` of its length or more on the edges of earlier routes is dropped (its crease is a
  // line already), and a route that shares less with them is not taken (no segment is repeated). An end
  // that several lines share (a junction) stays where it is, joined to the route by a segment, so that
  // they still meet.
  std::vector<std::vector<Vec3> > operator()(const std::vector<std::vector<Vec3> >& lines) const
  {
    std::map<std::array<double, 3>, int> ends;
    for(const auto& l : lines)
      if(l.size() >= 2 && l.front() != l.back())
        for(const Vec3* p : {&l.front(), &l.back()}) ++ends[{p->x(), p->y(), p->z()}];
    auto is_junction = [&](const Vec3& p) { const auto it = ends.find({p.x(), p.y(), p.z()}); return it != ends.end() && it->second > 1; };

    std::set<Edge> used;
    std::vector<std::vector<Vec3> > out;
    out.reserve(lines.size());
    for(const auto& l : lines) {
      const std::vector<std::size_t> path = route(l);
      const std::vector<Edge> edges = edges_of(path);
      double on_used = 0., total = 0.;
      for(const auto& e : edges) {
        const double length = (points_[e.second] - points_[e.first]).norm();
        total += length;
        if(used.count(e)) on_used += length;
      }
      if(on_used >= Valley_tuning::route_redundant_share * total && total > 0) continue; // its crease is a line already
      if(path.empty() || on_used > 0) {
        out.push_back(l);
        continue;
      }
      used.insert(edges.begin(), edges.end());
      std::vector<Vec3> moved;
      if(is_junction(l.front()) && points_[path.front()] != l.front()) moved.push_back(l.front());
      for(std::size_t v : path) moved.push_back(points_[v]);
      if(is_junction(l.back()) && points_[path.back()] != l.back()) moved.push_back(l.back());
      out.push_back(std::move(moved));
    }
    return out;
  }

  // The route of line l: the chain of input edges of least cost between its ends, within
  // `route_corridor_edges` mean input edges of it (a closed line in two halves), each edge costing its
  // length times 1 + `route_offset_weight` × (its midpoint's distance from l in mean edges)², less
  // `route_bend_discount` times the share of `route_crease_degrees` its dihedral angle reaches; a free end
  // starts from any vertex within `route_end_edges` of it at `route_end_weight` times that distance. Empty
  // unless the route is plainly a crease: at least `route_bent_share` of its length on edges that bend by
  // `route_bent_floors` noise floors or more, at least `route_min_length_ratio` of l's length (no shortcut
  // across a face), and no edge repeated once its backtracks are removed.
  std::vector<std::size_t> route(const std::vector<Vec3>& l) const
  {
    if(l.size() < 2 || !(h_ > 0) || !(floor_ > 0)) return {};
    const bool closed = l.front() == l.back();
    std::unordered_set<std::size_t> corridor;
    for(const Vec3& p : l) cells_.for_each_within(p, Valley_tuning::route_corridor_edges * h_, [&](std::size_t v) { corridor.insert(v); });
    std::vector<std::vector<Vec3> > pieces;
    if(closed && l.size() > 3) {
      pieces.emplace_back(l.begin(), l.begin() + std::ptrdiff_t(l.size() / 2) + 1);
      pieces.emplace_back(l.begin() + std::ptrdiff_t(l.size() / 2), l.end());
    } else pieces.push_back(l);

    std::vector<std::size_t> path;
    for(std::size_t k = 0; k < pieces.size(); ++k) {
      const std::vector<Vec3>& piece = pieces[k];
      std::vector<std::pair<std::size_t, double> > sources, targets; // with the cost of starting or ending there
      if(!path.empty()) sources.emplace_back(path.back(), 0.);
      else end_vertices(piece.front(), corridor, sources);
      if(closed && k + 1 == pieces.size() && !path.empty()) targets.emplace_back(path.front(), 0.);
      else end_vertices(piece.back(), corridor, targets);
      const std::vector<std::size_t> part = least_cost_path(piece, corridor, sources, targets);
      if(part.empty()) return {};
      path.insert(path.end(), part.begin() + (path.empty() ? 0 : 1), part.end());
    }
    path = without_backtracks(path);
    if(path.size() < 2 || !is_plainly_a_crease(path, l)) return {};
    return path;
  }

  static constexpr std::size_t no_vertex() { return std::numeric_limits<std::size_t>::max(); }

  // `path` without its steps back along the edge just taken (a closed path's halves may overlap where they
  // meet, at its start and in the middle).
  static std::vector<std::size_t> without_backtracks(const std::vector<std::size_t>& path)
  {
    std::vector<std::size_t> out;
    for(std::size_t v : path) {
      if(out.size() >= 2 && out[out.size() - 2] == v) out.pop_back();
      else out.push_back(v);
    }
    while(out.size() >= 4 && out.front() == out.back() && out[1] == out[out.size() - 2]) {
      out.pop_back();
      out.erase(out.begin());
    }
    return out;
  }

private:
  typedef std::pair<std::size_t, std::size_t> Edge; // of input vertices, the smaller first

  static std::vector<Edge> edges_of(const std::vector<std::size_t>& path)
  {
    std::vector<Edge> edges;
    for(std::size_t k = 0; k + 1 < path.size(); ++k) edges.emplace_back((std::min)(path[k], path[k + 1]), (std::max)(path[k], path[k + 1]));
    return edges;
  }

  void end_vertices(const Vec3& p, const std::unordered_set<std::size_t>& corridor,
                    std::vector<std::pair<std::size_t, double> >& out) const
  {
    cells_.for_each_within(p, Valley_tuning::route_end_edges * h_, [&](std::size_t v) {
      if(corridor.count(v)) out.emplace_back(v, Valley_tuning::route_end_weight * (points_[v] - p).norm());
    });
  }

  double edge_cost(std::size_t u, std::size_t v, const std::vector<Vec3>& piece) const
  {
    const double offset = distance_to_polyline(0.5 * (points_[u] + points_[v]), piece) / h_;
    const double bend = (std::min)(1., edge_dihedral_angle(input_, u, v) / (Valley_tuning::route_crease_degrees * CGAL_PI / 180.));
    return (points_[u] - points_[v]).norm() * (1. + Valley_tuning::route_offset_weight * offset * offset) *
           (1. - Valley_tuning::route_bend_discount * bend);
  }

  // Dijkstra's shortest path inside the corridor from the sources to the target of least total cost.
  std::vector<std::size_t> least_cost_path(const std::vector<Vec3>& piece, const std::unordered_set<std::size_t>& corridor,
                                           const std::vector<std::pair<std::size_t, double> >& sources,
                                           const std::vector<std::pair<std::size_t, double> >& targets) const
  {
    typedef std::pair<double, std::size_t> Item;
    std::unordered_map<std::size_t, std::pair<double, std::size_t> > best; // cost, predecessor
    std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
    for(const auto& [v, c] : sources) {
      const auto it = best.find(v);
      if(it == best.end() || c < it->second.first) {
        best[v] = {c, v};
        queue.push({c, v});
      }
    }
    while(!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if(d > best[v].first) continue;
      for(int j : stiffness_column(input_, v)) { // the 1-ring of v, and v itself
        const std::size_t u = std::size_t(j);
        if(u == v || !corridor.count(u)) continue;
        const double c = d + edge_cost(v, u, piece);
        const auto it = best.find(u);
        if(it == best.end() || c < it->second.first) {
          best[u] = {c, v};
          queue.push({c, u});
        }
      }
    }
    std::size_t end = no_vertex();
    double least = std::numeric_limits<double>::infinity();
    for(const auto& [v, c] : targets) {
      const auto it = best.find(v);
      if(it != best.end() && it->second.first + c < least) {
        least = it->second.first + c;
        end = v;
      }
    }
    std::vector<std::size_t> path;
    if(end == no_vertex()) return path;
    for(std::size_t v = end;; v = best[v].second) {
      path.push_back(v);
      if(best[v].second == v) break;
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  bool is_plainly_a_crease(const std::vector<std::size_t>& path, const std::vector<Vec3>& l) const
  {
    std::vector<Edge> edges = edges_of(path);
    std::sort(edges.begin(), edges.end());
    if(std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
    double bent = 0., total = 0.;
    for(std::size_t k = 0; k + 1 < path.size(); ++k) {
      const double length = (points_[path[k + 1]] - points_[path[k]]).norm();
      total += length;
      if(edge_dihedral_angle(input_, path[k], path[k + 1]) >= Valley_tuning::route_bent_floors * floor_) bent += length;
    }
    return total > 0 && bent >= Valley_tuning::route_bent_share * total &&
           total >= Valley_tuning::route_min_length_ratio * polyline_length(l);
  }

  const InputGeometry& input_;
  const std::vector<Vec3>& points_;
  double h_, floor_;
  Vertex_cells cells_;
};

// `lines` (in input coordinates, traced on a refinement of `input`) moved onto their routes on the input's
// edges (`Input_edge_router`).
template <class InputGeometry>
std::vector<std::vector<Vec3> > routed_on_input_edges(const InputGeometry& input, const std::vector<std::vector<Vec3> >& lines,
                                                      double noise_floor_radians)
{
  if(lines.empty() || input.input_points.empty() || !(input.mean_edge_length > 0)) return lines;
  Input_edge_router<InputGeometry> router(input, noise_floor_radians);
  return router(lines);
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_INPUT_EDGE_ROUTES_H
