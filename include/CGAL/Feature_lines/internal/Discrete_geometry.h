// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The discrete differential geometry of §3.3, computed once per mesh and shared by every
// later stage: face areas |T|, face normals, hat-function gradients ∇φ, cotangent weights,
// vertex areas A (1-ring sum) and A_M (mixed Voronoi), vertex normals, and the operators
// (3.5) gradient, (3.6) Laplace–Beltrami, (.1) divergence, (3.7) mean curvature.

#ifndef CGAL_FEATURE_LINES_INTERNAL_DISCRETE_GEOMETRY_H
#define CGAL_FEATURE_LINES_INTERNAL_DISCRETE_GEOMETRY_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Feature_lines/internal/parallel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

using Vec3 = Eigen::Vector3d;

/// Throws `std::invalid_argument` unless `tm` is a triangle mesh with finite coordinates.
template <class TriangleMesh>
void check_triangle_mesh(const TriangleMesh& tm, const char* function)
{
  if(!CGAL::is_triangle_mesh(tm))
    throw std::invalid_argument(std::string("CGAL::Feature_lines::") + function +
                                ": the mesh has non-triangle faces (CGAL::is_triangle_mesh() is false);"
                                " triangulate it first, e.g. with PMP::triangulate_faces()");
}

// Unqualified calls, resolved by ADL when instantiated (the class below has a member `faces`).
template <class TriangleMesh>
auto face_range(const TriangleMesh& tm) { return faces(tm); }
template <class TriangleMesh>
auto vertex_range(const TriangleMesh& tm) { return vertices(tm); }

/// Geometry of one triangle mesh with contiguous vertex and face indices (0..n-1), safe
/// for meshes with removed elements. Coordinates are stored in double precision and can
/// be normalized (`p' = scale * (p - center)`) so that results do not depend on units.
/// Vertices are numbered along a Hilbert curve and faces by their first vertex: neighbours get
/// near indices, which keeps the sparse products of the solvers in cache on large meshes
/// (a third less time per iteration at 600K vertices; see benchmark/README.md).
template <class TriangleMesh>
class Discrete_geometry
{
public:
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef typename boost::property_map<TriangleMesh,
            CGAL::dynamic_vertex_property_t<std::size_t> >::const_type Vertex_index_map;
  typedef Eigen::SparseMatrix<double> Sparse_matrix;

