// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole pipeline of the paper: measure u0 (§5.1) -> canyon function z (§3) -> valley
// lines (§4) -> polylines.

#ifndef CGAL_FEATURE_LINES_DETECT_FEATURE_LINES_H
#define CGAL_FEATURE_LINES_DETECT_FEATURE_LINES_H

#include <CGAL/Feature_lines/Measure.h>
#include <CGAL/Feature_lines/Smoothing_discretization.h>
#include <CGAL/Feature_lines/canyon_function.h>
#include <CGAL/Feature_lines/measure_functions.h>
#include <CGAL/Feature_lines/named_parameters.h>
#include <CGAL/Feature_lines/valley_lines.h>
#include <CGAL/Feature_lines/internal/Input_analysis.h>
#include <CGAL/Feature_lines/internal/Mesh_statistics.h>
#include <CGAL/Feature_lines/internal/Refined_surface.h>
#include <CGAL/Feature_lines/internal/pipeline_stages.h>

#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Feature_lines {

/*!
 * \ingroup PkgFeatureLinesRef
 * \brief detects the feature lines of `tm`: the discontinuities of a measure function u0, found by
 * the Ambrosio–Tortorelli approximation of the Mumford–Shah functional on the surface (§3) and
 * extracted as valley lines of the canyon function z (§4).
 *
 * The call is: check the parameters → analyze the input (its regime) → refine it if coarse → compute u0 (a
 * built-in `Measure` or a user map) → `compute_canyon_function()` where the lines read z →
 * `extract_valley_lines()` or lines on input edges; one geometry is computed once and shared. The
 * user manual's "Architecture" section lists the stages and regimes. All named parameters of
 * those functions are accepted; the ones below are specific to the pipeline.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` (e.g. `Surface_mesh`, `Polyhedron_3`)
 * \tparam PolylineOutputIterator an output iterator accepting `std::vector<GT::Point_3>` (closed iff `front() == back()`)
 *
 * \param tm the triangle mesh
 * \param out receives the polylines
 * \param np optional named parameters:
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{measure} \cgalParamDescription{the built-in measure u0, when no `vertex_measure_map` is given}
 *     \cgalParamType{`Measure`} \cgalParamDefault{`Measure::NORMALS` (the paper's default is `Measure::MEAN_CURVATURE`;
 *     the normal field is much more robust to noise on the quality benchmark)} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_measure_map} \cgalParamDescription{a user measure u0: scalar, or vector valued (k channels, one z)}
 *     \cgalParamType{a `ReadablePropertyMap` from vertices to a floating-point type, a `Vector_3` or `std::array<FT,k>`}
 *     \cgalParamDefault{none: the built-in `measure` is used} \cgalParamNEnd
 *   \cgalParamNBegin{camera_position} \cgalParamDescription{the perspective camera of `Measure::CONTOUR`, `Measure::CONTOUR_BAND` and `Measure::VIEW_ALIGNMENT`}
 *     \cgalParamType{`GT::Point_3`} \cgalParamDefault{none (required by those measures)} \cgalParamNEnd
 *   \cgalParamNBegin{contour_threshold} \cgalParamDescription{\f$\delta\f$ of (5.1), for `Measure::CONTOUR_BAND`}
 *     \cgalParamType{`double` in (0, 1]} \cgalParamDefault{\f$\cos(3\pi/8)\f$} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_color_map} \cgalParamDescription{per-vertex sRGB colours for `Measure::LIGHTNESS`}
 *     \cgalParamType{a `ReadablePropertyMap` to `CGAL::IO::Color` or an array of three 0..255 channels} \cgalParamNEnd
 *   \cgalParamNBegin{measure_scale} \cgalParamDescription{factor applied to u0 (see `compute_canyon_function()`)}
 *     \cgalParamDefault{per measure: 0.5/`edge_length_unit` for normals, 1 for mean curvature, `edge_length_unit` for Gaussian curvature, 1/`edge_length_unit`
 *     for the contour measures and view alignment, 1/(25 `edge_length_unit`) for lightness (a jump of 25 L* acts like a 1 rad crease),
 *     1 for a user map} \cgalParamNEnd
 *   \cgalParamNBegin{refinement} \cgalParamDescription{a coarse mesh is split by midpoint subdivision (the surface
 *     is unchanged) until its mean edge length is at most this fraction of the bounding-box diagonal, within a face
 *     limit (on noisy input, one subdivision less where two or more are needed and that ends nearer to it on a
 *     log scale, and none for a uniform mildly noisy mesh within √2 of it); what is done on the refined mesh
 *     depends on the regime of the input (see the user manual, "Architecture"); on noisy input, a valley line traced
 *     on the refined mesh is moved onto the chain of input edges it runs along where that chain is plainly a crease.
 *     Lines are reported on the input surface and the output maps hold the values at the input vertices. 0 disables it.}
 *     \cgalParamType{double >= 0} \cgalParamDefault{0.01} \cgalParamNEnd
 *   \cgalParamNBegin{sharp_edge_angle} \cgalParamDescription{on clean CAD tessellations, and on coarse meshes that are
 *     noisy with a noise floor that flips normals, the creases are input edges, which lines traced on the refined mesh
 *     only run beside: there the lines are chains of input edges with a dihedral angle of at least this many degrees
 *     (and, under noise, in the canyon of z; see the user manual, "Architecture"). A negative value chooses it: on
 *     clean input the gap of the histogram of the input's dihedral angles, together with the edges of at least 12°
 *     that bend alone (no edge beside them bending alike, or more without being a crease, as the strips of a
 *     tessellated fillet do); on noisy coarse
 *     meshes of well-shaped triangles 1.5 times the noise floor (the median dihedral angle), between 30° and 60°,
 *     where a tenth of the edges or more bend by less than half of it (noise, not a polyhedron of creases); else
 *     30°. T(C)
 *     does not filter lines on input edges. 0 traces valley lines on all meshes and leaves them where they are traced.}
 *     \cgalParamType{double at most 180} \cgalParamDefault{automatic (-1) with `Measure::NORMALS`, 0 otherwise} \cgalParamNEnd
 *   \cgalParamNBegin{contrast_threshold} \cgalParamDescription{as in `extract_valley_lines()`; the noise floor that turns
 *     it on is that of the input mesh, the surface's own jump that of the mesh the lines are traced on} \cgalParamDefault{1 with `Measure::NORMALS` (on noisy coarse CAD meshes it drops lines along noisy
 *     edges; on the quality benchmark it leaves the clean rows as they are), 0 otherwise} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_canyon_map} \cgalParamDescription{receives z (computed for it on clean coarse meshes,
 *     whose lines do not read it)} \cgalParamType{a `WritablePropertyMap` to a floating-point type}
 *     \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_smoothed_map} \cgalParamDescription{receives u, in the units of u0}
 *     \cgalParamType{a `WritablePropertyMap` with the value type of u0} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{verbose} \cgalParamDescription{print the regime of the input with the statistics that chose it,
 *     and a summary with timings, to `std::cerr`} \cgalParamType{bool}
 *     \cgalParamDefault{false} \cgalParamNEnd
 *   \cgalParamNBegin{alpha, beta, gamma, epsilon, time_step, number_of_iterations, convergence_tolerance, visitor,
 *     discretization, edge_length_unit, sparse_linear_solver, smoothing_solver, canyon_solver}
 *     \cgalParamDescription{as in `compute_canyon_function()`} \cgalParamNEnd
 *   \cgalParamNBegin{roi_threshold, saliency_threshold, interpolation, snap_to_vertices, gap_bridging, spur_length}
 *     \cgalParamDescription{as in `extract_valley_lines()`; T(C) does not filter lines on input edges (see `sharp_edge_angle`);
 *     on refined input under mild noise (a median dihedral angle below 18°) the ROI threshold is multiplied by 4/3, as the
 *     refined run's factors make the valleys of z shallower (see the user manual, "Architecture"). `roi_threshold`
 *     not given or negative: automatic, 0.15, and where the contrast filter is on (by default with the normals measure)
 *     on input traced without refinement with a noise floor of 8–25° it is raised to 0.75 × the median of z where that is
 *     larger, so that creases of 15–30° are found;
 *     a line found only above 0.15 is kept if its normal jump is concentrated at it, as at a crease and not across a
 *     rounded edge (user manual, "Architecture")} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map, geom_traits} \cgalParamDescription{as usual in \cgal} \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns the output iterator past the last polyline.
 * \throws std::invalid_argument on non-triangle faces, non-finite coordinates or measure values, a parameter out of
 *         range, or a measure whose input is missing (camera, colours).
 * \throws std::runtime_error if a linear solver fails.
 * \warning floating-point linear algebra.
 */
