// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the OBJ, PLY and VTK line writers and readers share: polylines as a list of vertices and
// lists of indices into it, and a reader of whitespace-separated tokens across lines.

#ifndef CGAL_FEATURE_LINES_IO_INTERNAL_INDEXED_POLYLINES_H
#define CGAL_FEATURE_LINES_IO_INTERNAL_INDEXED_POLYLINES_H

#include <CGAL/Feature_lines/IO/polylines.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace IO {
namespace internal {

typedef std::array<double, 3> Coordinates;

// Each polyline has its own vertices, in order. A closed polyline (first point == last point)
// stores its first point once and ends with its first index again.
struct Indexed_polylines
{
  std::vector<Coordinates> points;
  std::vector<std::vector<std::size_t> > lines;
};

template <class Point>
Coordinates coordinates(const Point& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

template <class PolylineRange>
Indexed_polylines index_polylines(const PolylineRange& polylines)
{
  Indexed_polylines indexed;
  for(const auto& polyline : polylines) {
    std::vector<Coordinates> line;
    for(const auto& p : polyline) line.push_back(coordinates(p));
    const bool closed = line.front() == line.back();
    const std::size_t first = indexed.points.size();
    indexed.lines.emplace_back();
    for(std::size_t i = 0; i + (closed ? 1 : 0) < line.size(); ++i) {
      indexed.lines.back().push_back(indexed.points.size());
      indexed.points.push_back(line[i]);
    }
    if(closed) indexed.lines.back().push_back(first);
  }
  return indexed;
}

// The polylines of `indexed`, or false if an index is out of range or a line has fewer than two indices.
template <class Point>
bool polylines_from_indices(const Indexed_polylines& indexed, std::vector<std::vector<Point> >& polylines)
{
  std::vector<std::vector<Point> > result;
  for(const auto& line : indexed.lines) {
    if(line.size() < 2) return false;
    result.emplace_back();
    result.back().reserve(line.size());
    for(std::size_t i : line) {
      if(i >= indexed.points.size()) return false;
      const Coordinates& c = indexed.points[i];
      result.back().emplace_back(c[0], c[1], c[2]);
    }
  }
  polylines.swap(result);
  return true;
}

inline void write_coordinates(std::ostream& os, const Coordinates& c, int precision)
{
  for(int k = 0; k < 3; ++k) {
    if(k > 0) os.put(' ');
    write_coordinate(os, c[k], precision);
  }
}

inline int clamped_precision(int precision) { return precision < 1 ? 1 : precision > 17 ? 17 : precision; }

template <class T>
bool parse_number(const std::string& token, T& value)
{
  const std::from_chars_result r = std::from_chars(token.data(), token.data() + token.size(), value);
  return r.ec == std::errc() && r.ptr == token.data() + token.size();
}

// Whitespace-separated tokens of a stream, across line ends; `#` starts a comment to the end of
// the line where `comments` is set.
class Stream_tokens
{
public:
  Stream_tokens(std::istream& is, bool comments) : m_is(is), m_tokens(m_line), m_comments(comments) {}

  bool next(std::string& token)
  {
    while(!m_tokens.next_token(token)) {
      if(!std::getline(m_is, m_line)) return false;
      if(m_comments) m_line = m_line.substr(0, m_line.find('#'));
      m_tokens = Line_tokens(m_line);
    }
    return true;
  }

  bool next_count(long long& n)
  {
    std::string token;
    return next(token) && parse_number(token, n) && n >= 0;
  }

  bool next_coordinate(double& d)
  {
    std::string token;
    return next(token) && parse_number(token, d) && std::isfinite(d);
  }

private:
  std::istream& m_is;
  std::string m_line;
  Line_tokens m_tokens;
  bool m_comments;
};

} // namespace internal
} // namespace IO
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_IO_INTERNAL_INDEXED_POLYLINES_H
