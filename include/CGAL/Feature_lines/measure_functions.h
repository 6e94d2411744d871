// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The measure functions u0 of §5.1: each writes one value per vertex into a user map.

#ifndef CGAL_FEATURE_LINES_MEASURE_FUNCTIONS_H
#define CGAL_FEATURE_LINES_MEASURE_FUNCTIONS_H

#include <CGAL/Feature_lines/named_parameters.h>
#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/measures.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

template <class Geometry, class Values, class VertexMap>
void write_vertex_values(const Geometry& g, const Values& values, VertexMap map)
{
  typedef typename boost::property_traits<VertexMap>::value_type Value;
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i) put(map, g.vertex_handles[i], Value(values[i]));
}

template <class Point>
Vec3 to_vec3(const Point& p)
{
  return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

struct Array_channels {};
struct Rgb_channels : Array_channels {};
template <class Color> // CGAL::IO::Color and other types with r(), g(), b()
auto color_channel(const Color& c, int i, Rgb_channels) -> decltype(c.r(), double())
{
  return i == 0 ? double(c.r()) : i == 1 ? double(c.g()) : double(c.b());
}
template <class Color> // std::array and other indexable types
auto color_channel(const Color& c, int i, Array_channels) -> decltype(c[0], double())
{
  return double(c[i]);
}
template <class Color>
double color_channel(const Color& c, int i) { return color_channel(c, i, Rgb_channels()); }

/// CIE L* of one colour with 0..255 channels.
template <class Color>
double color_lightness(const Color& c)
{
  return cie_lightness(color_channel(c, 0) / 255., color_channel(c, 1) / 255., color_channel(c, 2) / 255.);
}

/// δ of (5.1) from the named parameters, checked.
template <class NP>
double contour_threshold(const NP& np, const char* function)
{
  const double delta = parameters::choose_parameter(parameters::get_parameter(np, internal_np::contour_threshold),
                                                    default_contour_threshold());
  if(!(delta > 0 && delta <= 1))
    throw std::invalid_argument(std::string("CGAL::Feature_lines::") + function + ": contour_threshold must be in (0, 1]");
  return delta;
}

} // namespace internal

/// \defgroup PkgFeatureLinesMeasures Measure functions
/// \ingroup PkgFeatureLinesRef
/// Per-vertex scalar fields u0 whose discontinuities are the feature lines (§5.1 of the paper).

/*!
 * \ingroup PkgFeatureLinesMeasures
 * \brief computes the discrete mean curvature (3.7) of every vertex,
 * \f$\kappa_H(v_i) = \frac{1}{A_M(v_i)} \sum_{j} \frac{\cot\alpha_{ij}+\cot\beta_{ij}}{4}(v_i - v_j)\cdot n_i\f$,
 * with the mixed Voronoi area \f$A_M\f$ and area-weighted vertex normals.
 * It is positive on convex parts of a mesh whose faces are oriented outwards (1/R on a sphere of radius R),
 * in the units of the input (1/length). Vertices without area get 0.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam VertexScalarMap a model of `WritablePropertyMap` with key `vertex_descriptor` and a floating-point value
 * \param tm the triangle mesh
 * \param curvature the output map
 * \param np optional named parameters:
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `tm`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 * \throws std::invalid_argument if `tm` has non-triangle faces or non-finite coordinates.
 */
template <class TriangleMesh, class VertexScalarMap, class NP = parameters::Default_named_parameters>
void compute_mean_curvature(const TriangleMesh& tm, VertexScalarMap curvature,
                            const NP& np = parameters::default_values())
{
  const auto g = internal::geometry_from_parameters(tm, np);
  internal::write_vertex_values(g, internal::mean_curvature(g), curvature);
}

/*!
 * \ingroup PkgFeatureLinesMeasures
 * \brief computes the discrete Gaussian curvature of every vertex: the angle defect
 * (\f$2\pi - \sum\theta\f$, or \f$\pi - \sum\theta\f$ on the border) divided by the mixed area \f$A_M\f$.
 * On a closed mesh \f$\sum_i K_i A_M(v_i) = 2\pi\chi\f$ exactly (Gauss–Bonnet). Vertices without area get 0.
 *
 * \param tm the triangle mesh
 * \param curvature the output map (1/area units)
 * \param np optional named parameters: `vertex_point_map`, as for `compute_mean_curvature()`
 *
 * Same template parameters and exceptions as `compute_mean_curvature()`.
 */
template <class TriangleMesh, class VertexScalarMap, class NP = parameters::Default_named_parameters>
void compute_gaussian_curvature(const TriangleMesh& tm, VertexScalarMap curvature,
                                const NP& np = parameters::default_values())
{
  const auto g = internal::geometry_from_parameters(tm, np);
  internal::write_vertex_values(g, internal::gaussian_curvature(g), curvature);
}

