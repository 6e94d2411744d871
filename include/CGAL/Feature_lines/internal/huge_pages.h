// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Large arrays in transparent huge pages. The package's per-vertex and per-face arrays are written
// right after they are allocated, and on Linux the first write of each 4 KB page is a page fault:
// on a large mesh those faults are a large part of the geometry and of the systems' setup
// (benchmark/README.md, "Huge pages"). Advising the kernel to back an array with 2 MB pages before it
// is first written makes that one fault per 2 MB. Elsewhere, and where the kernel declines, nothing
// changes; the values and the results never depend on it.

#ifndef CGAL_FEATURE_LINES_INTERNAL_HUGE_PAGES_H
#define CGAL_FEATURE_LINES_INTERNAL_HUGE_PAGES_H

#include <CGAL/assertions.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Feature_lines {
namespace internal {

// Arrays smaller than this (bytes) are left alone: they hold at most one huge page.
constexpr std::size_t huge_page_array_min_bytes = std::size_t(4) << 20;

/// Asks for huge pages under [p, p + bytes), memory not yet written, widened to whole pages: the
/// memory of a large allocation is a mapping of its own, whose first page holds the allocator's header.
inline void advise_huge_pages(const void* p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t page = 4096; // the smallest page of the kernels the package runs on
  if(p == nullptr || bytes < huge_page_array_min_bytes) return;
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(p) & ~(page - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + bytes + page - 1) & ~(page - 1);
  madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE); // a hint: errors are ignored
#else
  (void)p;
  (void)bytes;
#endif
}

/// `v.reserve(n)` for an empty `v`, its memory advised for huge pages before anything is written.
template <class T, class A>
void reserve_in_huge_pages(std::vector<T, A>& v, std::size_t n)
{
  CGAL_precondition(v.empty());
  if(v.capacity() >= n) return;
  std::vector<T, A>().swap(v);
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

/// `v.assign(n, value)`, new memory advised for huge pages before it is written.
template <class T, class A>
void assign_in_huge_pages(std::vector<T, A>& v, std::size_t n, const T& value = T())
{
  v.clear();
  reserve_in_huge_pages(v, n);
  v.assign(n, value);
}

/// A copy of `from` in memory advised for huge pages before it is written.
template <class Source>
Eigen::Matrix<typename Source::Scalar, Eigen::Dynamic, Eigen::Dynamic> matrix_in_huge_pages(const Eigen::DenseBase<Source>& from)
{
  Eigen::Matrix<typename Source::Scalar, Eigen::Dynamic, Eigen::Dynamic> m(from.rows(), from.cols());
  advise_huge_pages(m.data(), std::size_t(m.size()) * sizeof(typename Source::Scalar));
  m = from;
  return m;
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_HUGE_PAGES_H
