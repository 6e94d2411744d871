// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// §4 of the paper: feature lines as the valley lines of the canyon function z inside the ROI z < ϵ,
// composed from its stages:
//   valley_roi.h           the ROI z < ϵ (§4.4), its rings
//   valley_fit.h           (4.1)-(4.2) quadratic fit, eigen-decomposition, μ1 ← μ1/(2λ1)
//   valley_tracing.h       (4.3)-(4.4) edge tests and interpolation, or valley points snapped to vertices
//   valley_graph_repair.h  connection of the dashed lines the literal tests give (the manual's "Tracing")
//   valley_graph.h         polylines split at junctions, closed loops, saliency T(C)
//   contrast_filter.h      the normal jump across a line against the noise floor (dihedral_angles.h)
//   gap_join.h             lines joined across short gaps between facing free ends
//   corner_split.h         lines split where they turn sharply
// Their tuned constants are in valley_tuning.h. All lengths are measured in mean edge lengths h, so
// results do not depend on the units. Only the ROI is visited: on a big mesh it is a few % of the vertices.

#ifndef CGAL_FEATURE_LINES_INTERNAL_VALLEY_EXTRACTION_H
#define CGAL_FEATURE_LINES_INTERNAL_VALLEY_EXTRACTION_H

#include <CGAL/Feature_lines/internal/Surface_geometry.h>
#include <CGAL/Feature_lines/internal/contrast_filter.h>
#include <CGAL/Feature_lines/internal/corner_split.h>
#include <CGAL/Feature_lines/internal/dihedral_angles.h>
#include <CGAL/Feature_lines/internal/gap_join.h>
#include <CGAL/Feature_lines/internal/order_statistics.h>
#include <CGAL/Feature_lines/internal/redundant_lines.h>
#include <CGAL/Feature_lines/internal/valley_fit.h>
#include <CGAL/Feature_lines/internal/valley_graph.h>
#include <CGAL/Feature_lines/internal/valley_graph_repair.h>
#include <CGAL/Feature_lines/internal/valley_roi.h>
#include <CGAL/Feature_lines/internal/valley_tracing.h>
#include <CGAL/Feature_lines/internal/valley_tuning.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

struct Valley_options
{
  double roi_threshold = 0.15;     // ϵ of §4.4: the ROI is z < ϵ
  double saliency_threshold = 5.;  // T(C) in mean edge lengths; 0 keeps every line
  bool nearest_interpolation = false;
  bool snap_to_vertices = true;    // vertex-based tracing instead of the edge tests (4.3)-(4.4)
  double gap_bridging = 2.5;       // longest bridged gap, in mean edge lengths; 0: off
  double spur_length = 2.;         // dangling branches shorter than this are removed; 0: off
  // Contrast filter (k; 0: off, contrast_filter.h): a line is dropped when the normal jump across it
  // is below k × the noise floor, the median dihedral angle of the input's edges. On noisy coarse CAD
  // meshes the refined mesh turns noisy edges into lines as long as the creases (the T(C) filter
  // cannot tell them apart); their normal jump is lower. 0 here, default_contrast_threshold in
  // detect_feature_lines with Measure::NORMALS.
  double contrast_threshold = 0.;
  double noise_floor_radians = -1.; // that median; < 0: of the mesh the lines are traced on
  // The ROI threshold is raised to this fraction of the median of z where that is larger (0: never), and
  // the lines whose median z is at least `roi_threshold` must pass the shallow-line test (contrast_filter.h).
  double roi_median_fraction = 0.;
};

// Default of `contrast_threshold` in detect_feature_lines with the normals measure (benchmark/README.md,
// "Contrast filter").
constexpr double default_contrast_threshold = 1.;

inline void check_valley_options(const Valley_options& o, const char* function)
{
  auto check = [&](double x, const char* name) {
    if(!(x >= 0) || !std::isfinite(x))
      throw std::invalid_argument(std::string("CGAL::Feature_lines::") + function + ": `" + name +
                                  "` must be a finite number >= 0, got " + std::to_string(x));
  };
  check(o.roi_threshold, "roi_threshold");
  check(o.saliency_threshold, "saliency_threshold");
  check(o.gap_bridging, "gap_bridging");
  check(o.spur_length, "spur_length");
  check(o.contrast_threshold, "contrast_threshold");
  check(o.roi_median_fraction, "roi_median_fraction");
}

/// The threshold of the ROI z < ϵ: `o.roi_threshold`, or `o.roi_median_fraction` times the median of z where
/// that is larger.
inline double raised_roi_threshold(const std::vector<double>& z, const Valley_options& o)
{
  if(!(o.roi_median_fraction > 0) || z.empty()) return o.roi_threshold;
  std::vector<double> sample = z;
  return (std::max)(o.roi_threshold, o.roi_median_fraction * median_in_place(sample));
}

// The Keep of filtered_polylines() that accepts every chain.
struct Keep_all_chains
{
  std::vector<char> operator()(const std::vector<std::vector<std::size_t> >& chains) const
  {
    return std::vector<char>(chains.size(), 1);
  }
};

