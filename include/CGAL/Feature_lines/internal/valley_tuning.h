// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tuned constants of the valley extraction (§4 of the paper), each named with its unit, in one place.

#ifndef CGAL_FEATURE_LINES_INTERNAL_VALLEY_TUNING_H
#define CGAL_FEATURE_LINES_INTERNAL_VALLEY_TUNING_H

#include <cstddef>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// Lengths are in mean edge lengths h ("_edges"); z is the canyon function, without unit.
struct Valley_tuning
{
  // ---- quadratic fit (4.1)-(4.2), valley_fit.h
  // Relative pivot threshold of the QR factorization of the fit's least-squares system.
  static constexpr double fit_relative_rank_tolerance = 1e-8;
  // λ1 (z per squared mean edge length) at or below which z has no valley across the vertex.
  static constexpr double min_lambda1_per_edge2 = 1e-6;
  // A fixed generic unit direction that orients ẽ1 the same way at neighbouring vertices.
  static constexpr double e1_reference_direction[3] = {0.8017837, 0.5345225, 0.2672612};

  // ---- vertex tracing, valley_tracing.h
  // Values of z closer than this are tied.
  static constexpr double z_tie = 1e-9;
  // The Hessian of the fit says which way is across where (λ1 - λ2) > this × (|λ1| + |λ2|).
  static constexpr double min_anisotropy_ratio = 0.3;
  // An edge runs along the valley where |cos(edge, ẽ1)| is below this (more than about 26° away from ẽ1).
  static constexpr double max_across_cosine = 0.9;

  // ---- graph repair, valley_graph_repair.h
  // Cycles of at most this many segments are broken (the ladder of a band two vertices wide).
  static constexpr int ladder_cycle_segments = 5;
  // Rings searched around a free end beyond the ceiling of the gap (in mean edge lengths) bridged.
  static constexpr int bridge_extra_rings = 1;
  // A bridge within one line only closes a loop: its ends must have no other path of at most this
  // many segments per searched ring (one more ring counted).
  static constexpr int loop_detour_segments_per_ring = 4;
  // A bridge continues a line within this cosine of its end direction (60°).
  static constexpr double bridge_cone_cosine = 0.5;
  // A bridge passing closer than this to a node of another line goes through it.
  static constexpr double bridge_crossing_distance_edges = 0.75;
  // ... where that node projects inside the bridge, between these fractions of its length.
  static constexpr double bridge_crossing_min_fraction = 0.1;
  static constexpr double bridge_crossing_max_fraction = 0.9;
  // Rounds of spur pruning (each removes one prong per junction).
  static constexpr int spur_pruning_passes = 8;

  // ---- corner split, corner_split.h
  // A line is split where it turns by more than this, measured over both chord lengths below.
  static constexpr double corner_angle_degrees = 70.;
  static constexpr double corner_chord_edges = 4.;
  static constexpr double corner_wide_chord_edges = 8.;

  // ---- gap join, gap_join.h
  // Lines whose free ends are at most this many times `gap_bridging` apart and face each other, each
  // within the cone below of the direction in which it leaves its end (its chord of
  // `corner_chord_edges`), are joined (10 mean edge lengths with the default gap_bridging of 2.5).
  static constexpr double gap_join_factor = 4.;
  static constexpr double gap_join_cone_degrees = 45.;
  // Across gaps up to this many mean edge lengths the ends need only point at each other (their two
  // directions within the cone above): there the noise of the ends' positions sets the gap's direction.
  static constexpr double gap_join_near_edges = 3.;

  // ---- redundant lines, redundant_lines.h
  // Valley lines of at most this length whose every node lies within the offset below of another line
  // are dropped: under noise, short branches and loops beside a crease's line cut it at their junctions.
  static constexpr double redundant_max_length_edges = 20.;
  static constexpr double redundant_offset_edges = 2.;

  // ---- contrast filter, contrast_filter.h
  // Radius of the discs on either side of a line whose mean normals are compared (a disc with no vertex
  // on a side, inside faces wider than it, measures nothing).
  static constexpr double contrast_radius_edges = 4.;
  // Vertices closer to the plane across the line than this fraction of the radius belong to neither side.
  static constexpr double contrast_band_fraction = 0.125;
  // The contrast of a line is this percentile of the normal jump along it.
  static constexpr int contrast_percentile = 75;
  // The least contrast is k (`contrast_threshold`) times `contrast_surface_jumps` times the surface's own
  // contrast: the median normal jump across one edge, without the creases, at about `contrast_surface_samples`
  // vertices spread over the mesh, measured as a line's contrast is. It holds what a line must stand out of, in the
  // filter's own units: the noise that the discs do not average out, and the curvature within a disc.
  static constexpr double contrast_surface_jumps = 4.;
  static constexpr std::size_t contrast_surface_samples = 3000;
  // The median of a Rayleigh distribution over its lower quartile, sqrt(ln 2 / ln(4/3)): the surface's own
  // contrast is estimated from the lower quartile of the samples, which the creases do not reach.
  static constexpr double rayleigh_median_per_lower_quartile = 1.5522;
  // A line whose normal jump reaches this is kept, whatever the noise...
  static constexpr double max_contrast_degrees = 45.;
  // ...unless the noise floor times this factor is higher, up to `heavy_noise_max_contrast_degrees`: where
  // the median edge bends by 40° and more, the valley lines of the noise itself reach jumps of 45°.
  static constexpr double heavy_noise_contrast_floors = 1.2;
  static constexpr double heavy_noise_max_contrast_degrees = 60.;
  // Regime rule: the filter acts only where the noise floor (median dihedral angle) reaches this;
  // below it the mesh is clean and its weak lines are real.
  static constexpr double contrast_noise_floor_degrees = 10.;