template <class TriangleMesh, class PolylineOutputIterator, class NP = parameters::Default_named_parameters>
PolylineOutputIterator detect_feature_lines(const TriangleMesh& tm, PolylineOutputIterator out,
                                            const NP& np = parameters::default_values())
{
  typedef typename GetGeomTraits<TriangleMesh, NP>::type GT;
  internal::Pipeline_timings timings;
  const auto start = internal::Pipeline_timings::Clock::now();

  internal::Pipeline_settings settings = internal::pipeline_settings(np);
  const auto input = internal::geometry_from_parameters(tm, np, settings.unit);
  if(input.number_of_faces() == 0) return out;
  const internal::Surface_geometry& input_core = input; // the stages that need no vertex handles read this
  const internal::Mesh_statistics<internal::Surface_geometry> statistics(input_core);
  internal::Input_analysis analysis = internal::analyze_input(statistics, settings.request);
  const bool refine = analysis.needs_refined_surface(internal::asks_for_canyon_outputs<NP>());
  const std::unique_ptr<const internal::Refined_surface> fine =
      refine ? internal::refine_surface(input_core, analysis.statistics.refinement_levels, settings.unit) : nullptr;
  if(refine && !fine) analysis = internal::without_refinement(analysis); // not manifold
  if(settings.valley.contrast_threshold > 0) settings.valley.noise_floor_radians = statistics.median_dihedral_angle_radians();
  timings.geometry = internal::Pipeline_timings::since(start);

  const std::vector<std::vector<internal::Vec3> > lines =
      fine ? internal::regime_lines(*fine, input, analysis, settings, np, timings)
           : internal::regime_lines(internal::Input_surface(input_core), input, analysis, settings, np, timings);

  double length = 0.;
  internal::write_polylines<typename GT::Point_3>(lines, out, length);
  if(settings.verbose)
    internal::report(analysis, timings, fine ? fine->geometry().number_of_vertices() : 0, lines.size(), length);
  return out;
}

} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_DETECT_FEATURE_LINES_H
