// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The measure u0 of detect_feature_lines(): a built-in one or a user map, with its default scale.

#ifndef CGAL_FEATURE_LINES_INTERNAL_PIPELINE_MEASURE_H
#define CGAL_FEATURE_LINES_INTERNAL_PIPELINE_MEASURE_H

#include <CGAL/Feature_lines/Measure.h>
#include <CGAL/Feature_lines/canyon_function.h>
#include <CGAL/Feature_lines/measure_functions.h>
#include <CGAL/Feature_lines/named_parameters.h>

#include <stdexcept>

namespace CGAL {
namespace Feature_lines {
namespace internal {

struct Pipeline_measure
{
  Eigen::MatrixXd values; // scaled u0, one row per vertex
  double scale;           // the factor applied to the measure's own values
};

template <class NP>
Vec3 camera_from_parameters(const NP& np, const char* measure)
{
  if constexpr(parameters::is_default_parameter<NP, internal_np::camera_position_t>::value) {
    throw std::invalid_argument(std::string("CGAL::Feature_lines::detect_feature_lines: the ") + measure +
                                " measure needs a camera_position");
  } else {
    const Vec3 c = to_vec3(parameters::get_parameter(np, internal_np::camera_position));
    if(!c.allFinite())
      throw std::invalid_argument("CGAL::Feature_lines::detect_feature_lines: the camera_position has a NaN or infinite coordinate");
    return c;
  }
}

template <class Geometry, class NP>
std::vector<double> lightness_from_parameters(const Geometry& g, const NP& np)
{
  if constexpr(parameters::is_default_parameter<NP, CGAL::internal_np::vertex_color_map_t>::value) {
    throw std::invalid_argument("CGAL::Feature_lines::detect_feature_lines: the lightness measure needs a vertex_color_map");
  } else {
    const auto colors = parameters::get_parameter(np, CGAL::internal_np::vertex_color_map);
    std::vector<double> l(g.number_of_vertices());
    for(std::size_t i = 0; i < l.size(); ++i) l[i] = color_lightness(get(colors, g.vertex_handles[i]));
    return l;
  }
}

// u0 on the surface the canyon function is computed on (`Input_surface` or `Refined_surface`); `input`
// is the geometry of the user's mesh. Measures read from user data are interpolated, geometric ones are
// computed on the surface itself.
template <class Surface, class InputGeometry, class NP>
Pipeline_measure pipeline_measure(const Surface& surface, const InputGeometry& input, const NP& np, double unit)
{
  const auto& g = surface.geometry();
  const double h = unit > 0 ? unit : g.mean_edge_length; // the internal mean edge length
  auto on_g = [&](const Eigen::MatrixXd& at_input) -> Eigen::MatrixXd { return surface.to_fine(at_input); };
  // n·v̂ on the input's vertices (with its vertex normals smoothed by `passes` averaging passes),
  // interpolated: a refined mesh's own normals are those of the flat input faces, which would make the
  // zero set of n·v̂ follow the input's edges.
  auto view_alignment_on_g = [&](const char* measure, int passes) {
    const std::vector<double> a = view_alignment(input, camera_from_parameters(np, measure),
                                                 smoothed_vertex_normals(input, passes));
    const Eigen::MatrixXd at_g = on_g(Eigen::Map<const Eigen::VectorXd>(a.data(), Eigen::Index(a.size())));
    return std::vector<double>(at_g.data(), at_g.data() + at_g.size());
  };
  if constexpr(!parameters::is_default_parameter<NP, internal_np::vertex_measure_map_t>::value) {
    const double s = measure_scale(np, 1.);
    return {on_g(read_measure(input, parameters::get_parameter(np, internal_np::vertex_measure_map), s)), s};
  } else {
    const Measure m = parameters::choose_parameter(parameters::get_parameter(np, internal_np::measure), Measure::NORMALS);
    if(m == Measure::NORMALS) {
      const double s = measure_scale(np, 0.5 / h);
      Eigen::MatrixXd values(Eigen::Index(g.number_of_vertices()), 3);
      for(std::size_t i = 0; i < g.number_of_vertices(); ++i) values.row(Eigen::Index(i)) = s * g.vertex_normal(i).transpose();
      return {std::move(values), s};
    }
    std::vector<double> v;
    double s = 1.;
    switch(m) {
      case Measure::MEAN_CURVATURE: v = mean_curvature(g); break;
      case Measure::GAUSSIAN_CURVATURE: v = gaussian_curvature(g); s = h; break;
      case Measure::CONTOUR: {
        contour_threshold(np, "detect_feature_lines"); // unused here, but a wrong value is still an error
        v = front_facing_ramp(g, view_alignment_on_g("contour", contour_normal_smoothing_passes));
        s = 1. / h;
        break;
      }
      case Measure::CONTOUR_BAND: {
        v = grazing_band(view_alignment_on_g("contour band", 0), contour_threshold(np, "detect_feature_lines"));
        s = 1. / h;
        break;
      }
      case Measure::VIEW_ALIGNMENT: v = view_alignment_on_g("view alignment", 0); s = 1. / h; break;
      case Measure::LIGHTNESS: {
        const std::vector<double> l = lightness_from_parameters(input, np);
        const Eigen::MatrixXd at_g = on_g(Eigen::Map<const Eigen::VectorXd>(l.data(), Eigen::Index(l.size())));
        v.assign(at_g.data(), at_g.data() + at_g.size());
        s = 1. / (25. * h);
        break;
      }
      case Measure::NORMALS: break;
    }
    s = measure_scale(np, s);
    // Non-finite values are rejected by the solver's constructor, the one check for every path.
    return {Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size())) * s, s};
  }
}

// Writes z and u (unscaled) of `solution`, computed on `surface`, to the output maps of `np`, on the input
// mesh (geometry `input`).
template <class InputGeometry, class Surface, class Solution, class NP>
void write_pipeline_outputs(const InputGeometry& input, const Surface& surface, const Solution& solution, double scale,
                            const NP& np)
{
  if constexpr(!parameters::is_default_parameter<NP, internal_np::vertex_canyon_map_t>::value)
    write_rows(input, surface.to_input(Eigen::Map<const Eigen::VectorXd>(solution.canyon.data(), Eigen::Index(solution.canyon.size()))),
               parameters::get_parameter(np, internal_np::vertex_canyon_map));
  if constexpr(!parameters::is_default_parameter<NP, internal_np::vertex_smoothed_map_t>::value)
    write_rows(input, surface.to_input(solution.smoothed / scale), parameters::get_parameter(np, internal_np::vertex_smoothed_map));
}

/// Whether `np` asks for u in an output map.
template <class NP>
constexpr bool asks_for_smoothed_output()
{
  return !parameters::is_default_parameter<NP, internal_np::vertex_smoothed_map_t>::value;
}

/// Whether `np` asks for u or z in an output map.
template <class NP>
constexpr bool asks_for_canyon_outputs()
{
  return !parameters::is_default_parameter<NP, internal_np::vertex_canyon_map_t>::value || asks_for_smoothed_output<NP>();
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