  // ---- shallow lines, contrast_filter.h
  // Where the ROI threshold is raised above ϵ (`Valley_options::roi_median_fraction`), a line whose median
  // z is at least ϵ must be a crease, not a rounded edge: the normal jump across it with discs of the first
  // radius is at least `shallow_line_min_concentration` of the jump with discs of the second (medians along
  // the line). A crease turns the normal at the line, so both discs see all of its jump; a fillet wider
  // than the discs turns it across its width, and the narrower discs see about half as much. Discs of 3
  // edges and more average the noise of σ = .15 mean edges out.
  static constexpr double shallow_line_disc_edges = 3.;
  static constexpr double shallow_line_wide_disc_edges = 6.;
  static constexpr double shallow_line_min_concentration = 0.9;

  // ---- routes on input edges, input_edge_routes.h (lengths in input edges along the line: the mean length
  // of the edges at the input vertices nearest to it, at least the mean input edge)
  // A valley line of refined input is searched for a chain of input edges within this distance of it, from
  // its ends where they lie inside an input edge and from the vertices within `route_end_edges` of them (at
  // `route_end_weight` times their distance from them).
  static constexpr double route_corridor_edges = 1.5;
  static constexpr double route_end_edges = 1.5;
  static constexpr double route_end_weight = 2.;
  // An end lies inside an input edge (where the refinement put a vertex) within this many mean input edges.
  static constexpr double route_on_edge_tolerance = 1e-9;
  // The unit along a line is measured at this many of its points; vertices farther than
  // `route_wide_cell_edges` mean input edges are looked up in cells that wide.
  static constexpr std::size_t route_scale_samples = 16;
  static constexpr double route_wide_cell_edges = 4.;
  // An edge costs its length times 1 + this times (its midpoint's distance from the line)²: the chain keeps
  // to the line...
  static constexpr double route_offset_weight = 4.;
  // ...less this fraction where the edge bends by `route_crease_degrees` or more (in proportion below): of
  // two chains along the line, the one on the crease.
  static constexpr double route_bend_discount = 0.8;
  static constexpr double route_crease_degrees = 60.;
  // The chain replaces the line only if it is plainly a crease: at least this share of its length on edges
  // that bend by `crease_bent_floors()` times the input's noise floor or more, and at least
  // `route_min_length_ratio` of the line's length (a chain across a large face cuts the line short). The
  // line runs on refined edges, which zigzag beside an input edge by up to 45°: up to √2 times as long.
  static constexpr double route_bent_share = 0.6;
  static constexpr double route_min_length_ratio = 0.7;
  // A line whose chain runs this share of its length on the segments of earlier chains is dropped.
  static constexpr double route_redundant_share = 0.5;

  // ---- continuations along input edges, input_edge_growth.h
  // A line on input edges goes on along the input edges that turn by at most `growth_turn_degrees` (degrees)
  // from the edge before and bend by `crease_bent_floors()` noise floors or more and by `growth_crease_share`
  // of the line's median bend or more (a crease's angle varies along it by the noise, and a valley line is
  // the evidence that it runs on).
  static constexpr double growth_turn_degrees = 40.;
  static constexpr double growth_crease_share = 0.5;

  // ---- what the routes and the continuations take for a crease's input edge
  // An input edge that bends by this many noise floors or more, on input subdivided once...
  static constexpr double crease_bent_floors_once = 2.;
  // ...and this many where it is subdivided `deep_refinement_levels` times or more: an input edge is then 4
  // or more refined edges long, and a valley line along it says more of where the crease runs (with one
  // subdivision, 1.5 floors let the noise lines of heavily noised fine meshes onto input edges).
  static constexpr double crease_bent_floors_deep = 1.5;
  static constexpr int deep_refinement_levels = 2;
  static constexpr double crease_bent_floors(int refinement_levels)
  {
    return refinement_levels >= deep_refinement_levels ? crease_bent_floors_deep : crease_bent_floors_once;
  }
};

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_VALLEY_TUNING_H
