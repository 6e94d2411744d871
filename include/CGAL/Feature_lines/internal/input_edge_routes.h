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
#include <CGAL/Feature_lines/internal/order_statistics.h>
#include <CGAL/Feature_lines/internal/parallel.h>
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

// Whether p lies on the input edge (a, b) to rounding (`route_on_edge_tolerance` input edges of mean length
// `mean_edge`): where the refinement puts its vertices, and the lines of refined input start and end.
inline bool lies_on_input_edge(const Vec3& p, const Vec3& a, const Vec3& b, double mean_edge)
{
  return point_segment_distance(p, a, b) <= Valley_tuning::route_on_edge_tolerance * mean_edge;
}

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
    lo_ = {0, 0, 0};
    hi_ = {0, 0, 0};
    for(std::size_t i = 0; i < points.size(); ++i) {
      const Key k = key(points[i]);
      for(std::size_t d = 0; d < 3; ++d) {
        lo_[d] = i == 0 ? k[d] : (std::min)(lo_[d], k[d]);
        hi_[d] = i == 0 ? k[d] : (std::max)(hi_[d], k[d]);
      }
      cells_[k].push_back(i);
    }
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

  // The vertex nearest to p; std::size_t(-1) if there is none. The cells at Chebyshev distance r from p's
  // lie at least (r - 1) cells away from p: the shells are searched until they lie beyond the nearest found.
  std::size_t nearest(const Vec3& p) const
  {
    std::size_t best = std::numeric_limits<std::size_t>::max();
    double least = std::numeric_limits<double>::infinity();
    const Key c = key(p);
    auto visit = [&](long long i, long long j, long long k) {
      const auto it = cells_.find({c[0] + i, c[1] + j, c[2] + k});
      if(it == cells_.end()) return;
      for(std::size_t v : it->second) {
        const double d = (points_[v] - p).norm();
        if(d < least) { least = d; best = v; }
      }
    };
    for(long long r = 0; r <= reach_limit(c) && double(r - 1) * cell_ <= least; ++r)
      for(long long i = -r; i <= r; ++i)
        for(long long j = -r; j <= r; ++j) {
          const bool inside = std::abs(i) < r && std::abs(j) < r; // then only k = ±r is on the shell
          for(long long k = -r; k <= r; k += (inside && r > 0) ? 2 * r : 1) visit(i, j, k);
        }
    return best;
  }

private:
  typedef std::array<long long, 3> Key;
  // the shell beyond which no cell is occupied
  long long reach_limit(const Key& c) const
  {
    long long r = 0;
    for(int d = 0; d < 3; ++d) r = (std::max)({r, std::abs(c[std::size_t(d)] - lo_[std::size_t(d)]), std::abs(hi_[std::size_t(d)] - c[std::size_t(d)])});
    return r;
  }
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
  Key lo_, hi_; // the range of occupied cells
  std::map<Key, std::vector<std::size_t> > cells_;
};

// The routes of valley lines (in input coordinates) on the edges of `input`, whose noise floor (median
// dihedral angle) is `noise_floor_radians`; a crease's edge bends by `bent_floors` noise floors or more.
template <class InputGeometry>
class Input_edge_router
{
public:
  Input_edge_router(const InputGeometry& input, double noise_floor_radians, double bent_floors)
    : input_(input), points_(input.input_points), h_(input.mean_edge_length), floor_(noise_floor_radians),
      least_bend_(bent_floors * noise_floor_radians),
      cells_(input.input_points, input.mean_edge_length),
      wide_cells_(input.input_points, Valley_tuning::route_wide_cell_edges * input.mean_edge_length)
  {
  }

  // A line moved onto input edges: its points and the input vertices among them (an end of the line that
  // lies inside an input edge starts the route there, on that edge).
  struct Route
  {
    std::vector<Vec3> points; // empty: no route
    std::vector<std::size_t> vertices;
  };

