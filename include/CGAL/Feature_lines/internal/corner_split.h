// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Splitting of a valley polyline at its corners, where two creases meet and the line turns sharply.

#ifndef CGAL_FEATURE_LINES_INTERNAL_CORNER_SPLIT_H
#define CGAL_FEATURE_LINES_INTERNAL_CORNER_SPLIT_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/valley_graph.h>
#include <CGAL/Feature_lines/internal/valley_tuning.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// Splits chain `c` where it turns by more than `corner_angle_degrees` (a corner where two creases
// meet, e.g. when the third crease of a cube corner has a gap there): the turn at a node is measured
// between the chords to the points `corner_chord_edges` and `corner_wide_chord_edges` mean edge
// lengths (`h`) before and after it (above the limit at both), so that the zigzag of a line along
// mesh edges or through noise does not count; of consecutive nodes above the limit the sharpest is taken.
// A node nearer than `corner_wide_chord_edges` to an open end is no corner (nor is any on a loop shorter
// than that), as the wide turn cannot be measured there: under noise lines end in short tails that veer
// off the crease, and a tail of a few edges is no crease of its own.
inline std::vector<std::vector<std::size_t> > split_at_corners(const Valley_graph& vg, const std::vector<std::size_t>& c,
                                                               double h)
{
  const bool closed = c.size() > 3 && c.front() == c.back();
  const std::size_t n = closed ? c.size() - 1 : c.size(); // distinct nodes
  auto point = [&](std::ptrdiff_t k) -> const Vec3& {
    return vg.nodes[c[std::size_t(closed ? (k % std::ptrdiff_t(n) + std::ptrdiff_t(n)) % std::ptrdiff_t(n) : k)]].point;
  };
  // Index reached by walking from k (direction step) until the arc is `length` long (on a loop it may
  // be negative or past the end: point() wraps it); `none` past an open end.
  const std::ptrdiff_t none = std::numeric_limits<std::ptrdiff_t>::min();
  auto walk = [&](std::ptrdiff_t k, std::ptrdiff_t step, double length) {
    double arc = 0.;
    for(std::ptrdiff_t j = k; std::size_t(std::abs(j - k)) < n; j += step) {
      const std::ptrdiff_t next = j + step;
      if(!closed && (next < 0 || next >= std::ptrdiff_t(n))) return none;
      arc += (point(next) - point(j)).norm();
      if(arc >= length) return next;
    }
    return none;
  };
  const double cos_limit = std::cos(Valley_tuning::corner_angle_degrees * CGAL_PI / 180.);
  // Cosine of the turn at k between the chords to the points `length` before and after; 2 if not measured.
  auto turn_at = [&](std::size_t k, double length) {
    const std::ptrdiff_t b = walk(std::ptrdiff_t(k), -1, length), f = walk(std::ptrdiff_t(k), 1, length);
    if(b == none || f == none) return 2.;
    const Vec3 in = point(std::ptrdiff_t(k)) - point(b), out = point(f) - point(std::ptrdiff_t(k));
    const double l = in.norm() * out.norm();
    return l > 0 ? in.dot(out) / l : 2.;
  };
  // A corner turns at both scales; a wiggle of a noisy line only at the first.
  std::vector<double> turn(n, 2.);
  for(std::size_t k = closed ? 0 : 1; k + (closed ? 0 : 1) < n; ++k)
    if((turn[k] = turn_at(k, Valley_tuning::corner_chord_edges * h)) < cos_limit) {
      const double wide = turn_at(k, Valley_tuning::corner_wide_chord_edges * h); // 2 if not measured
      if(wide >= cos_limit) turn[k] = 2.;
    }
  auto sharp = [&](std::size_t k) { return turn[k] < cos_limit; };
  std::vector<std::size_t> corners; // the sharpest node of each run of nodes turning more than the limit
  for(std::size_t k = 0; k < n;) {
    if(!sharp(k)) { ++k; continue; }
    std::size_t best = k;
    for(; k < n && sharp(k); ++k) if(turn[k] < turn[best]) best = k;
    corners.push_back(best);
  }
  if(closed && corners.size() > 1 && sharp(0) && sharp(n - 1)) { // one run across the loop's start
    if(turn[corners.back()] < turn[corners.front()]) corners.front() = corners.back();
    corners.pop_back();
    std::sort(corners.begin(), corners.end());
  }
  if(corners.empty()) return {c};
  std::vector<std::vector<std::size_t> > pieces;
  if(!closed) {
    std::size_t start = 0;
    for(std::size_t k : corners) {
      pieces.emplace_back(c.begin() + std::ptrdiff_t(start), c.begin() + std::ptrdiff_t(k) + 1);
      start = k;
    }
    pieces.emplace_back(c.begin() + std::ptrdiff_t(start), c.end());
    return pieces;
  }
  for(std::size_t i = 0; i < corners.size(); ++i) { // a loop: from each corner to the next
    const std::size_t from = corners[i], to = corners[(i + 1) % corners.size()];
    std::vector<std::size_t> piece{c[from]};
    for(std::size_t k = (from + 1) % n;; k = (k + 1) % n) {
      piece.push_back(c[k]);
      if(k == to) break;
    }
    pieces.push_back(piece);
  }
  return pieces;
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_CORNER_SPLIT_H
