// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The discrete differential geometry of §3.3, computed once per mesh and shared by every
// later stage: face areas |T|, face normals, hat-function gradients ∇φ, cotangent weights,
// vertex areas A (1-ring sum) and A_M (mixed Voronoi), vertex normals, and the operators
// (3.5) gradient, (3.6) Laplace–Beltrami and (.1) divergence. The curvatures are in measures.h.
//
// It depends on no mesh type: the solvers and the valley extraction, which read only this, are then
// compiled once for every input mesh type and for the refined mesh. `Discrete_geometry` reads it from a
// mesh and keeps the mesh's vertex handles.

#ifndef CGAL_FEATURE_LINES_INTERNAL_SURFACE_GEOMETRY_H
#define CGAL_FEATURE_LINES_INTERNAL_SURFACE_GEOMETRY_H

#include <CGAL/Feature_lines/internal/huge_pages.h>
#include <CGAL/Feature_lines/internal/parallel.h>
#include <CGAL/Feature_lines/internal/sorted_lower_bound.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/assertions.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

using Vec3 = Eigen::Vector3d;

/// Lists of indices stored one after another (offsets and indices), such as the faces around each
/// vertex: two arrays instead of one allocation per list. `lists[i]` is a range of list i's indices.
struct Index_lists
{
  typedef std::uint32_t Index; // the systems' sparse matrices index with int, so faces fit too

  struct Range
  {
    const Index *first, *last;
    const Index* begin() const { return first; }
    const Index* end() const { return last; }
    std::size_t size() const { return std::size_t(last - first); }
    bool empty() const { return first == last; }
    Index operator[](std::size_t k) const { return first[k]; }
  };

  std::vector<Index> start{0}; // list i is index[start[i]], ..., index[start[i + 1] - 1]
  std::vector<Index> index;

  Range operator[](std::size_t i) const { return {index.data() + start[i], index.data() + start[i + 1]}; }
  std::size_t size() const { return start.size() - 1; }
};

/// Geometry of one triangle surface with contiguous vertex and face indices (0..n-1). Coordinates are
/// stored in double precision and can be normalized (`p' = scale * (p - center)`) so that results do not
/// depend on units. Vertices are numbered along a Hilbert curve and faces by their first vertex:
/// neighbours get near indices, which keeps the sparse products of the solvers in cache on large meshes.
/// A class template only so that a translation unit compiles just the members it uses; the stages all use
/// one type, `Surface_geometry`.
template <class = void>
class Basic_surface_geometry
{
public:
  typedef Eigen::SparseMatrix<double> Sparse_matrix;

  std::size_t number_of_vertices() const { return input_points.size(); }
  std::size_t number_of_faces() const { return faces.size(); }
  /// Per-vertex rows given in the order of `vertices(tm)`, returned in our index order.
  Eigen::MatrixXd rows_from_mesh_order(const Eigen::MatrixXd& rows) const
  {
    Eigen::MatrixXd out(rows.rows(), rows.cols());
    for(std::size_t i = 0; i < mesh_position.size(); ++i) out.row(Eigen::Index(i)) = rows.row(Eigen::Index(mesh_position[i]));
    return out;
  }
  /// The converse: rows in our index order, returned in the order of `vertices(tm)`.
  Eigen::MatrixXd rows_in_mesh_order(const Eigen::MatrixXd& rows) const
  {
    Eigen::MatrixXd out(rows.rows(), rows.cols());
    for(std::size_t i = 0; i < mesh_position.size(); ++i) out.row(Eigen::Index(mesh_position[i])) = rows.row(Eigen::Index(i));
    return out;
  }

