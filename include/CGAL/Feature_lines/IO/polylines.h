// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading and writing CGAL's polylines text format: one polyline per line, `N x1 y1 z1 ... xN yN zN`.
// Numbers are written and parsed with <charconv>, so the result does not depend on the stream's
// locale or formatting flags, and a round trip at precision 17 is exact for doubles.

#ifndef CGAL_FEATURE_LINES_IO_POLYLINES_H
#define CGAL_FEATURE_LINES_IO_POLYLINES_H

#include <CGAL/number_utils.h>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace IO {
namespace internal {

// Points reserved per polyline before any coordinate is read: a huge N costs nothing up front.
constexpr std::size_t max_reserved_points = 4096;

// Walks the whitespace-separated tokens of one line.
class Line_tokens
{
public:
  explicit Line_tokens(const std::string& line) : m_pos(line.data()), m_end(line.data() + line.size()) {}

  bool at_end() { skip_blanks(); return m_pos == m_end; }

  bool next_count(long long& n) { return next_number(n) && n >= 0; }

  bool next_coordinate(double& d) { return next_number(d) && std::isfinite(d); }

  // The next whitespace-separated token, whatever it is; false at the end of the line.
  bool next_token(std::string& token)
  {
    skip_blanks();
    const char* token_end = m_pos;
    while(token_end != m_end && !is_blank(*token_end)) ++token_end;
    if(token_end == m_pos) return false;
    token.assign(m_pos, token_end);
    m_pos = token_end;
    return true;
  }

private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
  void skip_blanks() { while(m_pos != m_end && is_blank(*m_pos)) ++m_pos; }

  // The whole token must be a number of type T (no trailing characters, no overflow).
  template <class T>
  bool next_number(T& value)
  {
    skip_blanks();
    const char* token_end = m_pos;
    while(token_end != m_end && !is_blank(*token_end)) ++token_end;
    if(token_end == m_pos) return false;
    const std::from_chars_result r = std::from_chars(m_pos, token_end, value);
    if(r.ec != std::errc() || r.ptr != token_end) return false;
    m_pos = token_end;
    return true;
  }

  const char* m_pos;
  const char* m_end;
};

inline bool is_skipped_line(const std::string& line)
{
  const std::size_t first = line.find_first_not_of(" \t\r\v\f");
  return first == std::string::npos || line[first] == '#';
}

template <class Point>
bool parse_polyline(const std::string& line, std::vector<Point>& polyline)
{
  Line_tokens tokens(line);
  long long n = 0;
  if(!tokens.next_count(n) || n < 2) return false;
  polyline.reserve(static_cast<std::size_t>(n) < max_reserved_points ? static_cast<std::size_t>(n)
                                                                      : max_reserved_points);
  for(long long i = 0; i < n; ++i) {
    double x, y, z;
    if(!tokens.next_coordinate(x) || !tokens.next_coordinate(y) || !tokens.next_coordinate(z)) return false;
    polyline.emplace_back(x, y, z);
  }
  return tokens.at_end();
}

template <class Point>
bool is_writable_point(const Point& p)
{
  return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
         std::isfinite(CGAL::to_double(p.z()));
}

template <class PolylineRange>
bool is_writable(const PolylineRange& polylines)
{
  for(const auto& polyline : polylines) {
    if(std::distance(std::begin(polyline), std::end(polyline)) < 2) return false;
    for(const auto& p : polyline)
      if(!is_writable_point(p)) return false;
  }
  return true;
}

inline void write_count(std::ostream& os, std::ptrdiff_t n)
{
  char buffer[32];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), n);
  os.write(buffer, r.ptr - buffer);
}

inline void write_coordinate(std::ostream& os, double d, int precision)
{
  char buffer[64]; // "-d.dddddddddddddddde-308" at most: precision is at most 17
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), d, std::chars_format::general,
                                               precision);
  os.write(buffer, r.ptr - buffer);
}

} // namespace internal

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief writes polylines to a stream in \cgal's polylines text format.
 *
 * Each polyline is written on its own line as `N x1 y1 z1 ... xN yN zN`, with single spaces, in the
 * order of the range. A closed polyline is one whose first and last points are equal (\cgal's
 * convention); it is written as given, so its first point appears twice.
 * Coordinates are converted with `CGAL::to_double()` and written without regard to the stream's
 * locale or formatting flags. With the default precision of 17 significant digits, reading the output
 * with `read_polylines()` gives back bitwise the same doubles (negative zero and subnormals included).
 *
 * Nothing is written, and `false` is returned, if a polyline has fewer than two points or a
 * coordinate that is not finite: the output is always a file that `read_polylines()` accepts.
 *
 * \tparam PolylineRange a range of ranges of points; the point type has `x()`, `y()`, `z()` whose
 *         values `CGAL::to_double()` accepts (for example `Kernel::Point_3`)
 * \param os the output stream
 * \param polylines the polylines to write
 * \param precision the number of significant digits of each coordinate, clamped to [1, 17]
 *        (17 is enough for an exact round trip of any double; fewer digits round)
 * \return `true` if every polyline was written and the stream is still good, `false` otherwise
 * \see `read_polylines()`
 */
