// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Polylines as the vertex and edge elements of an ASCII PLY file, which MeshLab and ParaView open.

#ifndef CGAL_FEATURE_LINES_IO_PLY_LINES_H
#define CGAL_FEATURE_LINES_IO_PLY_LINES_H

#include <CGAL/Feature_lines/IO/internal/indexed_polylines.h>
#include <CGAL/Feature_lines/IO/polylines.h>

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace IO {
namespace internal {

struct PLY_element
{
  std::string name;
  long long count = 0;
  std::vector<std::string> properties; // names
  std::vector<bool> is_list;
};

// The elements of an ASCII PLY header, or false if it is not one.
inline bool read_ascii_PLY_header(std::istream& is, std::vector<PLY_element>& elements)
{
  std::string line, word;
  if(!std::getline(is, line)) return false;
  Line_tokens first(line);
  if(!first.next_token(word) || word != "ply" || !first.at_end()) return false;
  bool format = false;
  while(std::getline(is, line)) {
    Line_tokens tokens(line);
    if(!tokens.next_token(word)) continue;
    if(word == "end_header") return format;
    if(word == "format") {
      std::string type, version;
      format = tokens.next_token(type) && type == "ascii" && tokens.next_token(version) && version == "1.0" && tokens.at_end();
      if(!format) return false;
    } else if(word == "element") {
      elements.emplace_back();
      if(!tokens.next_token(elements.back().name) || !tokens.next_count(elements.back().count) || !tokens.at_end())
        return false;
    } else if(word == "property") {
      std::string type, name;
      if(elements.empty() || !tokens.next_token(type)) return false;
      const bool list = type == "list";
      if(list && !(tokens.next_token(type) && tokens.next_token(type))) return false; // the count and item types
      if(!tokens.next_token(name) || !tokens.at_end()) return false;
      elements.back().properties.push_back(name);
      elements.back().is_list.push_back(list);
    } else if(word != "comment" && word != "obj_info") {
      return false;
    }
  }
  return false;
}

// The vertex index of a `vertex1` / `vertex2` token, or false if it is not a non-negative integer.
inline bool parse_PLY_index(Stream_tokens& tokens, std::size_t& index)
{
  long long i = 0;
  if(!tokens.next_count(i)) return false;
  index = static_cast<std::size_t>(i);
  return true;
}

// Edges chained in file order: an edge whose first vertex ends the current open chain continues it.
inline void add_PLY_edge(std::vector<std::vector<std::size_t> >& lines, std::size_t a, std::size_t b)
{
  if(lines.empty() || lines.back().back() != a || lines.back().front() == lines.back().back())
    lines.push_back({a});
  lines.back().push_back(b);
}

} // namespace internal

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief writes polylines to a stream as an ASCII PLY file with `vertex` (`double x, y, z`) and `edge`
 *        (`int vertex1, vertex2`) elements.
 *
 * Each polyline has its own vertices, written in order, and one edge per segment, in order. A closed
 * polyline (first point equal to the last) writes its first point once and its last edge ends at its
 * first vertex, so that `read_PLY_lines()` gives it back closed. Coordinates are written as by
 * `write_polylines()`, regardless of the stream's locale and flags. Nothing is written, and `false` is
 * returned, if a polyline has fewer than two points, a coordinate is not finite, or there are more
 * vertices than a PLY `int` indexes.
 *
 * \tparam PolylineRange a range of ranges of points, as in `write_polylines()`
 * \param os the output stream
 * \param polylines the polylines to write
 * \param precision the number of significant digits of each coordinate, clamped to [1, 17]
 *        (17: `read_PLY_lines()` gives back bitwise the same doubles)
 * \return `true` if every polyline was written and the stream is still good
 * \see `read_PLY_lines()`, `write_lines()`
 */
template <class PolylineRange>
bool write_PLY_lines(std::ostream& os, const PolylineRange& polylines, int precision = 17)
{
  if(!os || !internal::is_writable(polylines)) return false;
  precision = internal::clamped_precision(precision);
  const internal::Indexed_polylines indexed = internal::index_polylines(polylines);
  if(indexed.points.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) return false;
  std::size_t edges = 0;
  for(const auto& line : indexed.lines) edges += line.size() - 1;
  os << "ply\nformat ascii 1.0\ncomment feature lines: " << indexed.lines.size()
     << " polylines, each a chain of edges\nelement vertex " << indexed.points.size()
     << "\nproperty double x\nproperty double y\nproperty double z\nelement edge " << edges
     << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for(const auto& c : indexed.points) {
    internal::write_coordinates(os, c, precision);
    os.put('\n');
  }
  for(const auto& line : indexed.lines)
    for(std::size_t i = 1; i < line.size(); ++i) os << line[i - 1] << ' ' << line[i] << '\n';
  return bool(os);
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief writes polylines to a PLY file; same as the stream overload.
 * \param fname the path of the file
 * \param polylines the polylines to write
 * \param precision the number of significant digits of each coordinate, clamped to [1, 17]
 *
 * If the polylines cannot be written, the file is neither created nor truncated.
 * \return `true` if the file could be opened and every polyline was written
 */
template <class PolylineRange>
bool write_PLY_lines(const std::string& fname, const PolylineRange& polylines, int precision = 17)
{
  if(!internal::is_writable(polylines)) return false;
  std::ofstream os(fname);
  return write_PLY_lines(os, polylines, precision) && bool(os.flush());
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief reads the edges of an ASCII PLY stream as polylines.
 *
 * The `vertex` element must have the properties `x`, `y` and `z`; the `edge` element, if there is one,
 * `vertex1` and `vertex2`. Other properties and elements (faces, colours...) are skipped. The edges
 * are chained in file order: an edge continues the current polyline if its `vertex1` is the last
 * vertex of the polyline and the polyline is not closed (its last vertex is not its first); otherwise
 * it starts a new one. This gives back the polylines of `write_PLY_lines()` exactly, and any other
 * file's edges as polylines that cover each edge once.
 * Errors: a binary PLY (not read by this function), a malformed header, a missing coordinate or
 * edge property, a token that is not a finite number, a vertex index out of range, a file shorter
 * than its header says, an element with a count but no property.
 *
 * \tparam Point a point type constructible from three `double`s
 * \param is the input stream
 * \param polylines on success, the polylines read (its previous content is replaced); on failure, unchanged
 * \return `true` if the whole input was read without error
 * \see `write_PLY_lines()`, `read_lines()`
 */
template <class Point>
bool read_PLY_lines(std::istream& is, std::vector<std::vector<Point> >& polylines)
{
  std::vector<internal::PLY_element> elements;
  if(!is || !internal::read_ascii_PLY_header(is, elements)) return false;
  internal::Indexed_polylines indexed;
  internal::Stream_tokens tokens(is, false);
  std::string token;
  for(const internal::PLY_element& element : elements) {
    const bool vertex = element.name == "vertex", edge = element.name == "edge";
    const std::vector<std::string> needed = vertex ? std::vector<std::string>{"x", "y", "z"}
                                            : edge ? std::vector<std::string>{"vertex1", "vertex2"}
                                                   : std::vector<std::string>{};
    for(const std::string& name : needed)
      if(std::find(element.properties.begin(), element.properties.end(), name) == element.properties.end()) return false;
    if(element.count > 0 && element.properties.empty()) return false;
    for(long long instance = 0; instance < element.count; ++instance) {
      internal::Coordinates c{{0., 0., 0.}};
      std::size_t ends[2] = {0, 0};
      for(std::size_t k = 0; k < element.properties.size(); ++k) {
        const std::string& name = element.properties[k];
        long long n = 1; // the number of tokens to skip
        if(element.is_list[k] && !tokens.next_count(n)) return false;
        if(!element.is_list[k] && vertex && (name == "x" || name == "y" || name == "z")) {
          if(!tokens.next_coordinate(c[name[0] - 'x'])) return false;
        } else if(!element.is_list[k] && edge && (name == "vertex1" || name == "vertex2")) {
          if(!internal::parse_PLY_index(tokens, ends[name == "vertex2"])) return false;
        } else {
          for(long long i = 0; i < n; ++i)
            if(!tokens.next(token)) return false;
        }
      }
      if(vertex) indexed.points.push_back(c);
      if(edge) internal::add_PLY_edge(indexed.lines, ends[0], ends[1]);
    }
  }
  return !is.bad() && internal::polylines_from_indices(indexed, polylines);
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief reads the edges of an ASCII PLY file; same as the stream overload.
 * \param fname the path of the file
 * \param polylines on success, the polylines read (its previous content is replaced); on failure, unchanged
 * \return `true` if the file could be opened and read without error
 */
template <class Point>
bool read_PLY_lines(const std::string& fname, std::vector<std::vector<Point> >& polylines)
{
  std::ifstream is(fname, std::ios::binary);
  return is.is_open() && read_PLY_lines(is, polylines);
}

} // namespace IO
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_IO_PLY_LINES_H