  // ---- data, indexed by our contiguous indices ---------------------------------------
  std::vector<Index_lists::Index> mesh_position; // position of each vertex in vertices(tm)
  std::vector<Vec3> input_points;                // coordinates as given (the normalized ones are point(i))
  std::vector<std::array<Index_lists::Index, 3> > faces; // 32-bit: half the memory of size_t
  std::vector<double> face_area;                 // |T|
  // ∇φ of the vertices at corners 0 and 1 of each face; corner 2's is -(∇φ_0 + ∇φ_1), as the three sum
  // to 0 (`hat_gradient_of()`): a third less of the largest per-face array.
  std::vector<std::array<Vec3, 2> > hat_gradient;
  std::vector<char> face_is_degenerate;
  std::vector<double> ring_area;                 // A(v) = Σ_{T∋v} |T|, used by (3.5)
  std::vector<double> mixed_area;                // A_M(v), mixed Voronoi, used by (3.6)
  std::vector<char> vertex_is_border;
  Index_lists vertex_faces;                      // faces around each vertex, in increasing order
  Sparse_matrix stiffness; // K_ij = -w_ij, K_ii = Σ_j w_ij, w_ij = (cot α_ij + cot β_ij)/2
  Vec3 center = Vec3::Zero();
  double scale = 1.;       // normalized = scale * (input - center)
  double mean_edge_length = 0.; // in input units
  double bbox_diagonal = 0.;    // in input units

  /// The normalized coordinates of vertex `i`, computed when asked: storing them would cost as much
  /// memory as the input coordinates, for a subtraction and a product.
  Vec3 point(std::size_t i) const { return scale * (input_points[i] - center); }

  // ---- per-face quantities computed when asked (they are read rarely, and storing them
  // would cost more memory than the rest of the geometry); 0 on degenerate faces -----------
  /// The unit normal of face `f`.
  Vec3 face_normal(std::size_t f) const
  {
    if(face_is_degenerate[f]) return Vec3::Zero();
    const Vec3 n = face_cross(f);
    return n / std::sqrt(n.squaredNorm());
  }

  /// The cotangent of the angle at each corner of face `f`.
  std::array<double, 3> corner_cotangents(std::size_t f) const
  {
    std::array<double, 3> cot = {0., 0., 0.};
    if(face_is_degenerate[f]) return cot;
    const auto& t = faces[f];
    const Vec3 p[3] = {point(t[0]), point(t[1]), point(t[2])};
    const double nn = std::sqrt(face_cross(f).squaredNorm());
    for(int c = 0; c < 3; ++c) {
      const Vec3 a = p[(c + 1) % 3] - p[c], b = p[(c + 2) % 3] - p[c];
      cot[c] = a.dot(b) / nn;
    }
    return cot;
  }

  /// The interior angle at each corner of face `f`: defined even for needles, π/3 on a face whose
  /// vertices coincide.
  std::array<double, 3> corner_angles(std::size_t f) const
  {
    const auto& t = faces[f];
    const Vec3 p[3] = {point(t[0]), point(t[1]), point(t[2])};
    std::array<double, 3> angle;
    double longest2 = 0.;
    for(int c = 0; c < 3; ++c) {
      const Vec3 a = p[(c + 1) % 3] - p[c], b = p[(c + 2) % 3] - p[c];
      const double an = a.norm(), bn = b.norm();
      angle[c] = (an > 0 && bn > 0) ? std::acos((std::max)(-1., (std::min)(1., a.dot(b) / (an * bn)))) : 0.;
      longest2 = (std::max)(longest2, a.squaredNorm());
    }
    if(longest2 == 0.) angle = {CGAL_PI / 3, CGAL_PI / 3, CGAL_PI / 3};
    return angle;
  }

  /// The unit area-weighted normal of vertex `i` (0 where undefined), computed when asked: the
  /// solver does not read normals, and storing them would add to its peak memory.
  Vec3 vertex_normal(std::size_t i) const
  {
    Vec3 n = Vec3::Zero();
    for_each_corner_at(i, [&](std::size_t f, int) { n += face_area[f] * face_normal(f); });
    const double l = n.norm();
    return l > 0 ? Vec3(n / l) : Vec3::Zero();
  }

  /// `vertex_normal(i)` for every vertex.
  std::vector<Vec3> vertex_normals() const
  {
    std::vector<Vec3> n(number_of_vertices());
    parallel_for_each_index(std::ptrdiff_t(n.size()), [&](std::ptrdiff_t i) { n[std::size_t(i)] = vertex_normal(std::size_t(i)); });
    return n;
  }

