// CAD-like test meshes with analytic creases: an irregularly triangulated, rotated cube and a
// capped cylinder. Each comes with its exact crease polylines as ground truth.
#ifndef FEATURE_LINES_TEST_CAD_MESHES_H
#define FEATURE_LINES_TEST_CAD_MESHES_H

#include "quality_metrics.h"
#include "test_meshes.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace cad_meshes {

struct Cad_mesh
{
  test_meshes::Soup soup;
  quality::Polylines creases;  // exact feature curves
};

namespace internal {

typedef quality::K K;
typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
typedef CGAL::Delaunay_triangulation_2<K, Tds> Delaunay;

// Delaunay triangles of a planar point set given in 2D coordinates `uv` with soup indices `ids`.
// Triangles come counter-clockwise in (u, v): the face normal is u x v. The point set must be
// convex-hull-bounded by the intended boundary (boundary points on the hull, interior inside).
inline void add_planar_patch(const std::vector<std::array<double, 2> >& uv, const std::vector<std::size_t>& ids,
                             bool flip, test_meshes::Soup& soup)
{
  std::vector<std::pair<K::Point_2, std::size_t> > pts;
  for(std::size_t i = 0; i < uv.size(); ++i) pts.emplace_back(K::Point_2(uv[i][0], uv[i][1]), ids[i]);
  Delaunay dt;
  dt.insert(pts.begin(), pts.end());
  for(auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    std::array<std::size_t, 3> t = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    if(flip) std::swap(t[1], t[2]);
    soup.triangles.push_back(t);
  }
}

// Uniform in [0, 1) from mt19937 with our own conversion (portable across standard libraries).
inline double uniform01(std::mt19937& rng) { return double(rng()) / 4294967296.; }

// Sorted, strictly increasing parameters in (0, 1): n - 1 cuts of [0, 1] into n unequal pieces.
inline std::vector<double> random_cuts(std::size_t n, std::mt19937& rng)
{
  std::vector<double> t;
  for(std::size_t i = 1; i < n; ++i) t.push_back((double(i) + 0.7 * (uniform01(rng) - 0.5)) / double(n));
  return t;
}

typedef std::array<double, 3> P3;

// Rotation about a generic axis, so no cube edge is parallel to a coordinate axis.
inline P3 rotate(const P3& p)
{
  const double ax[3] = {0.267261, 0.534522, 0.801784};  // (1,2,3)/|(1,2,3)|
  const double a = 0.7, c = std::cos(a), s = std::sin(a);
  const double d = ax[0] * p[0] + ax[1] * p[1] + ax[2] * p[2];
  const P3 cr = {ax[1] * p[2] - ax[2] * p[1], ax[2] * p[0] - ax[0] * p[2], ax[0] * p[1] - ax[1] * p[0]};
  P3 r;
  for(int k = 0; k < 3; ++k) r[k] = p[k] * c + cr[k] * s + ax[k] * d * (1. - c);
  return r;
}

// Cube [-1,1]^3 before rotation: a vertex registry keyed by integer lattice positions so that faces
// share their boundary vertices. Corners use key coordinate +-2N, edge points use the cut index.
class Cube_builder
{
public:
  Cube_builder(std::size_t n, unsigned seed) : n_(n), rng_(seed)
  {
    for(int e = 0; e < 12; ++e) cuts_[e] = random_cuts(n, rng_);
  }

  test_meshes::Soup& soup() { return soup_; }

  // One face: axis `a` fixed at sign `s`; (u, v) are the other two axes, ordered so u x v = outward.
  void add_face(int a, int s)
  {
    int u = (a + 1) % 3, v = (a + 2) % 3;
    if(s < 0) std::swap(u, v);
    std::vector<std::array<double, 2> > uv;
    std::vector<std::size_t> ids;
    add_face_boundary(a, s, u, v, uv, ids);
    add_face_interior(a, s, u, v, uv, ids);
    add_planar_patch(uv, ids, false, soup_);
  }

private:
  std::size_t vertex(const P3& p)
  {
    const std::array<long, 3> key = {std::lround(p[0] * 1e6), std::lround(p[1] * 1e6), std::lround(p[2] * 1e6)};
    const auto it = index_.find(key);
    if(it != index_.end()) return it->second;
    soup_.points.push_back(rotate(p));
    return index_[key] = soup_.points.size() - 1;
  }

