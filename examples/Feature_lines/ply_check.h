// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The feature_lines tool's check of a PLY file before CGAL 5.5's readers see it; shared with the
// fuzzer (test/Feature_lines/fuzz), which found the reader bugs it guards against.

#ifndef CGAL_FEATURE_LINES_EXAMPLES_PLY_CHECK_H
#define CGAL_FEATURE_LINES_EXAMPLES_PLY_CHECK_H

#include <CGAL/IO/PLY.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

// CGAL 5.5's Surface_mesh PLY reader uses the face indices of the file unchecked (a heap overflow,
// found by the fuzzer): the file is checked with the generic soup reader first.
template <class Point>
bool ply_indices_in_range(const std::string& path)
{
  // Its header parser also adds a property to the last element unchecked (a "property" line
  // before any "element" line is undefined behaviour) and reads a negative element count as a
  // huge one (the readers then loop for ever): both found by the fuzzer too.
  std::ifstream header(path, std::ios::binary | std::ios::ate);
  const auto file_size = static_cast<unsigned long long>(header.tellg());
  header.seekg(0);
  bool element = false;
  for(std::string line, keyword; std::getline(header, line) && keyword != "end_header";) {
    std::istringstream words(line);
    words >> keyword;
    if(keyword == "element") {
      std::string name, count;
      words >> name >> count;
      if(count.empty() || count.size() > 18 || count.find_first_not_of("0123456789") != std::string::npos ||
         std::stoull(count) > file_size)
        return false;
      element = true;
    }
    if(keyword == "property" && !element) return false;
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::ifstream is(path, std::ios::binary);
  if(!CGAL::IO::read_PLY(is, points, polygons)) return false;
  for(const auto& polygon : polygons)
    for(std::size_t i : polygon) if(i >= points.size()) return false;
  return true;
}

#endif