  // Each line moved onto its route where it has one (`route()`), else as it is. A line whose route runs for
  // `route_redundant_share` of its length or more on the segments of earlier routes is dropped (its crease
  // is a line already); of a route that shares less with them, the runs off them are taken (no segment is
  // repeated). An end that several lines share (a junction) stays where it is, joined to the route by a
  // segment, so that they still meet.
  std::vector<std::vector<Vec3> > operator()(const std::vector<std::vector<Vec3> >& lines) const
  {
    std::map<std::array<double, 3>, int> ends;
    for(const auto& l : lines)
      if(l.size() >= 2 && l.front() != l.back())
        for(const Vec3* p : {&l.front(), &l.back()}) ++ends[{p->x(), p->y(), p->z()}];
    auto is_junction = [&](const Vec3& p) { const auto it = ends.find({p.x(), p.y(), p.z()}); return it != ends.end() && it->second > 1; };

    typedef std::array<double, 6> Segment; // its end points, the lesser first
    auto segment = [](const Vec3& p, const Vec3& q) {
      const std::array<double, 3> a{p.x(), p.y(), p.z()}, b{q.x(), q.y(), q.z()};
      const auto& lo = (std::min)(a, b);
      const auto& hi = (std::max)(a, b);
      return Segment{lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]};
    };
    std::vector<Route> routes(lines.size()); // each line's own search: in parallel
    parallel_for_each_task(std::ptrdiff_t(lines.size()), [&](std::ptrdiff_t k) { routes[std::size_t(k)] = route(lines[std::size_t(k)]); });
    std::set<Segment> used; // by the routes taken
    std::vector<std::vector<Vec3> > out;
    out.reserve(lines.size());
    for(std::size_t i = 0; i < lines.size(); ++i) {
      const std::vector<Vec3>& l = lines[i];
      Route& r = routes[i];
      double on_used = 0., total = 0.;
      for(std::size_t k = 0; k + 1 < r.points.size(); ++k) {
        const double length = (r.points[k + 1] - r.points[k]).norm();
        total += length;
        if(used.count(segment(r.points[k], r.points[k + 1]))) on_used += length;
      }
      if(on_used >= Valley_tuning::route_redundant_share * total && total > 0) continue; // its crease is a line already
      if(r.points.empty()) {
        out.push_back(l);
        continue;
      }
      // the runs of the route off the earlier routes, a junction's end joined to the run that reaches it
      const bool to_front = is_junction(l.front()) && r.points.front() != l.front();
      const bool to_back = is_junction(l.back()) && r.points.back() != l.back();
      if(to_front) r.points.insert(r.points.begin(), l.front());
      if(to_back) r.points.push_back(l.back());
      std::vector<Vec3> run;
      for(std::size_t k = 0; k + 1 < r.points.size(); ++k) {
        const bool joins = (to_front && k == 0) || (to_back && k + 2 == r.points.size()); // kept: the lines meet there
        if(!used.insert(segment(r.points[k], r.points[k + 1])).second && !joins) {
          if(run.size() >= 2) out.push_back(std::move(run));
          run.clear();
          continue;
        }
        if(run.empty()) run.push_back(r.points[k]);
        run.push_back(r.points[k + 1]);
      }
      if(run.size() >= 2) out.push_back(std::move(run));
    }
    return out;
  }

  // The route of line l: the chain of input edges of least cost between its ends, within
  // `route_corridor_edges` input edges of it (a closed line in two halves), each edge costing its
  // length times 1 + `route_offset_weight` × (its midpoint's distance from l in input edges)², less
  // `route_bend_discount` times the share of `route_crease_degrees` its dihedral angle reaches. A free end
  // that lies inside an input edge starts there; a free end starts as well from any vertex within
  // `route_end_edges` of it at `route_end_weight` times that distance. The unit is the input's edge length
  // along l (`local_edge_length()`). No route unless it is plainly a crease: at least `route_bent_share` of
  // its length on edges that bend by `least_bend_` (`Valley_tuning::crease_bent_floors()`) or more, at least
  // `route_min_length_ratio` of l's length (no shortcut across a face), and no edge repeated once its
  // backtracks are removed.
  Route route(const std::vector<Vec3>& l) const
  {
    if(l.size() < 2 || !(h_ > 0) || !(floor_ > 0)) return {};
    const bool closed = l.front() == l.back();
    Search search;
    search.h = local_edge_length(l);
    for(const Vec3& p : l) within(p, Valley_tuning::route_corridor_edges * search.h, [&](std::size_t v) { search.corridor.insert(v); });
    std::vector<std::vector<Vec3> > pieces;
    if(closed && l.size() > 3) {
      pieces.emplace_back(l.begin(), l.begin() + std::ptrdiff_t(l.size() / 2) + 1);
      pieces.emplace_back(l.begin() + std::ptrdiff_t(l.size() / 2), l.end());
    } else {
      pieces.push_back(l);
      search.ends[0] = end_on_edge(l.front(), search);
      search.ends[1] = end_on_edge(l.back(), search);
    }

    std::vector<std::size_t> path;
    for(std::size_t k = 0; k < pieces.size(); ++k) {
      const std::vector<Vec3>& piece = pieces[k];
      std::vector<std::pair<std::size_t, double> > sources, targets; // with the cost of starting or ending there
      if(!path.empty()) sources.emplace_back(path.back(), 0.);
      else end_vertices(piece.front(), search, 0, sources);
      if(closed && k + 1 == pieces.size() && !path.empty()) targets.emplace_back(path.front(), 0.);
      else end_vertices(piece.back(), search, 1, targets);
      const std::vector<std::size_t> part = least_cost_path(piece, search, sources, targets);
      if(part.empty()) return {};
      path.insert(path.end(), part.begin() + (path.empty() ? 0 : 1), part.end());
    }
    path = without_backtracks(path);
    if(path.size() < 2 || !is_plainly_a_crease(path, l, search)) return {};
    Route r;
    for(std::size_t node : path) {
      r.points.push_back(position(node, search));
      if(node < points_.size()) r.vertices.push_back(node);
    }
    return r;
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

  // An end of a line inside the input edge (a, b); it is node number points_.size() + its index (0: the
  // front, 1: the back) of the search.
  struct End
  {
    bool inside_edge = false;
    Vec3 point;
    std::size_t a = 0, b = 0;
  };

  // What one line's search reads: its unit, its corridor and its ends.
  struct Search
  {
    double h = 0.;
    std::unordered_set<std::size_t> corridor;
    std::array<End, 2> ends;
  };

  Vec3 position(std::size_t node, const Search& s) const
  {
    return node < points_.size() ? points_[node] : s.ends[node - points_.size()].point;
  }

  // The dihedral angle of the input edge a node pair runs on (an end's pair on the edge it lies inside).
  double bend(std::size_t u, std::size_t v, const Search& s) const
  {
    if(u >= points_.size()) std::swap(u, v);
    if(v >= points_.size()) {
      const End& e = s.ends[v - points_.size()];
      return edge_dihedral_angle(input_, e.a, e.b);
    }
    return edge_dihedral_angle(input_, u, v);
  }

  // p as an end inside an input edge near it, if it lies inside one (to rounding).
  End end_on_edge(const Vec3& p, const Search& s) const
  {
    End e;
    within(p, Valley_tuning::route_end_edges * s.h, [&](std::size_t v) {
      if(e.inside_edge) return;
      for(int j : stiffness_column(input_, v)) {
        const std::size_t w = std::size_t(j);
        if(w <= v || points_[w] == p || points_[v] == p) continue;
        if(lies_on_input_edge(p, points_[v], points_[w], h_)) {
          e.inside_edge = true;
          e.point = p;
          e.a = v;
          e.b = w;
          return;
        }
      }
    });
    return e;
  }

  // The input's edge length along l: the median, over points of l, of the mean length of the edges at the
  // input vertex nearest to each, and at least the mean edge length (large faces of coarse input need a
  // wider corridor than the mean edge gives).
  double local_edge_length(const std::vector<Vec3>& l) const
  {
    const std::size_t step = (std::max)(std::size_t(1), l.size() / Valley_tuning::route_scale_samples);
    std::vector<double> lengths;
    for(std::size_t k = 0; k < l.size(); k += step) {
      const std::size_t v = wide_cells_.nearest(l[k]);
      if(v != no_vertex()) lengths.push_back(mean_edge_length_at(v));
    }
    return (std::max)(h_, median_in_place(lengths, h_));
  }

  // The mean length of the input edges at v (the mean input edge if it has none).
  double mean_edge_length_at(std::size_t v) const
  {
    double sum = 0.;
    int n = 0;
    for(int j : stiffness_column(input_, v)) // the 1-ring of v, and v itself
      if(std::size_t(j) != v) { sum += (points_[std::size_t(j)] - points_[v]).norm(); ++n; }
    return n > 0 ? sum / n : h_;
  }

  template <class F>
  void within(const Vec3& p, double r, const F& f) const
  {
    (r > Valley_tuning::route_wide_cell_edges * h_ ? wide_cells_ : cells_).for_each_within(p, r, f);
  }

  // The nodes a route may start (end: 1, finish) at near p, with their cost: p itself where it lies inside
  // an input edge, and the corridor's vertices within `route_end_edges` of p.
  void end_vertices(const Vec3& p, const Search& s, std::size_t end,
                    std::vector<std::pair<std::size_t, double> >& out) const
  {
    if(s.ends[end].inside_edge) out.emplace_back(points_.size() + end, 0.);
    within(p, Valley_tuning::route_end_edges * s.h, [&](std::size_t v) {
      if(s.corridor.count(v)) out.emplace_back(v, Valley_tuning::route_end_weight * (points_[v] - p).norm());
    });
  }

  double edge_cost(std::size_t u, std::size_t v, const std::vector<Vec3>& piece, const Search& s) const
  {
    const Vec3 pu = position(u, s), pv = position(v, s);
    const double offset = distance_to_polyline(0.5 * (pu + pv), piece) / s.h;
    const double bent = (std::min)(1., bend(u, v, s) / (Valley_tuning::route_crease_degrees * CGAL_PI / 180.));
    return (pu - pv).norm() * (1. + Valley_tuning::route_offset_weight * offset * offset) *
           (1. - Valley_tuning::route_bend_discount * bent);
  }

  // The nodes next to node v: its 1-ring in the corridor, and the ends inside an edge at v (an end's
  // neighbours are the two vertices of its edge).
  template <class F>
  void for_each_neighbour(std::size_t v, const Search& s, const F& f) const
  {
    if(v >= points_.size()) {
      const End& e = s.ends[v - points_.size()];
      f(e.a);
      f(e.b);
      return;
    }
    for(int j : stiffness_column(input_, v)) // the 1-ring of v, and v itself
      if(std::size_t(j) != v && s.corridor.count(std::size_t(j))) f(std::size_t(j));
    for(std::size_t k = 0; k < 2; ++k)
      if(s.ends[k].inside_edge && (s.ends[k].a == v || s.ends[k].b == v)) f(points_.size() + k);
  }

  // Dijkstra's shortest path inside the corridor from the sources to the target of least total cost.
  std::vector<std::size_t> least_cost_path(const std::vector<Vec3>& piece, const Search& s,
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
      for_each_neighbour(v, s, [&](std::size_t u) {
        const double c = d + edge_cost(v, u, piece, s);
        const auto it = best.find(u);
        if(it == best.end() || c < it->second.first) {
          best[u] = {c, v};
          queue.push({c, u});
        }
      });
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

  bool is_plainly_a_crease(const std::vector<std::size_t>& path, const std::vector<Vec3>& l, const Search& s) const
  {
    std::vector<Edge> edges;
    for(std::size_t k = 0; k + 1 < path.size(); ++k) edges.emplace_back((std::min)(path[k], path[k + 1]), (std::max)(path[k], path[k + 1]));
    std::sort(edges.begin(), edges.end());
    if(std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
    double bent = 0., total = 0.;
    for(std::size_t k = 0; k + 1 < path.size(); ++k) {
      const double length = (position(path[k + 1], s) - position(path[k], s)).norm();
      total += length;
      if(bend(path[k], path[k + 1], s) >= least_bend_) bent += length;
    }
    return total > 0 && bent >= Valley_tuning::route_bent_share * total &&
           total >= Valley_tuning::route_min_length_ratio * polyline_length(l);
  }

  const InputGeometry& input_;
  const std::vector<Vec3>& points_;
  double h_, floor_, least_bend_;
  Vertex_cells cells_, wide_cells_;
};

// `lines` (in input coordinates, traced on `input` refined `refinement_levels` times) moved onto their routes on
// the input's edges (`Input_edge_router`, with `Valley_tuning::crease_bent_floors()` for those levels).
template <class InputGeometry>
std::vector<std::vector<Vec3> > routed_on_input_edges(const InputGeometry& input, const std::vector<std::vector<Vec3> >& lines,
                                                      double noise_floor_radians, int refinement_levels)
{
  if(lines.empty() || input.input_points.empty() || !(input.mean_edge_length > 0)) return lines;
  Input_edge_router<InputGeometry> router(input, noise_floor_radians, Valley_tuning::crease_bent_floors(refinement_levels));
  return router(lines);
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_INPUT_EDGE_ROUTES_H