  // ---- operators ---------------------------------------------------------------------
  /// ∇f on face `f` for a P1 function with vertex values `values`.
  template <class Values>
  Vec3 face_gradient(std::size_t f, const Values& values) const
  {
    const auto& t = faces[f];
    return (values[t[0]] - values[t[2]]) * hat_gradient[f][0] + (values[t[1]] - values[t[2]]) * hat_gradient[f][1];
  }

  /// ∇φ on face `f` of the vertex at its corner `c` (0, 1 or 2).
  Vec3 hat_gradient_of(std::size_t f, int c) const
  {
    return c < 2 ? hat_gradient[f][std::size_t(c)] : Vec3(-(hat_gradient[f][0] + hat_gradient[f][1]));
  }

  /// (3.5) at vertex `i`: area-weighted average of the face gradients around it. Recomputing the face
  /// gradients at each of their vertices is cheaper than storing them (a pass over memory).
  template <class Values>
  Vec3 vertex_gradient(std::size_t i, const Values& values) const
  {
    Vec3 sum = Vec3::Zero();
    for(std::size_t f : vertex_faces[i]) sum += face_area[f] * face_gradient(f, values);
    const double a = ring_area[i];
    return a > 0 ? Vec3(sum / a) : Vec3::Zero();
  }

  /// (3.5) at every vertex.
  template <class Values>
  std::vector<Vec3> vertex_gradients(const Values& values) const
  {
    std::vector<Vec3> g(number_of_vertices());
    parallel_for_each_index(std::ptrdiff_t(g.size()), [&](std::ptrdiff_t i) { g[std::size_t(i)] = vertex_gradient(std::size_t(i), values); });
    return g;
  }

  /// The corner of face `f` at vertex `i` (0, 1 or 2).
  int corner_of(std::size_t f, std::size_t i) const { return faces[f][0] == i ? 0 : (faces[f][1] == i ? 1 : 2); }

  /// (3.6): Δf(v_i) = 1/A_M Σ_j w_ij (f_j - f_i); 0 where A_M = 0.
  Eigen::VectorXd laplacian(const Eigen::VectorXd& values) const
  {
    Eigen::VectorXd l = -(stiffness * values);
    for(Eigen::Index i = 0; i < l.size(); ++i)
      l[i] = mixed_area[i] > 0 ? l[i] / mixed_area[i] : 0.;
    return l;
  }

  /// (.1): div(w)(v_i) = -1/A_M Σ_{T∋v_i} w|_T · ∇φ_iT |T| for a per-face vector field.
  Eigen::VectorXd divergence(const std::vector<Vec3>& face_field) const
  {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(number_of_vertices());
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int c = 0; c < 3; ++c)
        d[faces[f][c]] -= face_area[f] * face_field[f].dot(hat_gradient_of(f, c));
    for(Eigen::Index i = 0; i < d.size(); ++i)
      d[i] = mixed_area[i] > 0 ? d[i] / mixed_area[i] : 0.;
    return d;
  }