// The chains of vg with T(C) >= `saliency_threshold` that `keep` accepts (`keep(chains)`: whether each is
// kept, as `Keep_all_chains`), without the short lines beside
// others where `drop_redundant` (valley lines: `redundant_lines.h`), re-chained (a junction left with two
// lines becomes an inner point), joined across gaps of at most `gap_join_factor` × `gap_bridging` between
// facing free ends (none if 0) and split at corners; `h`: the mean edge length of T(C) and of the gaps.
template <class Keep>
std::vector<std::vector<Vec3> > filtered_polylines(const Valley_graph& vg, double saliency_threshold, double gap_bridging,
                                                   double h, const Keep& keep, bool drop_redundant,
                                                   std::vector<double>* saliency_out = nullptr)
{
  Valley_graph kept = vg;
  for(auto& a : kept.adjacency) a.clear();
  std::vector<std::vector<std::size_t> > salient;
  for(auto& c : chain_polylines(vg))
    if(saliency(vg, c, h) >= saliency_threshold) salient.push_back(std::move(c));
  const std::vector<char> accepted = keep(salient);
  for(std::size_t s = 0; s < salient.size(); ++s)
    if(accepted[s])
      for(std::size_t k = 0; k + 1 < salient[s].size(); ++k) kept.add_segment(salient[s][k], salient[s][k + 1]);
  if(drop_redundant)
    drop_redundant_lines(kept, Valley_tuning::redundant_offset_edges * h, Valley_tuning::redundant_max_length_edges * h);
  std::vector<std::vector<Vec3> > lines;
  std::vector<std::vector<std::size_t> > chains = chain_polylines(kept);
  if(gap_bridging > 0) chains = join_across_gaps(kept, chains, h, Valley_tuning::gap_join_factor * gap_bridging);
  for(const auto& chain : chains)
    for(const auto& c : split_at_corners(kept, chain, h)) {
      std::vector<Vec3> line;
      for(std::size_t n : c) line.push_back(kept.nodes[n].point);
      lines.push_back(line);
      if(saliency_out) saliency_out->push_back(saliency(kept, c, h));
    }
  return lines;
}

inline void check_canyon_values(const std::vector<double>& z, std::size_t n, const char* function)
{
  if(z.size() != n)
    throw std::invalid_argument(std::string("CGAL::Feature_lines::") + function + ": expected " +
                                std::to_string(n) + " canyon values, got " + std::to_string(z.size()));
  for(std::size_t i = 0; i < n; ++i)
    if(!std::isfinite(z[i]))
      throw std::invalid_argument(std::string("CGAL::Feature_lines::") + function +
                                  ": the canyon function z is NaN or infinite at vertex " + std::to_string(i));
}

/// Valley polylines of `z` (one value per contiguous vertex index), in input coordinates;
/// a closed polyline has front()==back(). `saliency_out` (optional) receives T(C) of each line.
/// A `Discrete_geometry` of any mesh type converts to `g`: the extraction is compiled once for all.
template <class T>
std::vector<std::vector<Vec3> > extract_valley_polylines(const Basic_surface_geometry<T>& g, const std::vector<double>& z,
                                                         const Valley_options& o,
                                                         std::vector<double>* saliency_out = nullptr)
{
  check_valley_options(o, "extract_valley_lines");
  check_canyon_values(z, g.number_of_vertices(), "extract_valley_lines");
  const double h = g.mean_edge_length;         // input units
  const double h_fit = g.mean_edge_length * g.scale; // the same length in g.point() units
  if(g.faces.empty() || !(h > 0)) return {};

  const double roi = raised_roi_threshold(z, o);
  Valley_roi t = valley_roi(g, z, roi);
  fit_valley_frames(g, t, z, h_fit);

  Valley_graph vg;
  if(o.snap_to_vertices) {
    trace_vertex_valleys(vg, g, t, z);
    if(o.spur_length > 0) break_small_cycles(vg); // the spurs it leaves need pruning
  } else trace_edge_valleys(vg, g, t, z, o.nearest_interpolation);
  prune_spurs(vg, o.spur_length, h); // first, so that spur ends attract no bridges
  bridge_gaps(vg, t, o.gap_bridging, h);
  if(o.snap_to_vertices && o.gap_bridging > 0) join_touching_lines(vg, t);
  prune_spurs(vg, o.spur_length, h);
  contract_short_links(vg, o.spur_length, h);

  const Contrast_filter<Basic_surface_geometry<T> > contrast(
      g, vg, o.contrast_threshold, o.noise_floor_radians, h_fit,
      roi > o.roi_threshold ? o.roi_threshold : std::numeric_limits<double>::infinity());
  return filtered_polylines(vg, o.saliency_threshold, o.gap_bridging, h, contrast, o.spur_length > 0, saliency_out);
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_VALLEY_EXTRACTION_H
