// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The stages of detect_feature_lines() after the input analysis: the measure u0 and the canyon
// function z on the surface of the regime (§3), then the lines of the regime (§4), as polylines.

#ifndef CGAL_FEATURE_LINES_INTERNAL_PIPELINE_STAGES_H
#define CGAL_FEATURE_LINES_INTERNAL_PIPELINE_STAGES_H

#include <CGAL/Feature_lines/canyon_function.h>
#include <CGAL/Feature_lines/named_parameters.h>
#include <CGAL/Feature_lines/valley_lines.h>
#include <CGAL/Feature_lines/internal/Input_analysis.h>
#include <CGAL/Feature_lines/internal/Refined_surface.h>
#include <CGAL/Feature_lines/internal/huge_pages.h>
#include <CGAL/Feature_lines/internal/input_edge_growth.h>
#include <CGAL/Feature_lines/internal/input_edge_lines.h>
#include <CGAL/Feature_lines/internal/input_edge_routes.h>
#include <CGAL/Feature_lines/internal/pipeline_measure.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

/// The named parameters of detect_feature_lines() that its own stages read, checked.
struct Pipeline_settings
{
  double unit = 0.;                // edge_length_unit
  Valley_options valley;
  Canyon_parameters canyon;
  Analysis_request request;        // refinement, sharp_edge_angle
  bool automatic_roi = true;       // roi_threshold not given (or negative): ϵ = 0.15, raised by regime
  bool verbose = false;
};

template <class NP>
Pipeline_settings pipeline_settings(const NP& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Pipeline_settings s;
  s.unit = edge_length_unit(np);
  // The contrast filter and the lines on input edges read the geometry: on by default only where u0 is the normal field.
  constexpr bool user_measure = !parameters::is_default_parameter<NP, internal_np::vertex_measure_map_t>::value;
  const bool normals = !user_measure && choose_parameter(get_parameter(np, internal_np::measure), Measure::NORMALS) == Measure::NORMALS;
  s.valley = valley_options_from_parameters(np, normals ? default_contrast_threshold : 0.);
  s.automatic_roi = parameters::is_default_parameter<NP, internal_np::roi_threshold_t>::value || s.valley.roi_threshold < 0;
  if(s.automatic_roi) s.valley.roi_threshold = Valley_options().roi_threshold;
  check_valley_options(s.valley, "detect_feature_lines");
  s.canyon = canyon_parameters(np);
  // Checked here as well as where they are read: clean coarse input may need no canyon solve.
  measure_scale(np);
  convergence_tolerance(np);
  s.request.refinement = choose_parameter(get_parameter(np, internal_np::refinement), s.request.refinement);
  if(!(s.request.refinement >= 0 && std::isfinite(s.request.refinement)))
    throw std::invalid_argument("CGAL::Feature_lines::detect_feature_lines: refinement must be >= 0 (0 disables it)");
  s.request.sharp_edge_angle = choose_parameter(get_parameter(np, internal_np::sharp_edge_angle), normals ? -1. : 0.);
  if(!(s.request.sharp_edge_angle <= 180)) // NaN included
    throw std::invalid_argument("CGAL::Feature_lines::detect_feature_lines: sharp_edge_angle must be at most 180 degrees "
                                "(0 disables it, a negative value chooses it)");
  s.verbose = choose_parameter(get_parameter(np, CGAL::internal_np::verbose), false);
  return s;
}

/// Seconds spent in each stage, for `verbose`.
struct Pipeline_timings
{
  typedef std::chrono::steady_clock Clock;
  static double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  double geometry = 0., measure = 0., canyon = 0., lines = 0.;
  std::size_t iterations = 0;
};

/// z, and u where `keep_smoothed`, after (3.10)/(3.11) iterated on `g` from `u0`.
struct Canyon_solution
{
  std::vector<double> canyon;
  Eigen::MatrixXd smoothed;
  std::size_t iterations = 0;
};

/// The solve of the pipeline: it depends on no mesh type (`Discrete_geometry` converts to `g`) and on
/// no named-parameter pack, only on the solvers, so that it is compiled once for all of them (the tests
/// and examples compile it once in all: test/Feature_lines/instances/pipeline_instances.h).
template <class US, class ZS>
Canyon_solution iterate_canyon(const Surface_geometry& g, Eigen::MatrixXd u0, const Canyon_parameters& p,
                               const US& u_solver, const ZS& z_solver, const Iteration_controls& controls,
                               bool keep_smoothed)
{
  Ambrosio_tortorelli<Surface_geometry, US, ZS> at(g, std::move(u0), p, u_solver, z_solver);
  iterate(at, controls);
  Canyon_solution solution;
  reserve_in_huge_pages(solution.canyon, std::size_t(at.canyon().size()));
  solution.canyon.assign(at.canyon().data(), at.canyon().data() + at.canyon().size());
  if(keep_smoothed) solution.smoothed = at.smoothed();
  solution.iterations = at.number_of_iterations();
  return solution;
}

