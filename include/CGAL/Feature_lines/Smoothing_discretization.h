// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The discretizations of the u-equation (3.4a) that compute_canyon_function() offers.

#ifndef CGAL_FEATURE_LINES_SMOOTHING_DISCRETIZATION_H
#define CGAL_FEATURE_LINES_SMOOTHING_DISCRETIZATION_H

namespace CGAL {
namespace Feature_lines {

/// \ingroup PkgFeatureLinesCanyon
/// Discretization of the u-equation (3.4a).
enum class Smoothing_discretization {
  /// (3.8)/(3.10) as printed: z²Δu + 2z⟨∇z,∇u⟩ with the vertex gradients (3.5); non-symmetric matrix.
  PAPER,
  /// The finite-element weak form of div(z²∇u) with lumped mass: symmetric positive definite.
  SYMMETRIC
};

} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_SMOOTHING_DISCRETIZATION_H
