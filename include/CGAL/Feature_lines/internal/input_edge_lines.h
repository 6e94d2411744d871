// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature lines of a refined coarse mesh as chains of the input's edges: an input edge is a feature
// where z, sampled at the refined vertices on it, stays low, and where the input bends there (its
// dihedral angle; under noise also its fold, which noise does not randomize as it does the angle).

#ifndef CGAL_FEATURE_LINES_INTERNAL_INPUT_EDGE_LINES_H
#define CGAL_FEATURE_LINES_INTERNAL_INPUT_EDGE_LINES_H

#include <CGAL/Feature_lines/internal/refinement.h>
#include <CGAL/Feature_lines/internal/valley_extraction.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

// For each refined vertex, the input edge (u < v) it lies inside of, (u, u) for an input vertex u, or
// (-1, -1) inside an input face.
inline std::vector<std::pair<long, long> > input_edge_support(const Refinement& r)
{
  const long none = -1;
  std::vector<std::pair<long, long> > s(r.input_vertices + r.parents.size(), {none, none});
  for(std::size_t i = 0; i < r.input_vertices; ++i) s[i] = {long(i), long(i)};
  auto is_vertex = [](const std::pair<long, long>& a) { return a.first >= 0 && a.first == a.second; };
  for(std::size_t k = 0; k < r.parents.size(); ++k) {
    const auto a = s[r.parents[k].first], b = s[r.parents[k].second];
    std::pair<long, long> m = {none, none};
    if(is_vertex(a) && is_vertex(b)) m = {std::min(a.first, b.first), std::max(a.first, b.first)};
    else if(is_vertex(a) && b.first >= 0 && (a.first == b.first || a.first == b.second)) m = b;
    else if(is_vertex(b) && a.first >= 0 && (b.first == a.first || b.first == a.second)) m = a;
    else if(a.first >= 0 && a == b) m = a;
    s[r.input_vertices + k] = m;
  }
  return s;
}

constexpr double clean_noise_floor_degrees = 8.; // median dihedral angle below which a mesh counts as clean
constexpr double default_sharp_edge_angle = 30.; // degrees
constexpr double edge_canyon_z = 0.5;
// Noisy input whose lines are input edges chosen by their fold: coarse (mean edge at least this share
// of the bbox diagonal) and with a noise floor of at least `flipped_noise_floor_degrees`, where noise
// flips the normals of the long thin triangles of CAD tessellations and the dihedral angle of an
// edge no longer tells a crease from noise; an edge is kept if its fold is at least
// `edge_fold_factor` times the median fold, or `crease_fold` mean edge lengths (a clean cube or
// tetrahedron, whose creases are most of its edges, has a noise floor of 70-90° and the median fold
// of its creases). Chosen on the quality benchmark (benchmark/README.md).
constexpr double coarse_mean_edge_fraction = 0.07;
// Clean input (looks_clean) and its crease angle (histogram_gap_angle); chosen on the quality benchmark.
constexpr double flat_edge_degrees = 1.;
constexpr double bent_edge_degrees = 5.;
constexpr double clean_flat_share = 0.15;
constexpr double polyhedral_bent_share = 0.05;
constexpr double gap_floor_degrees = 10.;
constexpr std::size_t min_gap_degrees = 5;
constexpr double flipped_noise_floor_degrees = 30.;
constexpr double edge_fold_factor = 1.5;
constexpr double crease_fold = 0.6;
// The fold test is for thin triangles: where the first quartile of face_quality is at least this, the
// triangles are well shaped, noise turns their normals by about σ over their heights, and the angle
// test (with the canyon) is enough. Chosen on the quality benchmark.
constexpr double thin_face_quality = 0.5;

/// The fold of interior edge (i, j) of two faces: the larger of the distances of each face's far
/// corner from the other face's plane, in input units; max(h1, h2) sin θ for faces of heights h1, h2
/// meeting at the angle θ. Vertex noise of deviation σ turns the normal of a triangle of height h by
/// about σ/h: between the thin triangles of a CAD tessellation it makes dihedral angles of tens of
/// degrees, but a fold no larger than their heights.
template <class Geometry>
double edge_fold(const Geometry& g, std::size_t i, std::size_t j, const std::size_t (&face)[2])
{
  auto far_corner = [&](std::size_t f) {
    const auto& c = g.faces[f];
    return c[0] != i && c[0] != j ? c[0] : c[1] != i && c[1] != j ? c[1] : c[2];
  };
  double fold = 0.;
  for(int a = 0; a < 2; ++a) // a unit normal (or 0 for a degenerate face), so the distance is in input units
    fold = (std::max)(fold, std::abs(g.face_normal(face[a]).dot(g.input_points[far_corner(face[1 - a])] - g.input_points[i])));
  return fold;
}

