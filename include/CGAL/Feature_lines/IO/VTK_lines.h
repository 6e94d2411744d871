// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Polylines as legacy VTK polygonal data with LINES cells, which ParaView and VTK open.

#ifndef CGAL_FEATURE_LINES_IO_VTK_LINES_H
#define CGAL_FEATURE_LINES_IO_VTK_LINES_H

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

// Reads `cells` cells of a legacy VTK cell section whose size field is `size`, into `lines` if given.
inline bool read_VTK_cells(Stream_tokens& tokens, long long cells, long long size,
                           std::vector<std::vector<std::size_t> >* lines)
{
  long long read = 0;
  for(long long c = 0; c < cells; ++c) {
    long long n = 0;
    if(!tokens.next_count(n) || n > size - read - 1) return false;
    read += n + 1;
    if(lines) lines->emplace_back();
    for(long long i = 0; i < n; ++i) {
      long long index = 0;
      if(!tokens.next_count(index)) return false;
      if(lines) lines->back().push_back(static_cast<std::size_t>(index));
    }
  }
  return read == size;
}

} // namespace internal

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief writes polylines to a stream as a legacy VTK file (ASCII, `DATASET POLYDATA`) with one `LINES`
 *        cell per polyline, as ParaView opens it.
 *
 * Each polyline has its own points, written in order as `POINTS n double`. A closed polyline (first
 * point equal to the last) writes its first point once and repeats its first index at the end of its
 * cell, so that ParaView draws a loop and `read_VTK_lines()` gives it back closed. Coordinates are
 * written as by `write_polylines()`, regardless of the stream's locale and flags. Nothing is written,
 * and `false` is returned, if a polyline has fewer than two points or a coordinate that is not finite.
 *
 * \tparam PolylineRange a range of ranges of points, as in `write_polylines()`
 * \param os the output stream
 * \param polylines the polylines to write
 * \param precision the number of significant digits of each coordinate, clamped to [1, 17]
 *        (17: `read_VTK_lines()` gives back bitwise the same doubles)
 * \return `true` if every polyline was written and the stream is still good
 * \see `read_VTK_lines()`, `write_lines()`
 */
template <class PolylineRange>
bool write_VTK_lines(std::ostream& os, const PolylineRange& polylines, int precision = 17)
{
  if(!os || !internal::is_writable(polylines)) return false;
  precision = internal::clamped_precision(precision);
  const internal::Indexed_polylines indexed = internal::index_polylines(polylines);
  std::size_t size = 0;
  for(const auto& line : indexed.lines) size += line.size() + 1;
  os << "# vtk DataFile Version 3.0\nfeature lines\nASCII\nDATASET POLYDATA\nPOINTS " << indexed.points.size()
     << " double\n";
  for(const auto& c : indexed.points) {
    internal::write_coordinates(os, c, precision);
    os.put('\n');
  }
  os << "LINES " << indexed.lines.size() << ' ' << size << '\n';
  for(const auto& line : indexed.lines) {
    os << line.size();
    for(std::size_t i : line) os << ' ' << i;
    os.put('\n');
  }
  return bool(os);
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief writes polylines to a legacy VTK file; same as the stream overload.
 * \param fname the path of the file
 * \param polylines the polylines to write
 * \param precision the number of significant digits of each coordinate, clamped to [1, 17]
 *
 * If the polylines cannot be written, the file is neither created nor truncated.
 * \return `true` if the file could be opened and every polyline was written
 */
template <class PolylineRange>
bool write_VTK_lines(const std::string& fname, const PolylineRange& polylines, int precision = 17)
{
  if(!internal::is_writable(polylines)) return false;
  std::ofstream os(fname);
  return write_VTK_lines(os, polylines, precision) && bool(os.flush());
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief reads the `LINES` cells of a legacy VTK polygonal data stream as polylines.
 *
 * Reads ASCII files in the classic layout (`# vtk DataFile Version` 2.0 to 4.2: a title line, `ASCII`,
 * `DATASET POLYDATA`, then `POINTS n float|double` and cell sections `LINES`, `VERTICES`, `POLYGONS`,
 * `TRIANGLE_STRIPS` of the form `m size` followed by the cells). Each `LINES` cell is one polyline; one
 * whose last index is its first is closed. The other cell sections are skipped, and reading stops at
 * the first attribute section (`POINT_DATA`, `CELL_DATA`).
 * Errors: a binary file, another dataset type, the version 5 layout (`OFFSETS`, `CONNECTIVITY`), a
 * coordinate that is not a finite number, a cell with fewer than two points, an index out of range,
 * a cell section whose size does not match its cells, a file shorter than its counts say.
 *
 * \tparam Point a point type constructible from three `double`s
 * \param is the input stream
 * \param polylines on success, the polylines read (its previous content is replaced); on failure, unchanged
 * \return `true` if the whole input was read without error
 * \see `write_VTK_lines()`, `read_lines()`
 */
template <class Point>
bool read_VTK_lines(std::istream& is, std::vector<std::vector<Point> >& polylines)
{
  std::string version, title;
  if(!is || !std::getline(is, version) || version.rfind("# vtk DataFile Version", 0) != 0 || !std::getline(is, title))
    return false;
  internal::Stream_tokens tokens(is, false);
  std::string format, dataset, type;
  if(!tokens.next(format) || format != "ASCII" || !tokens.next(dataset) || dataset != "DATASET" ||
     !tokens.next(type) || type != "POLYDATA")
    return false;
  internal::Indexed_polylines indexed;
  for(std::string section; tokens.next(section) && section != "POINT_DATA" && section != "CELL_DATA";) {
    long long m = 0, size = 0;
    if(section == "POINTS") {
      if(!tokens.next_count(m) || !tokens.next(type) || (type != "float" && type != "double")) return false;
      for(long long i = 0; i < m; ++i) {
        internal::Coordinates c;
        if(!tokens.next_coordinate(c[0]) || !tokens.next_coordinate(c[1]) || !tokens.next_coordinate(c[2])) return false;
        indexed.points.push_back(c);
      }
    } else if(section == "LINES" || section == "VERTICES" || section == "POLYGONS" || section == "TRIANGLE_STRIPS") {
      if(!tokens.next_count(m) || !tokens.next_count(size) ||
         !internal::read_VTK_cells(tokens, m, size, section == "LINES" ? &indexed.lines : nullptr))
        return false;
    } else {
      return false;
    }
  }
  return !is.bad() && internal::polylines_from_indices(indexed, polylines);
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief reads the `LINES` cells of a legacy VTK file; same as the stream overload.
 * \param fname the path of the file
 * \param polylines on success, the polylines read (its previous content is replaced); on failure, unchanged
 * \return `true` if the file could be opened and read without error
 */
template <class Point>
bool read_VTK_lines(const std::string& fname, std::vector<std::vector<Point> >& polylines)
{
  std::ifstream is(fname, std::ios::binary);
  return is.is_open() && read_VTK_lines(is, polylines);
}

} // namespace IO
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_IO_VTK_LINES_H
