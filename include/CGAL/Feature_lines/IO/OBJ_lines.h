// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Polylines as Wavefront OBJ line elements (`v` and `l`), which MeshLab, ParaView and Blender open.

#ifndef CGAL_FEATURE_LINES_IO_OBJ_LINES_H
#define CGAL_FEATURE_LINES_IO_OBJ_LINES_H

#include <CGAL/Feature_lines/IO/internal/indexed_polylines.h>
#include <CGAL/Feature_lines/IO/polylines.h>

#include <cstddef>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace IO {
namespace internal {

// The 0-based index of an OBJ `l` token (`i`, `i/t`; negative: relative to the last vertex so far).
inline bool parse_OBJ_index(const std::string& token, std::size_t vertices_so_far, std::size_t& index)
{
  long long i = 0;
  if(!parse_number(token.substr(0, token.find('/')), i) || i == 0) return false;
  if(i < 0) {
    if(static_cast<unsigned long long>(-i) > vertices_so_far) return false;
    index = vertices_so_far - static_cast<std::size_t>(-i);
  } else {
    index = static_cast<std::size_t>(i - 1);
  }
  return true;
}

} // namespace internal

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief writes polylines to a stream as Wavefront OBJ vertices (`v x y z`) and line elements (`l i1 ... iN`).
 *
 * Each polyline has its own vertices, written in order, and one `l` element of 1-based indices. A closed
 * polyline (first point equal to the last) writes its first point once and repeats its first index at
 * the end of its `l` element, so that viewers draw a loop and `read_OBJ_lines()` gives it back closed.
 * Coordinates are written as by `write_polylines()`, regardless of the stream's locale and flags.
 * Nothing is written, and `false` is returned, if a polyline has fewer than two points or a
 * coordinate that is not finite.
 *
 * \tparam PolylineRange a range of ranges of points, as in `write_polylines()`
 * \param os the output stream
 * \param polylines the polylines to write
 * \param precision the number of significant digits of each coordinate, clamped to [1, 17]
 *        (17: `read_OBJ_lines()` gives back bitwise the same doubles)
 * \return `true` if every polyline was written and the stream is still good
 * \see `read_OBJ_lines()`, `write_lines()`
 */
template <class PolylineRange>
bool write_OBJ_lines(std::ostream& os, const PolylineRange& polylines, int precision = 17)
{
  if(!os || !internal::is_writable(polylines)) return false;
  precision = internal::clamped_precision(precision);
  const internal::Indexed_polylines indexed = internal::index_polylines(polylines);
  os << "# feature lines: " << indexed.lines.size() << " polylines\n";
  for(const auto& c : indexed.points) {
    os << "v ";
    internal::write_coordinates(os, c, precision);
    os.put('\n');
  }
  for(const auto& line : indexed.lines) {
    os.put('l');
    for(std::size_t i : line) {
      os.put(' ');
      internal::write_count(os, static_cast<std::ptrdiff_t>(i + 1));
    }
    os.put('\n');
  }
  return bool(os);
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief writes polylines to an OBJ file; same as the stream overload.
 * \param fname the path of the file
 * \param polylines the polylines to write
 * \param precision the number of significant digits of each coordinate, clamped to [1, 17]
 *
 * If the polylines cannot be written, the file is neither created nor truncated.
 * \return `true` if the file could be opened and every polyline was written
 */
template <class PolylineRange>
bool write_OBJ_lines(const std::string& fname, const PolylineRange& polylines, int precision = 17)
{
  if(!internal::is_writable(polylines)) return false;
  std::ofstream os(fname);
  return write_OBJ_lines(os, polylines, precision) && bool(os.flush());
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief reads the line elements of a Wavefront OBJ stream as polylines.
 *
 * Reads every `v x y z` vertex (further numbers on the line, such as colours, are ignored) and every
 * `l` element, whose indices are 1-based, negative (relative to the last vertex read so far), or of
 * the form `i/t`. Each `l` element is one polyline of its vertices' points; one whose last index is its
 * first is closed. Blank lines, comments (`#`) and the other OBJ elements (faces, normals, groups...)
 * are skipped.
 * Errors: a `v` without three finite numbers, an `l` with fewer than two indices, an index that is
 * zero, not an integer or out of range.
 *
 * \tparam Point a point type constructible from three `double`s
 * \param is the input stream
 * \param polylines on success, the polylines read (its previous content is replaced); on failure, unchanged
 * \return `true` if the whole input was read without error
 * \see `write_OBJ_lines()`, `read_lines()`
 */
template <class Point>
bool read_OBJ_lines(std::istream& is, std::vector<std::vector<Point> >& polylines)
{
  if(!is) return false;
  internal::Indexed_polylines indexed;
  std::string line, keyword, token;
  while(std::getline(is, line)) {
    line = line.substr(0, line.find('#'));
    internal::Line_tokens tokens(line);
    if(!tokens.next_token(keyword)) continue;
    if(keyword == "v") {
      internal::Coordinates c;
      if(!tokens.next_coordinate(c[0]) || !tokens.next_coordinate(c[1]) || !tokens.next_coordinate(c[2])) return false;
      indexed.points.push_back(c);
    } else if(keyword == "l") {
      indexed.lines.emplace_back();
      while(tokens.next_token(token)) {
        std::size_t index = 0;
        if(!internal::parse_OBJ_index(token, indexed.points.size(), index)) return false;
        indexed.lines.back().push_back(index);
      }
    }
  }
  return !is.bad() && internal::polylines_from_indices(indexed, polylines);
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief reads the line elements of an OBJ file; same as the stream overload.
 * \param fname the path of the file
 * \param polylines on success, the polylines read (its previous content is replaced); on failure, unchanged
 * \return `true` if the file could be opened and read without error
 */
template <class Point>
bool read_OBJ_lines(const std::string& fname, std::vector<std::vector<Point> >& polylines)
{
  std::ifstream is(fname);
  return is.is_open() && read_OBJ_lines(is, polylines);
}

} // namespace IO
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_IO_OBJ_LINES_H
