// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A measure u0 may be scalar or vector valued (k channels sharing one canyon function z):
// this trait reads the channels of a property-map value.

#ifndef CGAL_FEATURE_LINES_INTERNAL_MEASURE_CHANNELS_H
#define CGAL_FEATURE_LINES_INTERNAL_MEASURE_CHANNELS_H

#include <CGAL/number_utils.h>

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Feature_lines {
namespace internal {

template <class T, class = void>
struct Measure_channels // scalar: any number type CGAL::to_double accepts
{
  static constexpr int size = 1;
  static double get(const T& t, int) { return CGAL::to_double(t); }
  static T make(const double* c) { return T(c[0]); }
};

template <class T> // 3D vectors (Kernel::Vector_3 and alike): three channels
struct Measure_channels<T, std::void_t<decltype(std::declval<const T&>().z())> >
{
  static constexpr int size = 3;
  static double get(const T& t, int c) { return CGAL::to_double(c == 0 ? t.x() : c == 1 ? t.y() : t.z()); }
  static T make(const double* c) { return T(c[0], c[1], c[2]); }
};

template <class FT, std::size_t N>
struct Measure_channels<std::array<FT, N>, void>
{
  static constexpr int size = int(N);
  static double get(const std::array<FT, N>& t, int c) { return CGAL::to_double(t[std::size_t(c)]); }
  static std::array<FT, N> make(const double* c)
  {
    std::array<FT, N> a;
    for(std::size_t i = 0; i < N; ++i) a[i] = FT(c[i]);
    return a;
  }
};

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
