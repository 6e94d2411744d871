// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one parallel loop of the package: fixed blocks of indices, run by TBB when CGAL is linked
// with it. Loops that write only to their own indices, and sums taken block by block in order,
// give the same result with any number of threads.

#ifndef CGAL_FEATURE_LINES_INTERNAL_PARALLEL_H
#define CGAL_FEATURE_LINES_INTERNAL_PARALLEL_H

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <cstddef>

namespace CGAL {
namespace Feature_lines {
namespace internal {

constexpr std::ptrdiff_t parallel_block_size = 2048;

inline std::ptrdiff_t number_of_blocks(std::ptrdiff_t n) { return (n + parallel_block_size - 1) / parallel_block_size; }

/// Calls `f(block, begin, end)` on the consecutive index ranges of `parallel_block_size` covering [0, n).
template <class F>
void for_each_block(std::ptrdiff_t n, const F& f)
{
  const std::ptrdiff_t blocks = number_of_blocks(n);
  auto run = [&](std::ptrdiff_t b) { f(b, b * parallel_block_size, (std::min)(n, (b + 1) * parallel_block_size)); };
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_for(std::ptrdiff_t(0), blocks, run);
#else
  for(std::ptrdiff_t b = 0; b < blocks; ++b) run(b);
#endif
}

/// Calls `f(i)` for every i in [0, n), in parallel blocks.
template <class F>
void parallel_for_each_index(std::ptrdiff_t n, const F& f)
{
  for_each_block(n, [&](std::ptrdiff_t, std::ptrdiff_t begin, std::ptrdiff_t end) {
    for(std::ptrdiff_t i = begin; i < end; ++i) f(i);
  });
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