/*!
 * \ingroup PkgFeatureLinesMeasures
 * \brief computes the view alignment (5.2) \f$c_i = n(v_i)\cdot\hat v(v_i)\f$ with
 * \f$\hat v = (c - v_i)/|c - v_i|\f$ the unit direction to a perspective camera at `camera`.
 * Values lie in [-1, 1]; feature lines of this measure look like suggestive contours.
 *
 * \tparam Point a point type with `x()`, `y()`, `z()` (e.g. the kernel's `Point_3`)
 * \param tm the triangle mesh
 * \param camera the camera position, in the coordinates of the mesh
 * \param alignment the output map, values in [-1, 1]
 * \param np optional named parameters: `vertex_point_map`, as for `compute_mean_curvature()`
 *
 * Other template parameters and exceptions as for `compute_mean_curvature()`.
 */
template <class TriangleMesh, class Point, class VertexScalarMap, class NP = parameters::Default_named_parameters>
void compute_view_alignment(const TriangleMesh& tm, const Point& camera, VertexScalarMap alignment,
                            const NP& np = parameters::default_values())
{
  const auto g = internal::geometry_from_parameters(tm, np);
  internal::write_vertex_values(g, internal::view_alignment(g, internal::to_vec3(camera)), alignment);
}

/*!
 * \ingroup PkgFeatureLinesMeasures
 * \brief computes the contour intensity (5.1): 1 at vertices where \f$|n\cdot\hat v| < \delta\f$, 0 elsewhere,
 * for a perspective camera at `camera` (\f$\hat v\f$ as in `compute_view_alignment()`).
 *
 * \param tm the triangle mesh
 * \param camera the camera position, in the coordinates of the mesh
 * \param intensity the output map, values 0 or 1
 * \param np optional named parameters:
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{contour_threshold}
 *     \cgalParamDescription{the threshold \f$\delta\f$ of (5.1)}
 *     \cgalParamType{double in (0, 1]}
 *     \cgalParamDefault{\f$\cos(3\pi/8) \approx 0.383\f$}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map} as for `compute_mean_curvature()` \cgalParamNEnd
 * \cgalNamedParamsEnd
 * \throws std::invalid_argument if \f$\delta\f$ is not in (0, 1], or as `compute_mean_curvature()`.
 */
template <class TriangleMesh, class Point, class VertexScalarMap, class NP = parameters::Default_named_parameters>
void compute_contour_intensity(const TriangleMesh& tm, const Point& camera, VertexScalarMap intensity,
                               const NP& np = parameters::default_values())
{
  const double delta = internal::contour_threshold(np, "compute_contour_intensity");
  const auto g = internal::geometry_from_parameters(tm, np);
  internal::write_vertex_values(g, internal::contour_intensity(g, internal::to_vec3(camera), delta), intensity);
}

/*!
 * \ingroup PkgFeatureLinesMeasures
 * \brief computes the CIE lightness \f$L^*\f$ (D65 white, range [0, 100]) of per-vertex sRGB colours,
 * the measure of §5.1 for colour and texture edges.
 *
 * \tparam VertexColorMap a `ReadablePropertyMap` from vertices to `CGAL::IO::Color` (as read from PLY or OFF
 *         into a `Surface_mesh` `"v:color"` map) or to an array-like type of three channels in 0..255.
 * \tparam VertexScalarMap a `WritablePropertyMap` from vertices to a floating-point type
 * \param tm the mesh (any `VertexListGraph`)
 * \param colors the input colours
 * \param lightness the output map, values in [0, 100]
 */
template <class TriangleMesh, class VertexColorMap, class VertexScalarMap>
void compute_lightness(const TriangleMesh& tm, VertexColorMap colors, VertexScalarMap lightness)
{
  for(auto v : vertices(tm)) {
    const double l = internal::color_lightness(get(colors, v));
    put(lightness, v, typename boost::property_traits<VertexScalarMap>::value_type(l));
  }
}

/*!
 * \ingroup PkgFeatureLinesMeasures
 * \brief copies a user scalar field into a measure map, checking that every value is finite:
 * the pass-through for measures computed elsewhere (a PLY vertex property, a simulation result, ...).
 * \tparam VertexScalarMapIn a `ReadablePropertyMap` from vertices to a number type (`CGAL::to_double()` applies)
 * \tparam VertexScalarMapOut a `WritablePropertyMap` from vertices to a floating-point type
 * \param tm the mesh (any `VertexListGraph`)
 * \param values the user field
 * \param measure the output map
 * \throws std::invalid_argument on a NaN or infinite value.
 */
template <class TriangleMesh, class VertexScalarMapIn, class VertexScalarMapOut>
void copy_measure(const TriangleMesh& tm, VertexScalarMapIn values, VertexScalarMapOut measure)
{
  for(auto v : vertices(tm)) {
    const double x = CGAL::to_double(get(values, v));
    if(!std::isfinite(x))
      throw std::invalid_argument("CGAL::Feature_lines::copy_measure: the scalar field has a NaN or infinite value");
    put(measure, v, typename boost::property_traits<VertexScalarMapOut>::value_type(x));
  }
}

} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_MEASURE_FUNCTIONS_H
