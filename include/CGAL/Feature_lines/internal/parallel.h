// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The parallel loops of the package, run by TBB when CGAL is linked with it: fixed blocks of indices,
// and a loop whose threads each keep a work space. Loops that write only to their own indices, and
// sums taken block by block in order, give the same result with any number of threads.

#ifndef CGAL_FEATURE_LINES_INTERNAL_PARALLEL_H
#define CGAL_FEATURE_LINES_INTERNAL_PARALLEL_H

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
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

/// Calls `f(i)` for every i in [0, n), each i a parallel task of its own: for few, long and unequal
/// tasks (the lines of a mesh).
template <class F>
void parallel_for_each_task(std::ptrdiff_t n, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_for(std::ptrdiff_t(0), n, f);
#else
  for(std::ptrdiff_t i = 0; i < n; ++i) f(i);
#endif
}

/// Calls `f(work, i)` for every i in [0, n), in parallel ranges of at least `grain` indices; `work` is
/// the work space of the thread running i, made by `make()` when that thread first needs one (once
/// without TBB). The result is that of the sequential loop where f's result for i does not depend on
/// what earlier indices left in `work` (visit marks, buffers).
template <class Make, class F>
void parallel_for_each_index_with(std::ptrdiff_t n, std::ptrdiff_t grain, const Make& make, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::enumerable_thread_specific<decltype(make())> work(make);
  tbb::parallel_for(tbb::blocked_range<std::ptrdiff_t>(0, n, (std::max)(std::ptrdiff_t(1), grain)),
                    [&](const tbb::blocked_range<std::ptrdiff_t>& r) {
                      auto& w = work.local();
                      for(std::ptrdiff_t i = r.begin(); i < r.end(); ++i) f(w, i);
                    });
#else
  (void)grain;
  auto w = make();
  for(std::ptrdiff_t i = 0; i < n; ++i) f(w, i);
#endif
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
