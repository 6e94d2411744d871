// Generated meshes for tests and benchmarks (no third-party data needed).
#ifndef FEATURE_LINES_TEST_MESHES_H
#define FEATURE_LINES_TEST_MESHES_H

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace test_meshes {

struct Soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::size_t, 3> > triangles;
};

template <class Mesh>
Mesh to_mesh(const Soup& s)
{
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::vector<Point> pts;
  for(const auto& p : s.points) pts.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t> > polys;
  for(const auto& t : s.triangles) polys.push_back({t[0], t[1], t[2]});
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, m);
  return m;
}

// Splits every triangle in four (midpoints shared through an edge map).
inline void subdivide(Soup& s, bool project_to_unit_sphere)
{
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
  auto midpoint = [&](std::size_t a, std::size_t b) {
    auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
    auto it = mid.find(key);
    if(it != mid.end()) return it->second;
    std::array<double, 3> p;
    for(int k = 0; k < 3; ++k) p[k] = 0.5 * (s.points[a][k] + s.points[b][k]);
    if(project_to_unit_sphere) {
      const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      for(double& x : p) x /= l;
    }
    s.points.push_back(p);
    return mid[key] = s.points.size() - 1;
  };
  std::vector<std::array<std::size_t, 3> > out;
  for(const auto& t : s.triangles) {
    const std::size_t a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
    out.push_back({t[0], a, c});
    out.push_back({t[1], b, a});
    out.push_back({t[2], c, b});
    out.push_back({a, b, c});
  }
  s.triangles = out;
}

// Icosphere of radius r: 10 * 4^level + 2 vertices, outward orientation.
inline Soup icosphere(int level, double r = 1.)
{
  Soup s;
  const double t = (1. + std::sqrt(5.)) / 2.;
  const double v[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for(auto& p : v) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    s.points.push_back({p[0] / l, p[1] / l, p[2] / l});
  }
  s.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for(int i = 0; i < level; ++i) subdivide(s, true);
  for(auto& p : s.points) for(double& x : p) x *= r;
  return s;
}

// Torus (genus 1) with radii R > r, n x m quads split in two, outward orientation.
inline Soup torus(std::size_t n, std::size_t m, double R = 1., double r = 0.4)
{
  Soup s;
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, w = 2 * M_PI * j / m;
      s.points.push_back({(R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w)});
    }
  auto id = [&](std::size_t i, std::size_t j) { return (i % n) * m + (j % m); };
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < m; ++j) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

// Open cylinder of radius r around z, height h, n around and m along, outward orientation.
inline Soup cylinder(std::size_t n, std::size_t m, double r, double h)
{
  Soup s;
  for(std::size_t j = 0; j <= m; ++j)
    for(std::size_t i = 0; i < n; ++i) {
      const double u = 2 * M_PI * (i + 0.5 * (j % 2)) / n;
      s.points.push_back({r * std::cos(u), r * std::sin(u), h * double(j) / m});
    }
  auto id = [&](std::size_t i, std::size_t j) { return j * n + (i % n); };
  for(std::size_t j = 0; j < m; ++j)
    for(std::size_t i = 0; i < n; ++i) {
      if(j % 2 == 0) {
        s.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        s.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      }
    }
  return s;
}

// Planar grid on [0,1]^2 (z = 0) with interior vertices jittered: an irregular planar mesh.
inline Soup jittered_grid(std::size_t n, double jitter, unsigned seed = 1)
{
  Soup s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-jitter, jitter);
  const double h = 1. / n;
  for(std::size_t j = 0; j <= n; ++j)
    for(std::size_t i = 0; i <= n; ++i) {
      const bool inner = i > 0 && j > 0 && i < n && j < n;
      s.points.push_back({h * i + (inner ? h * d(rng) : 0.), h * j + (inner ? h * d(rng) : 0.), 0.});
    }
  auto id = [&](std::size_t i, std::size_t j) { return j * (n + 1) + i; };
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i) {
      if((i + j) % 2) {
        s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        s.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        s.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  return s;
}

// `jittered_grid(n, jitter)` with the middle column of vertices at x = 1/2 (n even) and the height
// height(x) plus Gaussian noise of deviation `noise` grid steps: a crease or bend along x = 1/2 under noise.
template <class Height>
Soup profiled_grid(std::size_t n, double jitter, const Height& height, double noise, unsigned seed = 3)
{
  Soup s = jittered_grid(n, jitter);
  for(std::size_t j = 0; j <= n; ++j) s.points[j * (n + 1) + n / 2][0] = 0.5;
  std::mt19937 rng(seed);
  std::normal_distribution<double> d(0., noise / double(n));
  for(auto& p : s.points) p[2] = height(p[0]) + (noise > 0 ? d(rng) : 0.);
  return s;
}

// Heights for `profiled_grid()`: a crease along x = 1/2 that turns the normal by `degrees`, and a bend of
// `degrees` rounded by a circular arc over |x - 1/2| <= `half_width` (its tangents there turn by ±degrees/2).
inline double crease_height(double x, double degrees) { return std::tan(degrees * M_PI / 360.) * std::abs(x - 0.5); }
inline double rounded_bend_height(double x, double degrees, double half_width)
{
  const double half_turn = degrees * M_PI / 360., radius = half_width / std::sin(half_turn), u = std::abs(x - 0.5);
  if(u <= half_width) return radius - std::sqrt(radius * radius - u * u);
  return radius - std::sqrt(radius * radius - half_width * half_width) + (u - half_width) * std::tan(half_turn);
}

inline void reverse_orientation(Soup& s)
{
  for(auto& t : s.triangles) std::swap(t[1], t[2]);
}

} // namespace test_meshes

#endif