protected:
  Basic_surface_geometry() = default;

  // The faces (in our vertex indices, in the mesh's order), sorted by first vertex, keeping the mesh's
  // order among equals: a counting sort. `input_points` is set.
  void set_faces(const std::vector<std::array<Index_lists::Index, 3> >& in_mesh_order)
  {
    auto first_vertex = [](const std::array<Index_lists::Index, 3>& t) { return std::size_t((std::min)({t[0], t[1], t[2]})); };
    std::vector<std::size_t> next(number_of_vertices() + 1, 0);
    for(const auto& t : in_mesh_order) ++next[first_vertex(t) + 1];
    for(std::size_t i = 0; i < number_of_vertices(); ++i) next[i + 1] += next[i];
    assign_in_huge_pages(faces, in_mesh_order.size());
    for(const auto& t : in_mesh_order) faces[next[first_vertex(t)]++] = t;
  }

  // Everything else, from `input_points`, `vertex_is_border` and `faces` (`unit_edge_length` as in
  // `Discrete_geometry`).
  void compute(double unit_edge_length)
  {
    normalize(unit_edge_length);
    compute_faces();
    compute_vertex_faces();
    std::vector<std::array<double, 3> > cot; // needed twice while building
    assign_in_huge_pages(cot, faces.size());
    parallel_for_each_index(std::ptrdiff_t(faces.size()), [&](std::ptrdiff_t f) { cot[std::size_t(f)] = corner_cotangents(std::size_t(f)); });
    compute_vertices(cot);
    assemble_stiffness(cot);
  }

  // The positions in `points` sorted along a Hilbert curve (CGAL's median policy: deterministic; its
  // parallel version splits the same way, hence the same order, in half the time on 2 cores).
  static std::vector<std::size_t> hilbert_order(const std::vector<Vec3>& points)
  {
    typedef CGAL::Simple_cartesian<double> Sort_kernel;
    std::vector<Sort_kernel::Point_3> p;
    reserve_in_huge_pages(p, points.size());
    for(const Vec3& q : points) p.emplace_back(q.x(), q.y(), q.z());
    std::vector<std::size_t> order;
    reserve_in_huge_pages(order, points.size());
    for(std::size_t i = 0; i < points.size(); ++i) order.push_back(i);
    typedef CGAL::Spatial_sort_traits_adapter_3<Sort_kernel, typename CGAL::Pointer_property_map<Sort_kernel::Point_3>::type> Traits;
    CGAL::hilbert_sort<CGAL::Parallel_if_available_tag>(order.begin(), order.end(), Traits(CGAL::make_property_map(p)));
    return order;
  }

