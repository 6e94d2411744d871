// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The contrast filter: a line is kept where the normal jump across it stands out of the surface's own
// jump (the same discs across the mesh's edges), on meshes whose noise floor (median dihedral angle)
// turns the filter on, and, above a raised ROI threshold, where it is concentrated at the line, as at a
// crease and not across a rounded edge.

#ifndef CGAL_FEATURE_LINES_INTERNAL_CONTRAST_FILTER_H
#define CGAL_FEATURE_LINES_INTERNAL_CONTRAST_FILTER_H

#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/dihedral_angles.h>
#include <CGAL/Feature_lines/internal/order_statistics.h>
#include <CGAL/Feature_lines/internal/parallel.h>
#include <CGAL/Feature_lines/internal/valley_graph.h>
#include <CGAL/Feature_lines/internal/valley_roi.h>
#include <CGAL/Feature_lines/internal/valley_tuning.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// Disc walks per parallel task among the samples of the surface's own jump (each chain the filter
// measures is a task of its own).
constexpr std::ptrdiff_t contrast_discs_per_task = 32;

// The visit marks of one disc walk at a time, kept from one disc to the next (one per thread).
struct Disc_marks
{
  std::vector<std::size_t> stamp, front;
  std::size_t tag = 0;
};

// The work space of normal_jumps_radians: the vertex normals, computed once (the discs overlap), and
// the marks of a walk.
struct Disc_walk
{
  std::vector<Vec3> normal;
  Disc_marks marks;

  Disc_walk() = default;
  template <class Geometry>
  explicit Disc_walk(const Geometry& g) { prepare(g); }
  // Sizes the work space for g, once.
  template <class Geometry>
  void prepare(const Geometry& g)
  {
    if(marks.stamp.size() == g.number_of_vertices() && normal.size() == marks.stamp.size()) return;
    marks = fresh_marks(g.number_of_vertices());
    normal = g.vertex_normals();
  }
  // Marks for another thread's walks on the same mesh.
  Disc_marks fresh_marks() const { return fresh_marks(normal.size()); }

private:
  static Disc_marks fresh_marks(std::size_t n)
  {
    Disc_marks m;
    m.stamp.assign(n, 0);
    return m;
  }
};

// Angles in radians between the mean normals (weighted by vertex area) of the vertices within distance
// radii[k] of vertex i on either side of the plane through i normal to the tangent `across` (vertices
// closer than `contrast_band_fraction` × radii[k] to it are left out), one walk over the disc of the
// largest radius. Averaging over a disc, not one edge, keeps the slivers of CAD meshes, whose normals
// noise flips, from counting. Infinite where a side is empty: the faces around i are wider than the
// disc (the coarse parts of a graded mesh), and what cannot be measured does not count against a line.
// `normal`: the vertex normals of g.
template <class Geometry, std::size_t N>
std::array<double, N> normal_jumps_radians(const Geometry& g, const std::vector<Vec3>& normal, std::size_t i,
                                           const Vec3& across, const std::array<double, N>& radii, Disc_marks& m)
{
  const double r_max = *std::max_element(radii.begin(), radii.end());
  std::array<std::array<Vec3, 2>, N> side;
  for(auto& s : side) s.fill(Vec3::Zero());
  m.front.assign(1, i);
  m.stamp[i] = ++m.tag;
  for(std::size_t k = 0; k < m.front.size(); ++k) {
    const std::size_t v = m.front[k];
    const double s = (g.point(v) - g.point(i)).dot(across), d2 = (g.point(v) - g.point(i)).squaredNorm();
    for(std::size_t d = 0; d < N; ++d)
      if(d2 <= radii[d] * radii[d] && std::abs(s) > radii[d] * Valley_tuning::contrast_band_fraction)
        side[d][s > 0] += g.ring_area[v] * normal[v];
    for(int j : stiffness_column(g, v)) // the 1-ring of v, and v itself, stamped already
      if(m.stamp[j] != m.tag && (g.point(j) - g.point(i)).squaredNorm() <= r_max * r_max) { m.stamp[j] = m.tag; m.front.push_back(std::size_t(j)); }
  }
  std::array<double, N> jump;
  for(std::size_t d = 0; d < N; ++d)
    jump[d] = side[d][0].squaredNorm() == 0. || side[d][1].squaredNorm() == 0.
                  ? std::numeric_limits<double>::infinity()
                  : std::acos((std::max)(-1., (std::min)(1., side[d][0].normalized().dot(side[d][1].normalized()))));
  return jump;
}

// normal_jumps_radians for the one radius r.
template <class Geometry>
double normal_jump_radians(const Geometry& g, const std::vector<Vec3>& normal, std::size_t i, const Vec3& across,
                           double r, Disc_marks& m)
{
  return normal_jumps_radians<Geometry, 1>(g, normal, i, across, {r}, m)[0];
}