  // The 12 cube edges: edge along axis `d` at signs (s1, s2) of the two other axes.
  static int edge_id(int d, int s1, int s2) { return 4 * d + 2 * (s1 > 0) + (s2 > 0); }

  void add_point(const P3& p, int u, int v, std::vector<std::array<double, 2> >& uv, std::vector<std::size_t>& ids)
  {
    uv.push_back({p[u], p[v]});
    ids.push_back(vertex(p));
  }

  // Corners and the shared random cuts of the four face edges.
  void add_face_boundary(int a, int s, int u, int v, std::vector<std::array<double, 2> >& uv,
                         std::vector<std::size_t>& ids)
  {
    for(int su : {-1, 1})
      for(int sv : {-1, 1}) {
        P3 p;
        p[a] = s;
        p[u] = su;
        p[v] = sv;
        add_point(p, u, v, uv, ids);
      }
    for(int d : {u, v}) {
      const int o = (d == u) ? v : u;  // the other in-face axis, at +-1 on this edge
      for(int so : {-1, 1}) {
        P3 p;
        p[a] = s;
        p[o] = so;
        // The edge is fixed in the two axes other than d, which are {a, o}.
        const int s1 = p[(d + 1) % 3] > 0 ? 1 : -1, s2 = p[(d + 2) % 3] > 0 ? 1 : -1;
        for(double t : cuts_[edge_id(d, s1, s2)]) {
          p[d] = -1. + 2. * t;
          add_point(p, u, v, uv, ids);
        }
      }
    }
  }

  // Jittered grid strictly inside the face, away from the border so no sliver hugs the crease.
  void add_face_interior(int a, int s, int u, int v, std::vector<std::array<double, 2> >& uv,
                         std::vector<std::size_t>& ids)
  {
    const double h = 2. / double(n_);
    for(std::size_t i = 0; i + 1 < n_; ++i)
      for(std::size_t j = 0; j + 1 < n_; ++j) {
        P3 p;
        p[a] = s;
        p[u] = -1. + h * (double(i) + 1. + 0.7 * (uniform01(rng_) - 0.5));
        p[v] = -1. + h * (double(j) + 1. + 0.7 * (uniform01(rng_) - 0.5));
        add_point(p, u, v, uv, ids);
      }
  }

  std::size_t n_;
  std::mt19937 rng_;
  std::vector<double> cuts_[12];
  std::map<std::array<long, 3>, std::size_t> index_;
  test_meshes::Soup soup_;
};

inline quality::Point to_point(const P3& p) { return quality::Point(p[0], p[1], p[2]); }

} // namespace internal

// Cube of half-size 1 rotated about a generic axis (no edge axis-aligned). Each face is the
// Delaunay triangulation of a jittered (n-1)^2 interior grid plus n-1 random cuts per cube edge,
// shared by the two faces of that edge; closed and outward oriented. n = 24 gives about 3.7K
// vertices. Creases: the 12 cube edges, one straight polyline each.
inline Cad_mesh irregular_cube(std::size_t n = 24, unsigned seed = 1)
{
  internal::Cube_builder b(n, seed);
  for(int a = 0; a < 3; ++a)
    for(int s : {-1, 1}) b.add_face(a, s);
  Cad_mesh m;
  m.soup = b.soup();
  for(int d = 0; d < 3; ++d)
    for(int s1 : {-1, 1})
      for(int s2 : {-1, 1}) {
        internal::P3 p, q;
        p[d] = -1.;
        q[d] = 1.;
        p[(d + 1) % 3] = q[(d + 1) % 3] = s1;
        p[(d + 2) % 3] = q[(d + 2) % 3] = s2;
        m.creases.push_back({internal::to_point(internal::rotate(p)), internal::to_point(internal::rotate(q))});
      }
  return m;
}

