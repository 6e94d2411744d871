// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading and writing polylines in the format named by the file's extension.

#ifndef CGAL_FEATURE_LINES_IO_LINES_H
#define CGAL_FEATURE_LINES_IO_LINES_H

#include <CGAL/Feature_lines/IO/OBJ_lines.h>
#include <CGAL/Feature_lines/IO/PLY_lines.h>
#include <CGAL/Feature_lines/IO/VTK_lines.h>
#include <CGAL/Feature_lines/IO/polylines.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace IO {

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief the file formats of polylines that `write_lines()` and `read_lines()` choose by extension.
 */
enum class Lines_format
{
  POLYLINES, ///< \cgal's polylines text, `.polylines.txt`: `write_polylines()`
  OBJ,       ///< Wavefront OBJ `v` and `l` elements, `.obj`: `write_OBJ_lines()`
  PLY,       ///< ASCII PLY `vertex` and `edge` elements, `.ply`: `write_PLY_lines()`
  VTK        ///< legacy VTK polygonal data with `LINES`, `.vtk`: `write_VTK_lines()`
};

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief the format named by the extension of `fname`, ignoring case: `.polylines.txt`, `.obj`, `.ply` or `.vtk`.
 * \param fname the path of a lines file
 * \return its format
 * \throws std::invalid_argument for any other extension, with a message that names the file and the
 *         extensions accepted
 */
inline Lines_format lines_format(const std::string& fname)
{
  std::string lower = fname;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const auto ends_with = [&](const std::string& end) {
    return lower.size() > end.size() && lower.compare(lower.size() - end.size(), end.size(), end) == 0;
  };
  if(ends_with(".polylines.txt")) return Lines_format::POLYLINES;
  if(ends_with(".obj")) return Lines_format::OBJ;
  if(ends_with(".ply")) return Lines_format::PLY;
  if(ends_with(".vtk")) return Lines_format::VTK;
  throw std::invalid_argument("unknown extension of the lines file '" + fname +
                              "': expected .polylines.txt, .obj, .ply or .vtk");
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief writes polylines to a file in the format of its extension (see `lines_format()`).
 *
 * The file is written as `fname` + `.tmp` first, then renamed to `fname`: if writing fails, no partial
 * file is left and an existing `fname` stays untouched. Closed polylines (first point equal to the
 * last) stay closed when the file is read back with `read_lines()`.
 *
 * \tparam PolylineRange a range of ranges of points, as in `write_polylines()`
 * \param fname the name of the output file
 * \param polylines the polylines to write
 * \param precision the number of significant digits of each coordinate, clamped to [1, 17]
 * \return `true` if every polyline was written; `false` if a polyline has fewer than two points or a
 *         coordinate that is not finite, or the file cannot be written
 * \throws std::invalid_argument if the extension names no format
 */
template <class PolylineRange>
bool write_lines(const std::string& fname, const PolylineRange& polylines, int precision = 17)
{
  const Lines_format format = lines_format(fname);
  const std::string tmp = fname + ".tmp";
  bool ok = false;
  switch(format) {
    case Lines_format::POLYLINES: ok = write_polylines(tmp, polylines, precision); break;
    case Lines_format::OBJ: ok = write_OBJ_lines(tmp, polylines, precision); break;
    case Lines_format::PLY: ok = write_PLY_lines(tmp, polylines, precision); break;
    case Lines_format::VTK: ok = write_VTK_lines(tmp, polylines, precision); break;
  }
  if(ok && std::rename(tmp.c_str(), fname.c_str()) == 0) return true;
  std::remove(tmp.c_str());
  return false;
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief reads polylines from a file in the format of its extension (see `lines_format()`).
 *
 * \tparam Point a point type constructible from three `double`s
 * \param fname the name of the input file
 * \param polylines on success, the polylines read (its previous content is replaced); on failure, unchanged
 * \return `true` if the file could be opened and read without error (see `read_polylines()`,
 *         `read_OBJ_lines()`, `read_PLY_lines()`, `read_VTK_lines()`)
 * \throws std::invalid_argument if the extension names no format
 */
template <class Point>
bool read_lines(const std::string& fname, std::vector<std::vector<Point> >& polylines)
{
  switch(lines_format(fname)) {
    case Lines_format::POLYLINES: return read_polylines(fname, polylines);
    case Lines_format::OBJ: return read_OBJ_lines(fname, polylines);
    case Lines_format::PLY: return read_PLY_lines(fname, polylines);
    case Lines_format::VTK: return read_VTK_lines(fname, polylines);
  }
  return false;
}

} // namespace IO
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_IO_LINES_H