  /// `unit_edge_length > 0` scales the mesh so that its mean edge length becomes that value;
  /// 0 keeps the input coordinates.
  template <class VertexPointMap>
  Discrete_geometry(const TriangleMesh& tm, VertexPointMap vpm, double unit_edge_length = 0.)
    : vertex_index(get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm))
  {
    check_triangle_mesh(tm, "Discrete_geometry");
    read_mesh(tm, vpm);
    normalize(unit_edge_length);
    compute_faces();
    compute_vertices(tm);
    assemble_stiffness();
  }

  std::size_t number_of_vertices() const { return vertex_handles.size(); }
  std::size_t number_of_faces() const { return faces.size(); }
  std::size_t index(vertex_descriptor v) const { return get(vertex_index, v); }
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
  std::vector<vertex_descriptor> vertex_handles;
  Vertex_index_map vertex_index;
  std::vector<std::size_t> mesh_position;        // position of each vertex in vertices(tm)
  std::vector<Vec3> points;                      // normalized coordinates
  std::vector<Vec3> input_points;                // coordinates as given
  std::vector<std::array<std::size_t, 3> > faces;
  std::vector<double> face_area;                 // |T|
  std::vector<Vec3> face_normal;                 // unit, 0 on degenerate faces
  std::vector<std::array<Vec3, 3> > hat_gradient; // ∇φ of each corner's vertex on the face
  std::vector<std::array<double, 3> > corner_cot;  // cot of the angle at each corner
  std::vector<std::array<double, 3> > corner_angle;
  std::vector<char> face_is_degenerate;
  std::vector<double> ring_area;                 // A(v) = Σ_{T∋v} |T|, used by (3.5)
  std::vector<double> mixed_area;                // A_M(v), mixed Voronoi, used by (3.6)
  std::vector<Vec3> vertex_normal;               // area-weighted, unit (0 if undefined)
  std::vector<char> vertex_is_border;
  std::vector<std::vector<std::size_t> > vertex_faces; // faces around each vertex
  Sparse_matrix stiffness; // K_ij = -w_ij, K_ii = Σ_j w_ij, w_ij = (cot α_ij + cot β_ij)/2
  Vec3 center = Vec3::Zero();
  double scale = 1.;       // normalized = scale * (input - center)
  double mean_edge_length = 0.; // in input units
  double bbox_diagonal = 0.;    // in input units

  // ---- operators ---------------------------------------------------------------------
  /// ∇f on face `f` for a P1 function with vertex values `values`.
  template <class Values>
  Vec3 face_gradient(std::size_t f, const Values& values) const
  {
    const auto& t = faces[f];
    return values[t[0]] * hat_gradient[f][0] + values[t[1]] * hat_gradient[f][1] +
           values[t[2]] * hat_gradient[f][2];
  }

  /// (3.5): area-weighted average of the face gradients around each vertex.
  template <class Values>
  std::vector<Vec3> vertex_gradients(const Values& values) const
  {
    std::vector<Vec3> weighted(faces.size()); // |T| ∇f|_T
    parallel_for_each_index(std::ptrdiff_t(faces.size()), [&](std::ptrdiff_t f) {
      weighted[std::size_t(f)] = face_area[std::size_t(f)] * face_gradient(std::size_t(f), values);
    });
    std::vector<Vec3> g(number_of_vertices());
    parallel_for_each_index(std::ptrdiff_t(g.size()), [&](std::ptrdiff_t i) { // a gather: each vertex writes its own
      Vec3 sum = Vec3::Zero();
      for(std::size_t f : vertex_faces[std::size_t(i)]) sum += weighted[f];
      const double a = ring_area[std::size_t(i)];
      g[std::size_t(i)] = a > 0 ? Vec3(sum / a) : Vec3::Zero();
    });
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
        d[faces[f][c]] -= face_area[f] * face_field[f].dot(hat_gradient[f][c]);
    for(Eigen::Index i = 0; i < d.size(); ++i)
      d[i] = mixed_area[i] > 0 ? d[i] / mixed_area[i] : 0.;
    return d;
  }

  /// (3.7): κ_H(v_i) = 1/A_M Σ_j (cot α_ij + cot β_ij)/4 (v_i - v_j)·n_i, in normalized units
  /// (multiply by `scale` for input units). Positive on convex parts of a mesh with outward
  /// normals; 0 where A_M = 0.
  std::vector<double> mean_curvature() const
  {
    std::vector<double> h(number_of_vertices(), 0.);
    for(int axis = 0; axis < 3; ++axis) {
      Eigen::VectorXd x(number_of_vertices());
      for(std::size_t i = 0; i < x.size(); ++i) x[i] = points[i][axis];
      const Eigen::VectorXd kx = stiffness * x; // Σ_j w_ij (x_i - x_j)
      for(std::size_t i = 0; i < h.size(); ++i) h[i] += 0.5 * kx[i] * vertex_normal[i][axis];
    }
    for(std::size_t i = 0; i < h.size(); ++i) h[i] = mixed_area[i] > 0 ? h[i] / mixed_area[i] : 0.;
    return h;
  }

  /// Angle defect (2π - Σθ inside, π - Σθ on the border) divided by A_M; 0 where A_M = 0.
  std::vector<double> gaussian_curvature() const
  {
    std::vector<double> k(angle_defect());
    for(std::size_t i = 0; i < k.size(); ++i) k[i] = mixed_area[i] > 0 ? k[i] / mixed_area[i] : 0.;
    return k;
  }

  std::vector<double> angle_defect() const
  {
    std::vector<double> d(number_of_vertices());
    for(std::size_t i = 0; i < d.size(); ++i) d[i] = vertex_is_border[i] ? CGAL_PI : 2 * CGAL_PI;
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int c = 0; c < 3; ++c) d[faces[f][c]] -= corner_angle[f][c];
    return d;
  }

