// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// §4 of the paper as a public function: the feature lines are the valley lines of the
// canyon function z inside the region of interest z < ϵ.

#ifndef CGAL_FEATURE_LINES_VALLEY_LINES_H
#define CGAL_FEATURE_LINES_VALLEY_LINES_H

#include <CGAL/Feature_lines/named_parameters.h>
#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/valley_extraction.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <vector>

namespace CGAL {
namespace Feature_lines {

/// \ingroup PkgFeatureLinesRef
/// How a valley point is placed on a mesh edge once the tests (4.3)-(4.4) pass (§4.3).
enum class Interpolation {
  LINEAR, ///< \f$v = (|\mu_1^j| v_i + |\mu_1^i| v_j) / (|\mu_1^i| + |\mu_1^j|)\f$
  NEAREST ///< the endpoint with the smaller \f$|\mu_1|\f$
};

namespace internal {

template <class NP>
Valley_options valley_options_from_parameters(const NP& np, double default_contrast = 0.)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Valley_options o;
  o.roi_threshold = double(choose_parameter(get_parameter(np, internal_np::roi_threshold), o.roi_threshold));
  o.saliency_threshold = double(choose_parameter(get_parameter(np, internal_np::saliency_threshold), o.saliency_threshold));
  o.nearest_interpolation = choose_parameter(get_parameter(np, internal_np::interpolation),
                                             Interpolation::LINEAR) == Interpolation::NEAREST;
  o.snap_to_vertices = bool(choose_parameter(get_parameter(np, internal_np::snap_to_vertices), o.snap_to_vertices));
  o.gap_bridging = double(choose_parameter(get_parameter(np, internal_np::gap_bridging), o.gap_bridging));
  o.spur_length = double(choose_parameter(get_parameter(np, internal_np::spur_length), o.spur_length));
  o.contrast_threshold = double(choose_parameter(get_parameter(np, internal_np::contrast_threshold), default_contrast));
  return o;
}

} // namespace internal

/*!
 * \ingroup PkgFeatureLinesRef
 * \brief extracts the feature lines of §4 of the paper: the valley lines of the canyon function `z`
 * inside the region of interest (ROI) \f$z < \epsilon\f$.
 *
 * At each ROI vertex, `z` is fitted by the quadratic (4.1) in the tangent plane of the vertex normal
 * (least squares over the 1-ring, or the 2-ring where the 1-ring has fewer than 5 vertices or is
 * degenerate); the eigenvector \f$\tilde e_1\f$ of the largest eigenvalue \f$\lambda_1\f$ is the
 * direction across the valley. Valley points are then found in one of two ways:
 * - `snap_to_vertices(true)` (default): ROI vertices where \f$\lambda_1 > 0\f$ and `z` is minimal
 *   across the valley (compared with `z` where the line through the vertex along \f$\pm\tilde e_1\f$
 *   leaves its 1-ring), or minimal over their whole 1-ring (where valleys cross), are valley points;
 *   mesh edges between two of them that run along the valley (more than about 26° away from
 *   \f$\tilde e_1\f$) are segments. Cycles of at most 5 segments (a band two vertices wide) are broken
 *   at their highest-z segment, and lines through the two ends of one mesh edge are joined there.
 *   This is robust where the minimum of `z` lies on the vertices, as on the creases of CAD meshes.
 * - `snap_to_vertices(false)`: the paper's tests (4.3)-(4.4) on each edge with coherently oriented
 *   \f$\tilde e_1\f$ and \f$\mu_1 \leftarrow \mu_1 / (2\lambda_1)\f$, the valley point placed by
 *   `interpolation`; two valley points in a triangle are joined, three meet at its centroid.
 *
 * Free ends are then joined across gaps of at most `gap_bridging` mean edge lengths (a bridge that
 * passes a point of another line goes through it; after the filters below, the free ends of two lines
 * that face each other across at most 4 × `gap_bridging` are joined too), dangling branches shorter than
 * `spur_length` are removed and links shorter than `spur_length` between two junctions are contracted,
 * the segments are chained into polylines split at junctions, and lines of saliency
 * \f$T(C) = \sum_i |v_{i+1}-v_i| / (1 + (z_i + z_{i+1})/2)\f$ below `saliency_threshold` are dropped,
 * and with `contrast_threshold` k > 0 so are lines whose normal jump (the 75th percentile along the line
 * of the angle between the mean vertex normals on either side, within 4 mean edge lengths; a point whose
 * faces are wider than that, with no vertex on a side, counts as reaching it) is below min(45°, 4k × the
 * surface's own jump: the median of that angle across one edge at about 3000 vertices spread over the
 * mesh, which holds the noise the discs leave and the curvature within them, or 1.55 times its lower
 * quartile where that is less (the median a Rayleigh-distributed noise would give: where creases are dense,
 * as on prisms and gears, the discs near them raise the median); k × the median dihedral angle
 * where no disc can be measured), when the median dihedral angle of the mesh's edges, the noise floor, is
 * at least 10° (on a clean mesh there is no filter). Under noise floors above 37.5° the 45° is 1.2 times the
 * noise floor instead, at most 60°: there the valley lines of the noise reach jumps of 45°. With `spur_length` > 0, lines of at most 20 mean edge lengths whose
 * every point lies within 2 of another line are dropped as well, shortest first (under noise, short
 * branches and small loops beside the line of a crease cut it at their junctions), and the lines they
 * touched continue through those junctions. The paper's literal procedure is
 * `snap_to_vertices(false).gap_bridging(0).spur_length(0)`.
 *
 * A polyline is a `std::vector<GT::Point_3>`; it is closed iff `front() == back()`. Lines are split at
 * junctions, so a junction is an endpoint of (at least) three polylines. No segment is repeated and no
 * segment has zero length. All lengths are in mean edge lengths of `tm`, so the result is invariant to
 * a uniform scaling of the mesh. Computations are in double precision.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam VertexScalarMap a model of `ReadablePropertyMap` with key `vertex_descriptor` and a value
 *         convertible to `double` (the canyon function, 0 on features, about 1 elsewhere)
 * \tparam PolylineOutputIterator an output iterator accepting `std::vector<GT::Point_3>`
 * \param tm the triangle mesh
 * \param z the canyon function
 * \param out receives the polylines
 * \param np optional named parameters:
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `tm`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{the traits whose `Point_3` the polylines are made of}
 *     \cgalParamDefault{the kernel of the point type of the vertex point map}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{roi_threshold}
 *     \cgalParamDescription{\f$\epsilon\f$ of §4.4: only vertices with \f$z < \epsilon\f$ are examined}
 *     \cgalParamType{double \f$\ge 0\f$, in the units of `z`}
 *     \cgalParamDefault{0.15 (Table 5.1)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{saliency_threshold}
 *     \cgalParamDescription{lines with \f$T(C)\f$ below this value are dropped; 0 keeps all}
 *     \cgalParamType{double \f$\ge 0\f$, in mean edge lengths (a line on \f$z = 0\f$ has \f$T(C)\f$ = its length)}
 *     \cgalParamDefault{5}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{interpolation}
 *     \cgalParamDescription{placement of the valley point on an edge (only with `snap_to_vertices(false)`)}
 *     \cgalParamType{`CGAL::Feature_lines::Interpolation`}
 *     \cgalParamDefault{`Interpolation::LINEAR`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{snap_to_vertices}
 *     \cgalParamDescription{vertex-based tracing (see above) instead of the edge tests (4.3)-(4.4)}
 *     \cgalParamType{bool}
 *     \cgalParamDefault{`true`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{gap_bridging}
 *     \cgalParamDescription{longest gap bridged between a free end and a valley point ahead of it (within 60° of
 *       the line's direction, through ROI vertices): first free end to free end, then free end to a line; after
 *       the filters, two free ends at most 4 times this apart that face each other (the gap within 45° of the
 *       direction in which each line leaves its end, over 4 mean edge lengths; within 3 mean edge lengths, the two
 *       directions within 45° of opposite) are joined straight; 0 disables both}
 *     \cgalParamType{double \f$\ge 0\f$, in mean edge lengths}
 *     \cgalParamDefault{2.5}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{spur_length}
 *     \cgalParamDescription{branches from a junction to a free end shorter than this are removed; 0 disables
 *       this and the dropping of short lines beside others (above)}
 *     \cgalParamType{double \f$\ge 0\f$, in mean edge lengths}
 *     \cgalParamDefault{2}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{contrast_threshold}
 *     \cgalParamDescription{k of the contrast filter above; 0 disables it. It reads the mesh's normals, not `z`, so it is
 *       meant for creases (`detect_feature_lines()` turns it on, with k = 1, for `Measure::NORMALS`)}
 *     \cgalParamType{double \f$\ge 0\f$}
 *     \cgalParamDefault{0}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \throws std::invalid_argument if a parameter is NaN, infinite or negative, if a value of `z` is NaN or
 *         infinite, or if `tm` has non-triangle faces or non-finite coordinates.
 * \returns the output iterator past the last polyline.
 */
template <class TriangleMesh, class VertexScalarMap, class PolylineOutputIterator,
          class NP = parameters::Default_named_parameters>
PolylineOutputIterator extract_valley_lines(const TriangleMesh& tm, VertexScalarMap z, PolylineOutputIterator out,
                                            const NP& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NP>::type GT;
  typedef typename GT::Point_3 Point_3;
  typedef typename GetVertexPointMap<TriangleMesh, NP>::const_type VPM;

  const internal::Valley_options options = internal::valley_options_from_parameters(np);
  internal::check_valley_options(options, "extract_valley_lines");
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                             get_const_property_map(CGAL::vertex_point, tm));
  const internal::Discrete_geometry<TriangleMesh> g(tm, vpm);
  std::vector<double> values(g.number_of_vertices());
  for(std::size_t i = 0; i < values.size(); ++i) values[i] = CGAL::to_double(get(z, g.vertex_handles[i]));

  for(const auto& line : internal::extract_valley_polylines(g, values, options)) {
    std::vector<Point_3> polyline;
    polyline.reserve(line.size());
    for(const internal::Vec3& p : line) polyline.push_back(Point_3(p[0], p[1], p[2]));
    *out++ = polyline;
  }
  return out;
}

} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_VALLEY_LINES_H
