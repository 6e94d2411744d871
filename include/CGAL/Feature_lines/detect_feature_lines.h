// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole pipeline of the paper: measure u0 (§5.1) -> canyon function z (§3) -> valley
// lines (§4) -> polylines.

#ifndef CGAL_FEATURE_LINES_DETECT_FEATURE_LINES_H
#define CGAL_FEATURE_LINES_DETECT_FEATURE_LINES_H

#include <CGAL/Feature_lines/canyon_function.h>
#include <CGAL/Feature_lines/measure_functions.h>
#include <CGAL/Feature_lines/named_parameters.h>
#include <CGAL/Feature_lines/valley_lines.h>
#include <CGAL/Feature_lines/internal/pipeline_measure.h>
#include <CGAL/Feature_lines/internal/input_edge_lines.h>
#include <CGAL/Feature_lines/internal/refinement.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <type_traits>
#include <iostream>
#include <vector>

namespace CGAL {
namespace Feature_lines {

/*!
 * \ingroup PkgFeatureLinesRef
 * \brief detects the feature lines of `tm`: the discontinuities of a measure function u0, found by
 * the Ambrosio–Tortorelli approximation of the Mumford–Shah functional on the surface (§3) and
 * extracted as valley lines of the canyon function z (§4).
 *
 * The call is `compute` u0 (a built-in `Measure` or a user map) → `compute_canyon_function()` →
 * `extract_valley_lines()`, with one geometry computed once and shared. All named parameters of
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
 *   \cgalParamNBegin{refinement} \cgalParamDescription{the mesh is split by midpoint subdivision (the surface is
 *     unchanged) until its mean edge length is at most this fraction of the bounding-box diagonal, or it would exceed
 *     250,000 faces; on a refined mesh β is multiplied by 4 and u0 by 1/2. Lines are reported on the input surface and
 *     the output maps hold the values at the input vertices. 0 disables it.}
 *     \cgalParamType{double >= 0} \cgalParamDefault{0.01} \cgalParamNEnd
 *   \cgalParamNBegin{sharp_edge_angle} \cgalParamDescription{on a clean coarse mesh (refined, and the dihedral angles of
 *     its edges noise-free: a median below 8°, or at least 15% of them below 1°, or less than 5% of them in [5°, 30°), as
 *     on a regular polyhedron) the creases are input edges, which lines traced on the refined mesh only run beside:
 *     there the lines are the chains of input edges with a dihedral angle of at least this many degrees, pruned and
 *     split at corners as valley lines are (the canyon does not filter them: there is no noise to remove).
 *     Chosen automatically (a negative value), it is the gap of the histogram of the input's dihedral angles: over 1°
 *     bins from 10° up, the stretch with the most bins holding no angle below a bin with at least max(3, 0.5% of the
 *     angles), a tenth of the way up it; 30° where no stretch has 5 empty bins. On a noisy coarse mesh whose thin
 *     triangles the noise flips (mean edge at least 7% of the bounding-box diagonal, median dihedral angle at least
 *     30°) the lines are the input edges of at least this angle (30° when automatic) that lie in the canyon (mean z
 *     over the refined vertices inside the edge below 0.5) and, where the triangles are thin (the first quartile of
 *     their quality 4√3 area / Σ squared edge lengths below 0.5), fold by at least 1.5 times the median fold of the
 *     input's edges or 0.6 mean edge lengths (the fold: the larger distance of a face's far corner from the other
 *     face's plane). T(C) filters neither kind of lines on input edges. 0 traces valley lines on all meshes.}
 *     \cgalParamType{double at most 180} \cgalParamDefault{automatic (-1) with `Measure::NORMALS`, 0 otherwise} \cgalParamNEnd
 *   \cgalParamNBegin{contrast_threshold} \cgalParamDescription{as in `extract_valley_lines()`; the noise floor is that of
 *     the input mesh} \cgalParamDefault{1 with `Measure::NORMALS` (on noisy coarse CAD meshes it drops lines along noisy
 *     edges; on the quality benchmark it leaves the clean rows as they are), 0 otherwise} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_canyon_map} \cgalParamDescription{receives z} \cgalParamType{a `WritablePropertyMap` to a floating-point type}
 *     \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_smoothed_map} \cgalParamDescription{receives u, in the units of u0}
 *     \cgalParamType{a `WritablePropertyMap` with the value type of u0} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{verbose} \cgalParamDescription{print a summary with timings to `std::cerr`} \cgalParamType{bool}
 *     \cgalParamDefault{false} \cgalParamNEnd
 *   \cgalParamNBegin{alpha, beta, gamma, epsilon, time_step, number_of_iterations, convergence_tolerance, visitor,
 *     discretization, edge_length_unit, sparse_linear_solver, smoothing_solver, canyon_solver}
 *     \cgalParamDescription{as in `compute_canyon_function()`} \cgalParamNEnd
 *   \cgalParamNBegin{roi_threshold, saliency_threshold, interpolation, snap_to_vertices, gap_bridging, spur_length}
 *     \cgalParamDescription{as in `extract_valley_lines()`; T(C) does not filter lines on input edges (see `sharp_edge_angle`)} \cgalParamNEnd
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
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NP>::type GT;
  typedef typename GT::Point_3 Point;
  typedef std::chrono::steady_clock Clock;
  auto seconds = [](Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); };
  const bool verbose = choose_parameter(get_parameter(np, CGAL::internal_np::verbose), false);

  const auto t0 = Clock::now();
  const double unit = internal::edge_length_unit(np);
  // The contrast filter reads the geometry: on by default only where u0 is the normal field.
  constexpr bool user_measure = !parameters::is_default_parameter<NP, internal_np::vertex_measure_map_t>::value;
  const bool normals = !user_measure && choose_parameter(get_parameter(np, internal_np::measure), Measure::NORMALS) == Measure::NORMALS;
  internal::Valley_options valley =
      internal::valley_options_from_parameters(np, normals ? internal::default_contrast_threshold : 0.);
  internal::check_valley_options(valley, "detect_feature_lines");
  const internal::Canyon_parameters canyon = internal::canyon_parameters(np);
  const double relative_edge = choose_parameter(get_parameter(np, internal_np::refinement), 0.01);
  if(!(relative_edge >= 0 && std::isfinite(relative_edge)))
    throw std::invalid_argument("CGAL::Feature_lines::detect_feature_lines: refinement must be >= 0 (0 disables it)");
  const auto input = internal::geometry_from_parameters(tm, np, unit);
  if(input.number_of_faces() == 0) return out;
  const int levels = internal::refinement_levels(input, relative_edge, internal::max_refined_faces);
  const std::optional<internal::Refinement> refined =
      levels > 0 ? internal::refine(input, levels) : std::optional<internal::Refinement>();
  // The noise floor of the contrast filter and of the choice of lines on input edges: of the input, not the refined mesh.
  const double angle_parameter = choose_parameter(get_parameter(np, internal_np::sharp_edge_angle), normals ? -1. : 0.);
  if(!(angle_parameter <= 180)) // NaN included
    throw std::invalid_argument("CGAL::Feature_lines::detect_feature_lines: sharp_edge_angle must be at most 180 degrees "
                                "(0 disables it, a negative value chooses it)");
  const bool automatic_angle = angle_parameter < 0;
  const double sharp_edge_angle = automatic_angle ? internal::default_sharp_edge_angle : angle_parameter;
  const bool needs_floor = valley.contrast_threshold > 0 || (refined && sharp_edge_angle > 0);
  const double noise_floor = needs_floor ? internal::median_dihedral_angle(input) : 0.;
  if(valley.contrast_threshold > 0) valley.noise_floor = noise_floor;
  const double degree = CGAL_PI / 180.;
  // Lines on input edges. On clean coarse input: every edge of at least the crease angle (automatic: the gap
  // of the angle histogram), without the canyon test, as there is no noise to remove. On coarse input whose
  // normals noise flips: the edges of at least sharp_edge_angle that fold enough and lie in the canyon.
  // T(C) filters neither (see input_edge_lines).
  const bool input_edges_possible = refined && sharp_edge_angle > 0;
  const std::vector<double> angles = input_edges_possible ? internal::interior_edge_angles_degrees(input) : std::vector<double>();
  const bool clean = input_edges_possible && internal::looks_clean(angles, noise_floor / degree);
  const bool flipped_by_noise = input_edges_possible && !clean &&
                                noise_floor >= internal::flipped_noise_floor_degrees * degree &&
                                input.mean_edge_length >= internal::coarse_mean_edge_fraction * input.bbox_diagonal;
  const bool on_input_edges = clean || flipped_by_noise;
  const double crease_angle = clean && automatic_angle ? internal::histogram_gap_angle(angles, sharp_edge_angle) : sharp_edge_angle;
  const double min_fold = flipped_by_noise ? internal::noisy_min_fold(input) : 0.;

  typedef typename internal::Get_system_solver<NP, internal_np::smoothing_solver_t, Default_smoothing_solver>::type US;
  typedef typename internal::Get_system_solver<NP, internal_np::canyon_solver_t, Default_canyon_solver>::type ZS;
  double t_measure = 0., t_canyon = 0., t_lines = 0.;
  std::size_t iterations = 0, vertices = 0;
  // The stages on the geometry `g` that is iterated on: the input's, or its refinement's.
  auto run = [&](const auto& g) {
    vertices = g.number_of_vertices();
    const auto t1 = Clock::now();
    auto measure = internal::pipeline_measure(g, input, refined ? &*refined : nullptr, np, unit);
    t_measure = seconds(t1);
    const auto t2 = Clock::now();
    // On a refined mesh, β smooths over twice the refined edge length and u0 is halved, so
    // that z reacts to the same jumps per edge; chosen on the quality benchmark (see the manual).
    internal::Canyon_parameters c = canyon;
    if(refined) {
      c.beta *= 4.;
      measure.values /= 2.;
      measure.scale /= 2.;
    }
    std::vector<double> z;
    { // the solver and its systems are released before the extraction
      internal::Ambrosio_tortorelli<std::decay_t<decltype(g)>, US, ZS> at(
          g, std::move(measure.values), c, internal::system_solver<US>(np, internal_np::smoothing_solver),
          internal::system_solver<ZS>(np, internal_np::canyon_solver));
      internal::iterate(at, np);
      iterations = at.number_of_iterations();
      t_canyon = seconds(t2);
      internal::write_pipeline_outputs(input, g, bool(refined), at, measure.scale, np);
      z.assign(at.canyon().data(), at.canyon().data() + at.canyon().size());
    }
    const auto t3 = Clock::now();
    auto polylines = [&] {
      if constexpr(std::is_same_v<std::decay_t<decltype(g)>, internal::Discrete_geometry<internal::Refined_mesh> >)
        if(on_input_edges)
          return internal::input_edge_lines(input, g, *refined, z, valley, crease_angle * degree, min_fold, !clean);
      return internal::extract_valley_polylines(g, z, valley);
    }();
    t_lines = seconds(t3);
    return polylines;
  };
  std::vector<std::vector<internal::Vec3> > lines;
  double t_geometry = 0.;
  if(refined) {
    const internal::Discrete_geometry<internal::Refined_mesh> fine(refined->mesh, get(CGAL::vertex_point, refined->mesh), unit);
    t_geometry = seconds(t0);
    lines = run(fine);
  } else {
    t_geometry = seconds(t0);
    lines = run(input);
  }

  double total_length = 0.;
  for(const auto& line : lines) {
    std::vector<Point> polyline;
    polyline.reserve(line.size());
    for(std::size_t i = 0; i < line.size(); ++i) {
      polyline.emplace_back(line[i].x(), line[i].y(), line[i].z());
      if(i > 0) total_length += (line[i] - line[i - 1]).norm();
    }
    *out++ = std::move(polyline);
  }
  if(verbose)
    std::cerr << "detect_feature_lines: " << input.number_of_vertices() << " vertices (" << vertices << " after "
              << (refined ? levels : 0) << " refinements), " << iterations
              << " iterations, " << lines.size() << (on_input_edges ? " lines on input edges" : " lines") << ", total length " << total_length << "; seconds: geometry "
              << t_geometry << ", measure " << t_measure << ", canyon " << t_canyon << ", lines " << t_lines << "\n";
  return out;
}

} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_DETECT_FEATURE_LINES_H