/// The fold of edge (i, j); 0 on a border or non-manifold edge.
template <class Geometry>
double edge_fold(const Geometry& g, std::size_t i, std::size_t j)
{
  std::size_t face[2];
  return edge_faces(g, i, j, face) == 2 ? edge_fold(g, i, j, face) : 0.;
}

/// The median fold over the interior edges of g (0 if none): the scale of the noise where most edges
/// are flat.
template <class Geometry>
double median_edge_fold(const Geometry& g)
{
  std::vector<double> folds;
  std::size_t face[2];
  for(const auto& t : g.faces)
    for(int k = 0; k < 3; ++k) {
      const std::size_t i = t[k], j = t[(k + 1) % 3];
      if(i < j && edge_faces(g, i, j, face) == 2) folds.push_back(edge_fold(g, i, j, face));
    }
  if(folds.empty()) return 0.;
  std::nth_element(folds.begin(), folds.begin() + std::ptrdiff_t(folds.size() / 2), folds.end());
  return folds[folds.size() / 2];
}

/// The dihedral angles of the interior edges of g, in degrees.
template <class Geometry>
std::vector<double> interior_edge_angles_degrees(const Geometry& g)
{
  std::vector<double> angles;
  std::size_t face[2];
  for(const auto& t : g.faces)
    for(int k = 0; k < 3; ++k) {
      const std::size_t i = t[k], j = t[(k + 1) % 3];
      if(i < j && edge_faces(g, i, j, face) == 2) angles.push_back(edge_dihedral_angle(g, i, j) * 180. / CGAL_PI);
    }
  return angles;
}

/// Whether the dihedral angles of a mesh (degrees) look noise-free: their median below
/// `clean_noise_floor_degrees`, or many flat edges (vertex noise of 0.1 mean edge lengths leaves 0-5%
/// below `flat_edge_degrees`; the clean CAD meshes of the benchmark have 28-93%), or almost no edge
/// bent by a moderate angle, in [`bent_edge_degrees`, `flipped_noise_floor_degrees`) (a regular
/// polyhedron, all of whose edges are creases; noisy meshes have 11-70% there).
inline bool looks_clean(const std::vector<double>& angles, double median_degrees)
{
  if(median_degrees < clean_noise_floor_degrees || angles.empty()) return true;
  const auto flat = std::count_if(angles.begin(), angles.end(), [](double a) { return a < flat_edge_degrees; });
  const auto bent = std::count_if(angles.begin(), angles.end(),
                                  [](double a) { return a >= bent_edge_degrees && a < flipped_noise_floor_degrees; });
  const double n = double(angles.size());
  return double(flat) >= clean_flat_share * n || double(bent) < polyhedral_bent_share * n;
}

/// The crease angle of a clean mesh, in degrees: on a CAD tessellation the edges of flat and smoothly
/// curved parts and the creases make separate clusters of dihedral angles. Over 1° bins from
/// `gap_floor_degrees` up, a bin is occupied when it holds at least max(3, 0.5% of those angles); of
/// the stretches of unoccupied bins below an occupied one, the gap is the one with the most empty
/// bins, and the angle lies a tenth of the way up it (the few angles inside a gap are creases that fade
/// out). `fallback` where no stretch has `min_gap_degrees` empty bins.
inline double histogram_gap_angle(const std::vector<double>& angles, double fallback)
{
  std::vector<std::size_t> bin(std::size_t(180. - gap_floor_degrees) + 1, 0);
  std::size_t above = 0;
  for(double a : angles)
    if(a >= gap_floor_degrees) {
      ++bin[(std::min)(bin.size() - 1, std::size_t(a - gap_floor_degrees))];
      ++above;
    }
  const std::size_t occupied = (std::max)(std::size_t(3), std::size_t(std::ceil(0.005 * double(above))));
  double start = gap_floor_degrees, angle = fallback;
  std::size_t empty = 0, most_empty = 0;
  for(std::size_t b = 0; b < bin.size(); ++b) {
    if(bin[b] < occupied) {
      empty += bin[b] == 0;
      continue;
    }
    const double end = gap_floor_degrees + double(b);
    if(empty >= min_gap_degrees && empty > most_empty) {
      most_empty = empty;
      angle = start + 0.1 * (end - start);
    }
    start = end + 1.;
    empty = 0;
  }
  return angle;
}

