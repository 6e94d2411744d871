// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The built-in measure functions u0 of detect_feature_lines().

#ifndef CGAL_FEATURE_LINES_MEASURE_H
#define CGAL_FEATURE_LINES_MEASURE_H

namespace CGAL {
namespace Feature_lines {

/// \ingroup PkgFeatureLinesMeasures
/// The built-in measures u0 of `detect_feature_lines()` (§5.1).
enum class Measure {
  MEAN_CURVATURE,     ///< (3.7), the paper's default, for creases, ridges and valleys
  GAUSSIAN_CURVATURE, ///< angle defect over mixed area
  CONTOUR,            ///< the contour generator n·v̂ = 0 for `camera_position`: front-facing indicator (with a one-edge ramp)
  VIEW_ALIGNMENT,     ///< n·v̂ (5.2) for `camera_position`: suggestive-like lines
  LIGHTNESS,          ///< CIE L* of the `vertex_color_map`: colour edges
  NORMALS,            ///< the unit vertex normals as a 3-channel measure (Ambrosio–Tortorelli on the normal field): creases, robust to noise
  CONTOUR_BAND        ///< the paper's contour intensity (5.1) for `camera_position`: lines on the two borders of the band |n·v̂| < δ
};

} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_MEASURE_H