/// z on `surface`: the measure u0 of `np`, then (3.10)/(3.11) iterated with the regime's β and u0
/// factors; u and z are written to the output maps of `np`.
template <class Surface, class InputGeometry, class NP>
std::vector<double> solve_canyon(const Surface& surface, const InputGeometry& input, const Input_analysis& a,
                                 const Pipeline_settings& s, const NP& np, Pipeline_timings& t)
{
  typedef typename Get_system_solver<NP, internal_np::smoothing_solver_t, Default_smoothing_solver>::type US;
  typedef typename Get_system_solver<NP, internal_np::canyon_solver_t, Default_canyon_solver>::type ZS;
  auto start = Pipeline_timings::Clock::now();
  Pipeline_measure measure = pipeline_measure(surface, input, np, s.unit);
  measure.values *= a.measure_factor;
  measure.scale *= a.measure_factor;
  t.measure = Pipeline_timings::since(start);
  start = Pipeline_timings::Clock::now();
  Canyon_parameters canyon = s.canyon;
  canyon.beta *= a.beta_factor;
  // the solver and its systems are released before the extraction
  Canyon_solution solution =
      iterate_canyon(surface.geometry(), std::move(measure.values), canyon, system_solver<US>(np, internal_np::smoothing_solver),
                     system_solver<ZS>(np, internal_np::canyon_solver), iteration_controls(np), asks_for_smoothed_output<NP>());
  t.iterations = solution.iterations;
  write_pipeline_outputs(input, surface, solution, measure.scale, np);
  t.canyon = Pipeline_timings::since(start);
  return std::move(solution.canyon);
}

/// Whether the canyon is solved: where the lines read z, or `np` asks for u or z.
template <class NP>
bool solves_canyon(const Input_analysis& a)
{
  return a.reads_canyon() || asks_for_canyon_outputs<NP>();
}

/// The lines of regime `a` on `surface` (of the input, or of its refinement), in input coordinates.
template <class Surface, class InputGeometry, class NP>
std::vector<std::vector<Vec3> > regime_lines(const Surface& surface, const InputGeometry& input, const Input_analysis& a,
                                             const Pipeline_settings& s, const NP& np, Pipeline_timings& t)
{
  std::vector<double> z;
  if(solves_canyon<NP>(a)) z = solve_canyon(surface, input, a, s, np, t);
  const Surface_geometry& input_core = input; // what the lines read of the input: no mesh type
  const auto start = Pipeline_timings::Clock::now();
  std::vector<std::vector<Vec3> > lines;
  if(a.regime == Regime::CLEAN_COARSE)
    lines = input_edge_lines(input_core, input_edges_without_canyon(input_core, a.statistics.refinement_levels), a, s.valley);
  else if constexpr(Surface::is_refined) {
    if(a.on_input_edges()) lines = input_edge_lines(input_core, input_edges_in_canyon(surface, z), a, s.valley);
  }
  if(!a.on_input_edges()) {
    Valley_options valley = s.valley;
    valley.roi_threshold *= a.roi_factor;
    if(s.automatic_roi) // 0 unless the noise floor is measured (the contrast filter is on) and in the raised range
      valley.roi_median_fraction = roi_median_fraction(a, valley.noise_floor_radians);
    lines = extract_valley_polylines(surface.geometry(), z, valley);
    if constexpr(Surface::is_refined) // noisy refined input: the lines of creases moved onto their input edges
      if(a.statistics.noise_floor_radians >= Regime_thresholds().clean_noise_floor_degrees * CGAL_PI / 180.) {
        lines = routed_on_input_edges(input_core, lines, a.statistics.noise_floor_radians, surface.levels());
        lines = grown_along_input_creases(input_core, std::move(lines), a.statistics.noise_floor_radians, surface.levels());
      }
  }
  t.lines = Pipeline_timings::since(start);
  return lines;
}

/// Writes `lines` to `out` as polylines of `Point` and adds their length to `length`. `out` is advanced in
/// place: output iterators such as `boost::function_output_iterator` over a lambda cannot be assigned.
template <class Point, class PolylineOutputIterator>
void write_polylines(const std::vector<std::vector<Vec3> >& lines, PolylineOutputIterator& out, double& length)
{
  for(const auto& line : lines) {
    std::vector<Point> polyline;
    polyline.reserve(line.size());
    for(std::size_t i = 0; i < line.size(); ++i) {
      polyline.emplace_back(line[i].x(), line[i].y(), line[i].z());
      if(i > 0) length += (line[i] - line[i - 1]).norm();
    }
    *out++ = std::move(polyline);
  }
}

/// The `verbose` summary; `refined_vertices` is 0 where the stages ran on the input.
inline void report(const Input_analysis& a, const Pipeline_timings& t, std::size_t refined_vertices, std::size_t lines,
                   double length)
{
  std::cerr << "detect_feature_lines: " << a << "\ndetect_feature_lines: " << a.statistics.vertices << " vertices";
  if(refined_vertices > 0) std::cerr << " (" << refined_vertices << " after " << a.statistics.refinement_levels << " refinements)";
  std::cerr << ", " << t.iterations << " iterations, " << lines << (a.on_input_edges() ? " lines on input edges" : " lines")
            << ", total length " << length << "; seconds: geometry " << t.geometry << ", measure " << t.measure
            << ", canyon " << t.canyon << ", lines " << t.lines << "\n";
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_PIPELINE_STAGES_H