// The vertex nodes of chain c, each with the unit direction across c there (tangent to the surface;
// `normal`: the vertex normals).
inline std::vector<std::pair<std::size_t, Vec3> > directions_across(const Valley_graph& vg, const std::vector<std::size_t>& c,
                                                                    const std::vector<Vec3>& normal)
{
  std::vector<std::pair<std::size_t, Vec3> > measured;
  for(std::size_t k = 0; k < c.size(); ++k) {
    const Valley_graph::Node& a = vg.nodes[c[k]];
    if(a.support_size != 1) continue;
    const std::size_t i = a.support[0];
    const Vec3 tangent = vg.nodes[c[(std::min)(k + 1, c.size() - 1)]].point - vg.nodes[c[k > 0 ? k - 1 : 0]].point;
    const Vec3 across = normal[i].cross(tangent);
    if(across.squaredNorm() > 0.) measured.emplace_back(i, across.normalized());
  }
  return measured;
}

// Whether chain c is a crease rather than a rounded edge (`Valley_tuning::shallow_line_min_concentration`):
// the median along c of the normal jump across it with discs of radius `r_small` is at least that fraction
// of the median with discs of radius r. True if no jump is measured with both.
template <class Geometry>
bool concentrates_jump(const Geometry& g, const Valley_graph& vg, const std::vector<std::size_t>& c, double r_small,
                       double r, const std::vector<Vec3>& normal, Disc_marks& m)
{
  std::vector<double> narrow, wide;
  for(const auto& [i, across] : directions_across(vg, c, normal)) {
    const auto [a, b] = normal_jumps_radians<Geometry, 2>(g, normal, i, across, {r_small, r}, m);
    if(std::isfinite(a) && std::isfinite(b)) {
      narrow.push_back(a);
      wide.push_back(b);
    }
  }
  return narrow.empty() || median_in_place(narrow) >= Valley_tuning::shallow_line_min_concentration * median_in_place(wide);
}

// Whether chain c has a contrast of at least `min_radians`: the `contrast_percentile` of the normal jump
// across it at its vertex nodes (a high quantile: the jump dips at the corners and ends of a true crease)
// reaches it; true if no jump is measured. The jumps are measured in order along c until enough lie on
// one side of `min_radians` to decide, so the answer is that of the percentile of all of them.
template <class Geometry>
bool reaches_contrast(const Geometry& g, const Valley_graph& vg, const std::vector<std::size_t>& c, double r,
                      double min_radians, const std::vector<Vec3>& normal, Disc_marks& m)
{
  const std::vector<std::pair<std::size_t, Vec3> > measured = directions_across(vg, c, normal);
  const std::size_t n = measured.size();
  if(n == 0) return true;
  // The percentile is the q-th smallest jump (from 0): it reaches the minimum iff at most q jumps are below.
  const std::size_t q = (std::min)(n - 1, n * std::size_t(Valley_tuning::contrast_percentile) / 100);
  std::size_t below = 0, reaching = 0;
  for(const auto& [i, across] : measured) {
    if(normal_jump_radians(g, normal, i, across, r, m) < min_radians) {
      if(++below > q) return false;
    } else if(++reaching >= n - q) return true;
  }
  return true; // not reached: the last jump decides
}

// The samples of the surface's own contrast: the normal jumps of discs of radius r across the first edge of
// every k-th vertex, k such that about `contrast_surface_samples` vertices are measured (those measured, in
// the order of the vertices; the discs are walked in parallel).
template <class Geometry>
std::vector<double> surface_jump_samples(const Geometry& g, double r, Disc_walk& w)
{
  w.prepare(g);
  const std::size_t n = g.number_of_vertices(), step = (std::max)(std::size_t(1), n / Valley_tuning::contrast_surface_samples);
  std::vector<double> jump((n + step - 1) / step, std::numeric_limits<double>::infinity());
  parallel_for_each_index_with(std::ptrdiff_t(jump.size()), contrast_discs_per_task, [&w] { return w.fresh_marks(); },
                               [&](Disc_marks& m, std::ptrdiff_t k) {
    const std::size_t i = std::size_t(k) * step;
    for(int j : stiffness_column(g, i)) {
      if(std::size_t(j) == i) continue;
      const Vec3 across = w.normal[i].cross(g.point(std::size_t(j)) - g.point(i));
      if(across.squaredNorm() > 0.) jump[std::size_t(k)] = normal_jump_radians(g, w.normal, i, across.normalized(), r, m);
      break;
    }
  });
  jump.erase(std::remove_if(jump.begin(), jump.end(), [](double x) { return !std::isfinite(x); }), jump.end());
  return jump;
}