// Closed cylinder around z of radius r and height h: n points per ring, m + 1 staggered rings on
// the side, and flat caps that are Delaunay triangulations of the rim plus jittered interior
// points (radius < 0.9 r). Creases: the two rim circles, as closed polylines of 720 exact points.
inline Cad_mesh capped_cylinder(std::size_t n = 64, std::size_t m = 24, double r = 1., double h = 2.,
                                unsigned seed = 1)
{
  Cad_mesh out;
  out.soup = test_meshes::cylinder(n, m, r, h); // the side: m + 1 staggered rings of n points
  test_meshes::Soup& s = out.soup;
  const double pi = 3.14159265358979323846;
  auto id = [&](std::size_t i, std::size_t j) { return j * n + (i % n); };
  // Caps: rim points plus interior points on jittered rings of decreasing size.
  std::mt19937 rng(seed);
  const double ring_step = 2. * pi * r / double(n);  // keep interior spacing close to the rim spacing
  for(std::size_t cap = 0; cap < 2; ++cap) {
    const std::size_t j = cap == 0 ? 0 : m;
    std::vector<std::array<double, 2> > uv;
    std::vector<std::size_t> ids;
    for(std::size_t i = 0; i < n; ++i) {
      uv.push_back({s.points[id(i, j)][0], s.points[id(i, j)][1]});
      ids.push_back(id(i, j));
    }
    for(double rho = r - ring_step; rho > 0.5 * ring_step; rho -= ring_step) {
      const std::size_t k = (std::max)(std::size_t(3), std::size_t(2. * pi * rho / ring_step));
      const double phase = internal::uniform01(rng);
      for(std::size_t i = 0; i < k; ++i) {
        const double rr = (std::min)(0.9 * r, rho + 0.25 * ring_step * (internal::uniform01(rng) - 0.5));
        const double u = 2. * pi * (double(i) + phase + 0.3 * (internal::uniform01(rng) - 0.5)) / double(k);
        s.points.push_back({rr * std::cos(u), rr * std::sin(u), h * double(j) / double(m)});
        uv.push_back({s.points.back()[0], s.points.back()[1]});
        ids.push_back(s.points.size() - 1);
      }
    }
    s.points.push_back({0., 0., h * double(j) / double(m)});
    uv.push_back({0., 0.});
    ids.push_back(s.points.size() - 1);
    internal::add_planar_patch(uv, ids, /*flip: the bottom faces -z*/ cap == 0, s);
  }
  for(double z : {0., h}) {
    quality::Polyline c;
    for(int i = 0; i <= 720; ++i) {
      const double u = 2. * pi * double(i % 720) / 720.;
      c.emplace_back(r * std::cos(u), r * std::sin(u), z);
    }
    out.creases.push_back(c);
  }
  return out;
}

// A block [0, w]² × [0, h] whose four vertical edges are rounded by fillets of radius r, each fillet
// tessellated by k flat strips (an STL-like tessellation: strips and sides are single quads split in
// two, the caps fans around their centres); closed and outward oriented. The strips turn by 90°/k
// (45°/k at the fillets' ends), so the fillets are smooth; the creases are the two cap outlines.
inline Cad_mesh filleted_block(std::size_t k = 3, double w = 1., double r = 0.3, double h = 2.)
{
  Cad_mesh c;
  std::vector<std::array<double, 2> > profile; // counter-clockwise seen from +z
  const double centre[4][2] = {{w - r, r}, {w - r, w - r}, {r, w - r}, {r, r}};
  for(std::size_t corner = 0; corner < 4; ++corner)
    for(std::size_t j = 0; j <= k; ++j) {
      const double a = M_PI / 2 * (double(corner) - 1. + double(j) / double(k));
      profile.push_back({centre[corner][0] + r * std::cos(a), centre[corner][1] + r * std::sin(a)});
    }
  const std::size_t n = profile.size();
  for(double z : {0., h})
    for(const auto& p : profile) c.soup.points.push_back({p[0], p[1], z});
  c.soup.points.push_back({w / 2, w / 2, 0.});
  c.soup.points.push_back({w / 2, w / 2, h});
  const std::size_t bottom = 2 * n, top = 2 * n + 1;
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    c.soup.triangles.push_back({i, j, n + j});
    c.soup.triangles.push_back({i, n + j, n + i});
    c.soup.triangles.push_back({bottom, j, i});
    c.soup.triangles.push_back({top, n + i, n + j});
  }
  for(double z : {0., h}) {
    quality::Polyline outline;
    for(const auto& p : profile) outline.push_back(quality::Point(p[0], p[1], z));
    outline.push_back(outline.front());
    c.creases.push_back(outline);
  }
  return c;
}

} // namespace cad_meshes

#endif
