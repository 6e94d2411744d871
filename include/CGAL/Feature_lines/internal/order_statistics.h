// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Order statistics of a sample (medians and quartiles of angles, lengths, jumps), in linear time.

#ifndef CGAL_FEATURE_LINES_INTERNAL_ORDER_STATISTICS_H
#define CGAL_FEATURE_LINES_INTERNAL_ORDER_STATISTICS_H

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

/// The k-th smallest value of v (from 0; k < v.size()); reorders v.
inline double kth_smallest(std::vector<double>& v, std::size_t k)
{
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

/// The upper median of v (the (size / 2)-th smallest value), or `if_empty`; reorders v.
inline double median_in_place(std::vector<double>& v, double if_empty = 0.)
{
  return v.empty() ? if_empty : kth_smallest(v, v.size() / 2);
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_ORDER_STATISTICS_H