// The surface's own contrast in radians: the median of `surface_jump_samples()` that its noise and
// curvature alone would give; 0 if no jump can be measured. Discs within r of a crease see the crease,
// and on meshes with many creases (prisms, gears) they are a large part of the samples: their median is
// then above `Valley_tuning::rayleigh_median_per_lower_quartile` times their lower quartile, the median
// that noise alone would give with that quartile (the jump between two noisy mean normals is
// Rayleigh-distributed), and that is the estimate. Curvature alone narrows the spread, so on smooth
// surfaces the estimate is the median.
template <class Geometry>
double surface_normal_jump(const Geometry& g, double r, Disc_walk& w)
{
  std::vector<double> jumps = surface_jump_samples(g, r, w);
  if(jumps.empty()) return 0.;
  const double lower_quartile = kth_smallest(jumps, jumps.size() / 4);
  return (std::min)(median_in_place(jumps), Valley_tuning::rayleigh_median_per_lower_quartile * lower_quartile);
}

// The contrast that keeps a line whatever the noise, in radians: `max_contrast_degrees`, or under heavy
// noise `heavy_noise_contrast_floors` times the noise floor, at most `heavy_noise_max_contrast_degrees`.
inline double max_contrast_cap_radians(double noise_floor_radians)
{
  constexpr double degree = CGAL_PI / 180.;
  return (std::max)(Valley_tuning::max_contrast_degrees * degree,
                    (std::min)(Valley_tuning::heavy_noise_max_contrast_degrees * degree,
                               Valley_tuning::heavy_noise_contrast_floors * noise_floor_radians));
}

// The least normal jump a line needs to be kept, in radians: k = `contrast_threshold` times
// `contrast_surface_jumps` times the surface's own contrast with discs of radius r (k times the noise
// floor where that cannot be measured), at most `max_contrast_cap_radians()` (a crease that sharp is
// kept whatever the noise); 0, no filter, where k is 0 or the noise floor is below
// `contrast_noise_floor_degrees` (a clean mesh: its weak lines are real). `noise_floor_radians` < 0:
// the median dihedral angle of g. `w`: prepared here if the jump is measured.
template <class Geometry>
double min_contrast_radians(const Geometry& g, double contrast_threshold, double noise_floor_radians, double r, Disc_walk& w)
{
  if(!(contrast_threshold > 0)) return 0.;
  const double floor_radians = noise_floor_radians >= 0 ? noise_floor_radians : median_dihedral_angle(g);
  if(!(floor_radians >= Valley_tuning::contrast_noise_floor_degrees * CGAL_PI / 180.)) return 0.;
  const double surface = surface_normal_jump(g, r, w);
  const double unit = surface > 0 ? Valley_tuning::contrast_surface_jumps * surface : floor_radians;
  return (std::min)(max_contrast_cap_radians(floor_radians), contrast_threshold * unit);
}

// Whether chains of `vg` pass the contrast filter (every chain does where its minimum,
// `min_contrast_radians()` of `contrast_threshold` and `noise_floor_radians`, is 0) and, if their median z
// is at least `shallow_z`, the shallow-line test (`concentrates_jump()`; none where it is infinite).
// `h`: the mean edge length in g.point() units.
template <class Geometry>
struct Contrast_filter
{
  const Geometry& g;
  const Valley_graph& vg;
  double radius, small_radius, wide_radius; // of the discs, in g.point() units
  double shallow_z;
  Disc_walk walk; // before min_radians, which prepares it
  double min_radians;

  Contrast_filter(const Geometry& g, const Valley_graph& vg, double contrast_threshold, double noise_floor_radians,
                  double h, double shallow_z = std::numeric_limits<double>::infinity())
    : g(g), vg(vg), radius(Valley_tuning::contrast_radius_edges * h),
      small_radius(Valley_tuning::shallow_line_disc_edges * h),
      wide_radius(Valley_tuning::shallow_line_wide_disc_edges * h), shallow_z(shallow_z),
      min_radians(min_contrast_radians(g, contrast_threshold, noise_floor_radians, radius, walk))
  {
    if(min_radians > 0 || std::isfinite(shallow_z)) walk.prepare(g);
  }
  // Whether each of `chains` passes; the chains are measured in parallel, each with its thread's marks.
  std::vector<char> operator()(const std::vector<std::vector<std::size_t> >& chains) const
  {
    std::vector<char> keep(chains.size(), 1);
    if(!(min_radians > 0) && !std::isfinite(shallow_z)) return keep;
    parallel_for_each_index_with(std::ptrdiff_t(chains.size()), 1, [this] { return walk.fresh_marks(); },
                                 [&](Disc_marks& m, std::ptrdiff_t k) { keep[std::size_t(k)] = passes(chains[std::size_t(k)], m); });
    return keep;
  }

private:
  bool passes(const std::vector<std::size_t>& c, Disc_marks& m) const
  {
    if(min_radians > 0 && !reaches_contrast(g, vg, c, radius, min_radians, walk.normal, m)) return false;
    return !(std::isfinite(shallow_z) && shallow(c)) || concentrates_jump(g, vg, c, small_radius, wide_radius, walk.normal, m);
  }

  bool shallow(const std::vector<std::size_t>& c) const
  {
    std::vector<double> z;
    for(std::size_t n : c) z.push_back(vg.nodes[n].z);
    return median_in_place(z, -std::numeric_limits<double>::infinity()) >= shallow_z;
  }
};

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_CONTRAST_FILTER_H