/// The shape quality of face f of g: 4√3 area / (sum of squared edge lengths), 1 for an equilateral
/// triangle, 0 for a degenerate one.
template <class Geometry>
double face_quality(const Geometry& g, std::size_t f)
{
  const auto& t = g.faces[f];
  const Vec3 &a = g.input_points[t[0]], &b = g.input_points[t[1]], &c = g.input_points[t[2]];
  const double squares = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return squares > 0 ? 2. * std::sqrt(3.) * (b - a).cross(c - a).norm() / squares : 0.;
}

/// The first quartile of the face qualities of g (1 if it has no face): low on CAD tessellations made
/// of long thin triangles (0.06-0.32 on those of the benchmark), high on well-shaped meshes (0.65-1).
template <class Geometry>
double first_quartile_face_quality(const Geometry& g)
{
  std::vector<double> q(g.faces.size());
  for(std::size_t f = 0; f < q.size(); ++f) q[f] = face_quality(g, f);
  if(q.empty()) return 1.;
  std::nth_element(q.begin(), q.begin() + std::ptrdiff_t(q.size() / 4), q.end());
  return q[q.size() / 4];
}

/// The fold that input edges must reach on a noisy coarse mesh, in input units: 0 (no fold test) where
/// its triangles are well shaped.
template <class Geometry>
double noisy_min_fold(const Geometry& input)
{
  if(first_quartile_face_quality(input) >= thin_face_quality) return 0.;
  return (std::min)(edge_fold_factor * median_edge_fold(input), crease_fold * input.mean_edge_length);
}

/// On a coarse mesh the creases are input edges, which the lines on the refined mesh only run
/// beside: there, the lines are the chains of input edges of dihedral angle at least `min_angle`
/// (radians) and fold at least `min_fold` (input units), if `in_canyon` those that lie in the canyon of
/// z (its mean over the refined vertices inside the edge below `edge_canyon_z`), then pruned and split at
/// corners as valley lines are. Not filtered by T(C) (in refined edge lengths): each edge has passed its
/// tests, and T(C) dropped the short input edges of CAD tessellations, near creases and corners (on the
/// quality benchmark every row of these lines was as good or better without it). `z` is on `fine`, the
/// geometry of `r.mesh`.
template <class InputGeometry, class Geometry>
std::vector<std::vector<Vec3> > input_edge_lines(const InputGeometry& input, const Geometry& fine, const Refinement& r,
                                                 const std::vector<double>& z, const Valley_options& o, double min_angle,
                                                 double min_fold, bool in_canyon)
{
  const std::vector<std::pair<long, long> > support = input_edge_support(r);
  std::map<std::pair<long, long>, std::pair<double, int> > edge_z; // sum and number of the z inside each edge
  std::vector<double> vertex_z(r.input_vertices, 1.);
  std::size_t k = 0;
  for(auto v : vertices(r.mesh)) {
    const double zk = z[fine.index(v)];
    const auto& s = support[k++];
    if(s.first < 0) continue;
    if(s.first == s.second) vertex_z[std::size_t(s.first)] = zk;
    else {
      auto& e = edge_z[s];
      e.first += zk;
      ++e.second;
    }
  }
  Valley_graph vg;
  auto node = [&](long i) {
    const std::size_t u = std::size_t(i);
    return vg.node({0, u, u}, {input.input_points[u], vertex_z[u], {u, u, u}, 1, Vec3::Zero()});
  };
  for(const auto& e : edge_z)
    if((!in_canyon || e.second.first / e.second.second < edge_canyon_z) &&
       edge_dihedral_angle(input, std::size_t(e.first.first), std::size_t(e.first.second)) >= min_angle &&
       (min_fold <= 0 || edge_fold(input, std::size_t(e.first.first), std::size_t(e.first.second)) >= min_fold))
      vg.add_segment(node(e.first.first), node(e.first.second));
  const double h = fine.mean_edge_length;
  prune_spurs(vg, o.spur_length, h);
  return filtered_polylines(vg, 0., h, [](const std::vector<std::size_t>&) { return true; }); // no T(C): see above
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