template <class PolylineRange>
bool write_polylines(std::ostream& os, const PolylineRange& polylines, int precision = 17)
{
  if(!os || !internal::is_writable(polylines)) return false;
  precision = precision < 1 ? 1 : precision > 17 ? 17 : precision;
  for(const auto& polyline : polylines) {
    internal::write_count(os, std::distance(std::begin(polyline), std::end(polyline)));
    for(const auto& p : polyline) {
      for(double d : {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}) {
        os.put(' ');
        internal::write_coordinate(os, d, precision);
      }
    }
    os.put('\n');
  }
  return bool(os);
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief writes polylines to a file in \cgal's polylines text format.
 *
 * Same as the stream overload. If the polylines cannot be written (see there), the file is neither
 * created nor truncated.
 *
 * \tparam PolylineRange a range of ranges of points, as in the stream overload
 * \param fname the name of the output file
 * \param polylines the polylines to write
 * \param precision the number of significant digits of each coordinate
 * \return `true` if the file could be opened and every polyline was written, `false` otherwise
 */
template <class PolylineRange>
bool write_polylines(const std::string& fname, const PolylineRange& polylines, int precision = 17)
{
  if(!internal::is_writable(polylines)) return false;
  std::ofstream os(fname);
  return write_polylines(os, polylines, precision) && bool(os.flush());
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief reads polylines in \cgal's polylines text format from a stream.
 *
 * The input is read line by line. Each line is either
 * - blank (only spaces, tabs or a carriage return, so files with Windows line ends are read),
 * - a comment, whose first non-blank character is `#`, or
 * - one polyline `N x1 y1 z1 ... xN yN zN`: a non-negative integer `N` followed by exactly `3N`
 *   finite numbers in the range of `double`, separated by blanks.
 *
 * A polyline must have at least two points: `N` = 0 or 1 is an error, as \cgal's tools never write
 * such lines and they are not curves (two equal points, a polyline of length zero, are accepted).
 * A polyline whose first and last points are equal is closed, and it is returned as it was written.
 * Anything else is an error: a token that is not a number (`nan` and `inf` included), a negative or
 * non-integer `N`, a line with fewer or more than `3N` coordinates, a comment after the coordinates.
 * Memory grows with the points actually read, never with the announced `N`.
 *
 * \tparam Point a point type constructible from three `double`s, for example `Kernel::Point_3`
 * \param is the input stream
 * \param polylines on success, the polylines read (its previous content is replaced); on failure, unchanged
 * \return `true` if the whole input was read without error, `false` otherwise
 * \see `write_polylines()`
 */
template <class Point>
bool read_polylines(std::istream& is, std::vector<std::vector<Point>>& polylines)
{
  if(!is) return false;
  std::vector<std::vector<Point>> result;
  std::string line;
  while(std::getline(is, line)) {
    if(internal::is_skipped_line(line)) continue;
    result.emplace_back();
    if(!internal::parse_polyline(line, result.back())) return false;
  }
  if(is.bad()) return false;
  polylines.swap(result);
  return true;
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief reads polylines in \cgal's polylines text format from a file.
 *
 * Same as the stream overload.
 *
 * \tparam Point a point type constructible from three `double`s
 * \param fname the name of the input file
 * \param polylines on success, the polylines read (its previous content is replaced); on failure, unchanged
 * \return `true` if the file could be opened and read without error, `false` otherwise
 */
template <class Point>
bool read_polylines(const std::string& fname, std::vector<std::vector<Point>>& polylines)
{
  std::ifstream is(fname);
  return is.is_open() && read_polylines(is, polylines);
}

} // namespace IO
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_IO_POLYLINES_H
