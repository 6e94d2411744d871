// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the package, layered on CGAL's own (CGAL 5.5 has a closed list of
// names, so we derive a pack class whose chaining members cover CGAL's names and ours).

#ifndef CGAL_FEATURE_LINES_NAMED_PARAMETERS_H
#define CGAL_FEATURE_LINES_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

// M(tag_type, function_name): one entry per parameter of ours.
#define CGAL_FEATURE_LINES_NP_LIST(M)                                         \
  M(alpha_t, alpha)                                                           \
  M(beta_t, beta)                                                             \
  M(gamma_t, gamma)                                                           \
  M(epsilon_t, epsilon)                                                       \
  M(time_step_t, time_step)                                                   \
  M(convergence_tolerance_t, convergence_tolerance)                           \
  M(discretization_t, discretization)                                         \
  M(edge_length_unit_t, edge_length_unit)                                     \
  M(roi_threshold_t, roi_threshold)                                           \
  M(saliency_threshold_t, saliency_threshold)                                 \
  M(interpolation_t, interpolation)                                           \
  M(gap_bridging_t, gap_bridging)                                             \
  M(snap_to_vertices_t, snap_to_vertices)                                     \
  M(spur_length_t, spur_length)                                               \
  M(contrast_threshold_t, contrast_threshold)                                 \
  M(measure_t, measure)                                                       \
  M(camera_position_t, camera_position)                                       \
  M(contour_threshold_t, contour_threshold)                                   \
  M(vertex_measure_map_t, vertex_measure_map)                                 \
  M(vertex_smoothed_map_t, vertex_smoothed_map)                               \
  M(vertex_canyon_map_t, vertex_canyon_map)                                   \
  M(smoothing_solver_t, smoothing_solver)                                     \
  M(canyon_solver_t, canyon_solver)                                           \
  M(measure_scale_t, measure_scale)                                           \
  M(refinement_t, refinement)                                                 \
  M(sharp_edge_angle_t, sharp_edge_angle)                                     \
  M(camera_target_t, camera_target)                                           \
  M(up_direction_t, up_direction)                                             \
  M(image_width_t, image_width)                                               \
  M(line_width_t, line_width)                                                 \
  M(line_color_t, line_color)                                                 \
  M(mesh_style_t, mesh_style)                                                 \
  M(max_shaded_faces_t, max_shaded_faces)                                     \
  M(occlusion_tolerance_t, occlusion_tolerance)                               \
  M(sample_spacing_t, sample_spacing)                                         \
  M(title_t, title)

namespace CGAL {
namespace Feature_lines {

namespace internal_np {
#define CGAL_FL_ENUM(X, Y) enum X { Y };
CGAL_FEATURE_LINES_NP_LIST(CGAL_FL_ENUM)
#undef CGAL_FL_ENUM
enum extend_t { extend_tag };
} // namespace internal_np

/*!
 * \ingroup PkgFeatureLinesRef
 * A sequence of named parameters. It derives from `CGAL::Named_function_parameters`, so
 * every CGAL function accepts it, and its chaining members accept both CGAL's names
 * (`vertex_point_map`, `geom_traits`, `number_of_iterations`, ...) and the names of this
 * package (`alpha`, `beta`, ...), in any order. The names are listed in \ref PkgFeatureLinesNamedParameters.
 */
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// \cond SKIP_IN_MANUAL
  typedef CGAL::Named_function_parameters<T, Tag, Base> cgal_base;
  typedef Named_function_parameters self;

  Named_function_parameters() {}
  Named_function_parameters(const T& v) : cgal_base(v) {}
  Named_function_parameters(const T& v, const Base& b) : cgal_base(v, b) {}
  /// \endcond

#define CGAL_FL_MEMBER(NS, X, Z)                                               \
  template <typename K>                                                        \
  Named_function_parameters<K, NS::X, self> Z(const K& k) const                \
  { return Named_function_parameters<K, NS::X, self>(k, *this); }
#define CGAL_add_named_parameter(X, Y, Z) CGAL_FL_MEMBER(CGAL::internal_np, X, Z)
#define CGAL_add_named_parameter_with_compatibility(X, Y, Z) CGAL_FL_MEMBER(CGAL::internal_np, X, Z)
#define CGAL_add_extra_named_parameter_with_compatibility(X, Y, Z) CGAL_FL_MEMBER(CGAL::internal_np, X, Z)
#define CGAL_add_named_parameter_with_compatibility_cref_only(X, Y, Z) CGAL_FL_MEMBER(CGAL::internal_np, X, Z)
#define CGAL_add_named_parameter_with_compatibility_ref_only(X, Y, Z) CGAL_FL_MEMBER(CGAL::internal_np, X, Z)
#ifndef DOXYGEN_RUNNING
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#endif
#define CGAL_FL_OWN(X, Y) CGAL_FL_MEMBER(Feature_lines::internal_np, X, Y)
  CGAL_FEATURE_LINES_NP_LIST(CGAL_FL_OWN)
#undef CGAL_FL_OWN
#undef CGAL_FL_MEMBER
};

namespace parameters {

using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::default_values;
using CGAL::parameters::get_parameter;
using CGAL::parameters::choose_parameter;
using CGAL::parameters::is_default_parameter;

#define CGAL_FL_MEMBER(NS, X, Z)                                               \
  template <typename K>                                                        \
  Named_function_parameters<K, NS::X> Z(const K& k)                            \
  { return Named_function_parameters<K, NS::X>(k); }
#ifndef DOXYGEN_RUNNING
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#endif
#define CGAL_FL_OWN(X, Y) CGAL_FL_MEMBER(Feature_lines::internal_np, X, Y)
CGAL_FEATURE_LINES_NP_LIST(CGAL_FL_OWN)
#undef CGAL_FL_OWN
#undef CGAL_FL_MEMBER
#undef CGAL_add_named_parameter
#undef CGAL_add_named_parameter_with_compatibility
#undef CGAL_add_extra_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_cref_only
#undef CGAL_add_named_parameter_with_compatibility_ref_only

/// Continues a pack started with `CGAL::parameters::...` with this package's names:
/// `extend(CGAL::parameters::vertex_point_map(vpm)).alpha(0.3)`.
template <typename T, typename Tag, typename Base>
Named_function_parameters<bool, internal_np::extend_t, CGAL::Named_function_parameters<T, Tag, Base> >
extend(const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return Named_function_parameters<bool, internal_np::extend_t,
                                   CGAL::Named_function_parameters<T, Tag, Base> >(true, np);
}

} // namespace parameters
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_NAMED_PARAMETERS_H