private:
  // The box is that of the vertices used by faces, so that isolated vertices change nothing.
  // Halving before adding keeps any finite coordinates from overflowing.
  void normalize(double unit_edge_length)
  {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    auto extend = [&](const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); };
    if(faces.empty()) for(const Vec3& p : input_points) extend(p);
    for(const auto& t : faces) for(std::size_t i : t) extend(input_points[i]);
    if(!input_points.empty()) { center = 0.5 * lo + 0.5 * hi; bbox_diagonal = 2 * (0.5 * hi - 0.5 * lo).stableNorm(); }
    double sum = 0.;
    std::size_t count = 0;
    for(const auto& t : faces)
      for(int c = 0; c < 3; ++c) { sum += (input_points[t[c]] - input_points[t[(c + 1) % 3]]).stableNorm(); ++count; }
    mean_edge_length = count > 0 ? sum / count : 0.;
    if(!std::isfinite(bbox_diagonal) || !std::isfinite(mean_edge_length))
      throw std::invalid_argument("CGAL::Feature_lines: the mesh's coordinates are too large: its bounding box "
                                  "or edge lengths overflow double precision");
    scale = (unit_edge_length > 0 && mean_edge_length > 0) ? unit_edge_length / mean_edge_length : 1.;
    if(!std::isfinite(scale) || scale <= 0) scale = 1.;
  }

  // (p1 - p0) x (p2 - p0) on face f: |n| = 2|T|.
  Vec3 face_cross(std::size_t f) const
  {
    const auto& t = faces[f];
    return (point(t[1]) - point(t[0])).cross(point(t[2]) - point(t[0]));
  }

  void compute_faces()
  {
    const std::size_t nf = faces.size();
    assign_in_huge_pages(face_area, nf, 0.);
    assign_in_huge_pages(hat_gradient, nf, {Vec3::Zero(), Vec3::Zero()});
    assign_in_huge_pages(face_is_degenerate, nf, char(0));
    parallel_for_each_index(std::ptrdiff_t(nf), [&](std::ptrdiff_t fi) {
      const std::size_t f = std::size_t(fi);
      const auto& t = faces[f];
      const Vec3 p[3] = {point(t[0]), point(t[1]), point(t[2])};
      const Vec3 n = face_cross(f);
      double longest2 = 0.;
      for(int c = 0; c < 3; ++c) longest2 = (std::max)(longest2, (p[(c + 1) % 3] - p[c]).squaredNorm());
      const double n2 = n.squaredNorm();
      // A triangle whose area is negligible against its longest edge has no usable
      // gradient or cotangent: it gets zero area, zero gradients and zero weights.
      if(!(n2 > 1e-24 * longest2 * longest2) || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        face_is_degenerate[f] = 1;
        return;
      }
      face_area[f] = 0.5 * std::sqrt(n2);
      for(int c = 0; c < 2; ++c) {
        const Vec3 e = p[(c + 2) % 3] - p[(c + 1) % 3];
        hat_gradient[f][c] = n.cross(e) / n2; // ⊥ to the opposite edge, towards the corner, |e|/(2|T|)
      }
    });
  }

  // The faces around each vertex, counted then filled in face order.
  void compute_vertex_faces()
  {
    const std::size_t nv = number_of_vertices();
    assign_in_huge_pages(vertex_faces.start, nv + 1, Index_lists::Index(0));
    for(const auto& t : faces)
      for(std::size_t i : t) ++vertex_faces.start[i + 1];
    for(std::size_t i = 0; i < nv; ++i) vertex_faces.start[i + 1] += vertex_faces.start[i];
    assign_in_huge_pages(vertex_faces.index, 3 * faces.size());
    std::vector<Index_lists::Index> next(vertex_faces.start.begin(), vertex_faces.start.end() - 1);
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(std::size_t i : faces[f]) vertex_faces.index[next[i]++] = Index_lists::Index(f);
  }

  // Calls f(i, f, c) for every corner c of every face f at vertex i, in face then corner order
  // (the order of a loop over the faces): per-vertex sums are then gathers that run in parallel.
  template <class F>
  void for_each_corner_at(std::size_t i, const F& f) const
  {
    const Index_lists::Range around = vertex_faces[i];
    for(std::size_t k = 0; k < around.size(); ++k) {
      if(k > 0 && around[k] == around[k - 1]) continue; // a face with i twice is listed twice
      for(int c = 0; c < 3; ++c)
        if(faces[around[k]][c] == i) f(std::size_t(around[k]), c);
    }
  }

  void compute_vertices(const std::vector<std::array<double, 3> >& cot)
  {
    const std::size_t nv = number_of_vertices();
    assign_in_huge_pages(ring_area, nv, 0.);
    assign_in_huge_pages(mixed_area, nv, 0.);
    parallel_for_each_index(std::ptrdiff_t(nv), [&](std::ptrdiff_t vi) {
      const std::size_t i = std::size_t(vi);
      for_each_corner_at(i, [&](std::size_t f, int c) {
        ring_area[i] += face_area[f];
        mixed_area[i] += mixed_corner_area(f, c, cot[f]);
      });
    });
  }

  // Meyer et al.'s mixed area of corner c: Voronoi part if the triangle is not obtuse,
  // else |T|/2 at the obtuse corner and |T|/4 at the others.
  double mixed_corner_area(std::size_t f, int c, const std::array<double, 3>& cot) const
  {
    if(face_is_degenerate[f]) return 0.;
    const int j = (c + 1) % 3, k = (c + 2) % 3;
    if(cot[c] < 0) return 0.5 * face_area[f];
    if(cot[j] < 0 || cot[k] < 0) return 0.25 * face_area[f];
    const auto& t = faces[f];
    const double e_ck = (point(t[k]) - point(t[c])).squaredNorm(); // opposite corner j
    const double e_cj = (point(t[j]) - point(t[c])).squaredNorm(); // opposite corner k
    return (e_ck * cot[j] + e_cj * cot[k]) / 8.;
  }

  // The pattern is built directly (column i: i and the vertices of the faces around i, sorted),
  // not from a list of triplets, which took three times the matrix's memory. Each entry sums its
  // terms in face order starting from -0 (from 0 on the diagonal): the values of
  // `setFromTriplets()` on the list (i, i, 0) for every i, then (i, j, -w), (j, i, -w), (i, i, w),
  // (j, j, w) for every edge (i, j) of every face, bit for bit.
  void assemble_stiffness(const std::vector<std::array<double, 3> >& cot)
  {
    const std::size_t nv = number_of_vertices();
    stiffness.resize(Eigen::Index(nv), Eigen::Index(nv));
    int* outer = stiffness.outerIndexPtr();
    // The columns of each block of vertices, one after another, then copied in place.
    std::vector<std::vector<int> > block_columns(static_cast<std::size_t>(number_of_blocks(std::ptrdiff_t(nv))));
    for_each_block(std::ptrdiff_t(nv), [&](std::ptrdiff_t block, std::ptrdiff_t begin, std::ptrdiff_t end) {
      std::vector<int>& columns = block_columns[std::size_t(block)];
      for(std::ptrdiff_t i = begin; i < end; ++i) {
        const std::size_t first = columns.size();
        columns.push_back(int(i));
        for(std::size_t f : vertex_faces[std::size_t(i)])
          for(std::size_t v : faces[f]) columns.push_back(int(v));
        std::sort(columns.begin() + first, columns.end());
        columns.erase(std::unique(columns.begin() + first, columns.end()), columns.end());
        outer[i + 1] = int(columns.size() - first);
      }
    });
    for(std::size_t i = 0; i < nv; ++i) outer[i + 1] += outer[i];
    stiffness.resizeNonZeros(outer[nv]);
    int* inner = stiffness.innerIndexPtr();
    double* value = stiffness.valuePtr();
    advise_huge_pages(inner, std::size_t(outer[nv]) * sizeof(int));
    advise_huge_pages(value, std::size_t(outer[nv]) * sizeof(double));
    for_each_block(std::ptrdiff_t(nv), [&](std::ptrdiff_t block, std::ptrdiff_t begin, std::ptrdiff_t) {
      std::vector<int>& columns = block_columns[std::size_t(block)];
      std::copy(columns.begin(), columns.end(), inner + outer[begin]);
      std::vector<int>().swap(columns); // freed as soon as copied
    });
    for_each_block(std::ptrdiff_t(nv), [&](std::ptrdiff_t, std::ptrdiff_t begin, std::ptrdiff_t end) {
      for(std::ptrdiff_t j = begin; j < end; ++j) {
        for(int k = outer[j]; k < outer[j + 1]; ++k) value[k] = inner[k] == int(j) ? 0. : -0.;
        // The terms of column j in the list's order: the faces around j, their corners c, each
        // weighing the opposite edge (a, b); entry (t[c], j) is at value[at[c]].
        const Index_lists::Range around = vertex_faces[std::size_t(j)];
        for(std::size_t k = 0; k < around.size(); ++k) {
          if(k > 0 && around[k] == around[k - 1]) continue;
          const auto& t = faces[around[k]];
          int at[3];
          for(int c = 0; c < 3; ++c)
            at[c] = int(sorted_lower_bound(inner + outer[j], inner + outer[j + 1], int(t[c])) - inner);
          for(int c = 0; c < 3; ++c) {
            const int a = (c + 1) % 3, b = (c + 2) % 3;
            const double w = 0.5 * cot[around[k]][c];
            if(t[b] == std::size_t(j)) value[at[a]] += -w;
            if(t[a] == std::size_t(j)) value[at[b]] += -w;
            if(t[a] == std::size_t(j)) value[at[a]] += w;
            if(t[b] == std::size_t(j)) value[at[b]] += w;
          }
        }
      }
    });
  }
};

typedef Basic_surface_geometry<> Surface_geometry;

// The vertices of the faces around a mesh vertex, itself included, ascending: the pattern of its
// column of the stiffness matrix, read in place.
struct Stiffness_column
{
  const int *first, *last;
  const int* begin() const { return first; }
  const int* end() const { return last; }
};

template <class Geometry>
Stiffness_column stiffness_column(const Geometry& g, std::size_t i)
{
  CGAL_precondition(std::size_t(g.stiffness.cols()) == g.number_of_vertices());
  const int* inner = g.stiffness.innerIndexPtr();
  return {inner + g.stiffness.outerIndexPtr()[i], inner + g.stiffness.outerIndexPtr()[i + 1]};
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_SURFACE_GEOMETRY_H