private:
  template <class VertexPointMap>
  void read_mesh(const TriangleMesh& tm, VertexPointMap vpm)
  {
    std::vector<vertex_descriptor> handles;
    std::vector<Vec3> points_in_mesh_order;
    handles.reserve(vertex_range(tm).size());
    points_in_mesh_order.reserve(handles.capacity());
    for(vertex_descriptor v : vertex_range(tm)) {
      const auto& p = get(vpm, v);
      const Vec3 q(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      if(!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
        throw std::invalid_argument("CGAL::Feature_lines: the mesh has a vertex with a NaN or infinite coordinate");
      handles.push_back(v);
      points_in_mesh_order.push_back(q);
    }
    mesh_position = hilbert_order(points_in_mesh_order);
    vertex_handles.reserve(handles.size());
    input_points.reserve(handles.size());
    for(std::size_t k : mesh_position) {
      put(vertex_index, handles[k], vertex_handles.size());
      vertex_handles.push_back(handles[k]);
      input_points.push_back(points_in_mesh_order[k]);
    }
    faces.reserve(face_range(tm).size());
    for(face_descriptor f : face_range(tm)) {
      std::array<std::size_t, 3> t;
      int c = 0;
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm)) t[c++] = get(vertex_index, v);
      faces.push_back(t);
    }
    auto first_vertex = [](const std::array<std::size_t, 3>& t) { return (std::min)({t[0], t[1], t[2]}); };
    std::stable_sort(faces.begin(), faces.end(),
                     [&](const auto& a, const auto& b) { return first_vertex(a) < first_vertex(b); });
  }

  // The positions in `points` sorted along a Hilbert curve (CGAL's median policy: deterministic).
  static std::vector<std::size_t> hilbert_order(const std::vector<Vec3>& points)
  {
    typedef CGAL::Simple_cartesian<double> Sort_kernel;
    std::vector<Sort_kernel::Point_3> p;
    p.reserve(points.size());
    for(const Vec3& q : points) p.emplace_back(q.x(), q.y(), q.z());
    std::vector<std::size_t> order(points.size());
    for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    typedef CGAL::Spatial_sort_traits_adapter_3<Sort_kernel, typename CGAL::Pointer_property_map<Sort_kernel::Point_3>::type> Traits;
    CGAL::hilbert_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(p)));
    return order;
  }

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
    points.resize(input_points.size());
    for(std::size_t i = 0; i < points.size(); ++i) points[i] = scale * (input_points[i] - center);
  }

  void compute_faces()
  {
    const std::size_t nf = faces.size();
    face_area.assign(nf, 0.);
    face_normal.assign(nf, Vec3::Zero());
    hat_gradient.assign(nf, {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
    corner_cot.assign(nf, {0., 0., 0.});
    corner_angle.assign(nf, {0., 0., 0.});
    face_is_degenerate.assign(nf, 0);
    for(std::size_t f = 0; f < nf; ++f) {
      const auto& t = faces[f];
      const Vec3 p[3] = {points[t[0]], points[t[1]], points[t[2]]};
      const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]); // |n| = 2|T|
      double longest2 = 0.;
      for(int c = 0; c < 3; ++c) longest2 = (std::max)(longest2, (p[(c + 1) % 3] - p[c]).squaredNorm());
      const double n2 = n.squaredNorm();
      for(int c = 0; c < 3; ++c) { // interior angles are defined even for needles
        const Vec3 a = p[(c + 1) % 3] - p[c], b = p[(c + 2) % 3] - p[c];
        const double an = a.norm(), bn = b.norm();
        corner_angle[f][c] = (an > 0 && bn > 0) ? std::acos((std::max)(-1., (std::min)(1., a.dot(b) / (an * bn)))) : 0.;
      }
      // A triangle whose area is negligible against its longest edge has no usable
      // gradient or cotangent: it gets zero area, zero gradients and zero weights.
      if(!(n2 > 1e-24 * longest2 * longest2) || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        face_is_degenerate[f] = 1;
        if(longest2 == 0.) corner_angle[f] = {CGAL_PI / 3, CGAL_PI / 3, CGAL_PI / 3};
        continue;
      }
      const double nn = std::sqrt(n2);
      face_area[f] = 0.5 * nn;
      face_normal[f] = n / nn;
      for(int c = 0; c < 3; ++c) {
        const Vec3 e = p[(c + 2) % 3] - p[(c + 1) % 3];
        hat_gradient[f][c] = n.cross(e) / n2; // ⊥ to the opposite edge, towards the corner, |e|/(2|T|)
        const Vec3 a = p[(c + 1) % 3] - p[c], b = p[(c + 2) % 3] - p[c];
        corner_cot[f][c] = a.dot(b) / nn;
      }
    }
  }

  void compute_vertices(const TriangleMesh& tm)
  {
    const std::size_t nv = number_of_vertices();
    ring_area.assign(nv, 0.);
    mixed_area.assign(nv, 0.);
    vertex_normal.assign(nv, Vec3::Zero());
    vertex_faces.assign(nv, {});
    vertex_is_border.assign(nv, 0);
    for(std::size_t f = 0; f < faces.size(); ++f) {
      const auto& t = faces[f];
      for(int c = 0; c < 3; ++c) {
        vertex_faces[t[c]].push_back(f);
        ring_area[t[c]] += face_area[f];
        vertex_normal[t[c]] += face_area[f] * face_normal[f];
        mixed_area[t[c]] += mixed_corner_area(f, c);
      }
    }
    for(std::size_t i = 0; i < nv; ++i) {
      const double l = vertex_normal[i].norm();
      vertex_normal[i] = l > 0 ? Vec3(vertex_normal[i] / l) : Vec3::Zero();
      vertex_is_border[i] = CGAL::is_border(vertex_handles[i], tm) != boost::none;
    }
  }

  // Meyer et al.'s mixed area of corner c: Voronoi part if the triangle is not obtuse,
  // else |T|/2 at the obtuse corner and |T|/4 at the others.
  double mixed_corner_area(std::size_t f, int c) const
  {
    if(face_is_degenerate[f]) return 0.;
    const auto& cot = corner_cot[f];
    const int j = (c + 1) % 3, k = (c + 2) % 3;
    if(cot[c] < 0) return 0.5 * face_area[f];
    if(cot[j] < 0 || cot[k] < 0) return 0.25 * face_area[f];
    const auto& t = faces[f];
    const double e_ck = (points[t[k]] - points[t[c]]).squaredNorm(); // opposite corner j
    const double e_cj = (points[t[j]] - points[t[c]]).squaredNorm(); // opposite corner k
    return (e_ck * cot[j] + e_cj * cot[k]) / 8.;
  }

  void assemble_stiffness()
  {
    std::vector<Eigen::Triplet<double> > triplets;
    triplets.reserve(12 * faces.size() + number_of_vertices());
    for(std::size_t i = 0; i < number_of_vertices(); ++i) // every diagonal entry exists, even for isolated vertices
      triplets.emplace_back(int(i), int(i), 0.);
    for(std::size_t f = 0; f < faces.size(); ++f) {
      const auto& t = faces[f];
      for(int c = 0; c < 3; ++c) { // cot at corner c weighs the opposite edge (i, j)
        const std::size_t i = t[(c + 1) % 3], j = t[(c + 2) % 3];
        const double w = 0.5 * corner_cot[f][c];
        triplets.emplace_back(int(i), int(j), -w);
        triplets.emplace_back(int(j), int(i), -w);
        triplets.emplace_back(int(i), int(i), w);
        triplets.emplace_back(int(j), int(j), w);
      }
    }
    stiffness.resize(Eigen::Index(number_of_vertices()), Eigen::Index(number_of_vertices()));
    stiffness.setFromTriplets(triplets.begin(), triplets.end());
  }
};

/// The geometry of `tm` with the `vertex_point_map` of the named parameters `np`.
template <class TriangleMesh, class NP>
Discrete_geometry<TriangleMesh> geometry_from_parameters(const TriangleMesh& tm, const NP& np, double unit = 0.)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NP>::const_type VPM;
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                             get_const_property_map(CGAL::vertex_point, tm));
  return Discrete_geometry<TriangleMesh>(tm, vpm, unit);
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_DISCRETE_GEOMETRY_H
