// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The search of a column in a row of a sparse pattern, shared by the assembly and the solvers.

#ifndef CGAL_FEATURE_LINES_INTERNAL_SORTED_LOWER_BOUND_H
#define CGAL_FEATURE_LINES_INTERNAL_SORTED_LOWER_BOUND_H

#include <algorithm>
#include <cstddef>

namespace CGAL {
namespace Feature_lines {
namespace internal {

/// The first position in the sorted [begin, end) whose index is not below j (`std::lower_bound`), by
/// counting on short ranges: the rows of a 1-ring pattern have about 7 entries, where bisection's
/// mispredicted branches cost more than the comparisons.
inline const int* sorted_lower_bound(const int* begin, const int* end, int j)
{
  if(end - begin > 32) return std::lower_bound(begin, end, j);
  std::ptrdiff_t below = 0;
  for(const int* it = begin; it != end; ++it) below += *it < j;
  return begin + below;
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_SORTED_LOWER_BOUND_H
