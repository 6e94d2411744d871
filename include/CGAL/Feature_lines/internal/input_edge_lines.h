// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature lines of a refined coarse mesh as chains of the input's edges (regimes CLEAN_COARSE and
// NOISY_COARSE*, Input_analysis.h): an input edge is a feature where the input bends there (its
// dihedral angle; under noise also its fold, which noise does not randomize as it does the angle)
// and, under noise, where z sampled at the refined vertices on it stays low.

#ifndef CGAL_FEATURE_LINES_INTERNAL_INPUT_EDGE_LINES_H
#define CGAL_FEATURE_LINES_INTERNAL_INPUT_EDGE_LINES_H

#include <CGAL/Feature_lines/internal/Input_analysis.h>
#include <CGAL/Feature_lines/internal/Refined_surface.h>
#include <CGAL/Feature_lines/internal/valley_extraction.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

/// The input edges (u < v) that lines may take, with the mean z inside each and z at the input vertices
/// (1 where z is not read), and the mean edge length `h` of the surface z is computed on.
struct Input_edge_samples
{
  std::map<Refined_surface::Support, double> edge_z;
  std::vector<double> vertex_z;
  double h = 0.;
};

/// Every edge of the input of geometry `input`, refined `levels` times (midpoint subdivision halves
/// every edge), without z: the samples of input that needs no canyon.
template <class InputGeometry>
Input_edge_samples input_edges_without_canyon(const InputGeometry& input, int levels)
{
  Input_edge_samples s;
  for(const auto& t : input.faces)
    for(int k = 0; k < 3; ++k) {
      const long i = long(t[k]), j = long(t[(k + 1) % 3]);
      s.edge_z.emplace(Refined_surface::Support((std::min)(i, j), (std::max)(i, j)), 1.);
    }
  s.vertex_z.assign(input.number_of_vertices(), 1.);
  s.h = std::ldexp(input.mean_edge_length, -levels);
  return s;
}

/// The input edges of the refined surface `fine` with z (on its geometry) sampled inside them.
inline Input_edge_samples input_edges_in_canyon(const Refined_surface& fine, const std::vector<double>& z)
{
  Input_edge_samples s;
  const Eigen::MatrixXd at_input = fine.to_input(Eigen::Map<const Eigen::VectorXd>(z.data(), Eigen::Index(z.size())));
  s.vertex_z.assign(at_input.data(), at_input.data() + at_input.size());
  s.edge_z = fine.mean_inside_input_edges(z);
  s.h = fine.geometry().mean_edge_length;
  return s;
}

/// Whether edge (i, j) of `input`, of dihedral angle `angle` (radians), bends alone: no edge beside it,
/// one of a face around i or j that touches neither and runs within `th.beside_direction_degrees` of
/// it, bends by an angle within a factor `th.similar_bend_ratio` of `angle`, as the parallel edges of a
/// tessellated fillet or cylinder do, or by more while being no crease itself (below `crease_angle`), as
/// the strips of a fillet tessellated unevenly do. A crease between flat or gently curved faces bends
/// alone, and so does one beside another crease (a narrow chamfer).
template <class InputGeometry>
bool bends_alone(const InputGeometry& input, std::size_t i, std::size_t j, double angle, double crease_angle,
                 const Regime_thresholds& th)
{
  const Vec3 direction = (input.input_points[j] - input.input_points[i]).normalized();
  const double beside_cosine = std::cos(th.beside_direction_degrees * CGAL_PI / 180.);
  for(std::size_t v : {i, j})
    for(std::size_t f : input.vertex_faces[v]) {
      const auto& t = input.faces[f];
      for(int k = 0; k < 3; ++k) {
        const std::size_t p = t[k], q = t[(k + 1) % 3];
        if(p == i || p == j || q == i || q == j) continue;
        const Vec3 e = input.input_points[q] - input.input_points[p];
        if(std::abs(e.dot(direction)) < beside_cosine * e.norm()) continue;
        const double beside = edge_dihedral_angle(input, p, q);
        if(beside * th.similar_bend_ratio >= angle && (beside <= th.similar_bend_ratio * angle || beside < crease_angle))
          return false;
      }
    }
  return true;
}

/// The chains of the input edges of `samples` with a dihedral angle of at least `a.crease_angle_radians`,
/// or at least `a.lone_crease_radians` where they bend alone,
/// and a fold of at least `a.min_fold`, and, where the regime reads the canyon, a mean z inside below
/// `th.edge_canyon_z`; pruned and split at corners as valley lines are. T(C), in refined edge lengths,
/// does not filter them: each edge has passed its tests, and T(C) drops the short input edges of CAD
/// tessellations, near creases and corners.
template <class InputGeometry>
std::vector<std::vector<Vec3> > input_edge_lines(const InputGeometry& input, const Input_edge_samples& samples,
                                                 const Input_analysis& a, const Valley_options& o,
                                                 const Regime_thresholds& th = Regime_thresholds())
{
  const bool in_canyon = a.reads_canyon();
  Valley_graph vg;
  auto node = [&](long i) {
    const std::size_t u = std::size_t(i);
    return vg.node({0, u, u}, {input.input_points[u], samples.vertex_z[u], {u, u, u}, 1, Vec3::Zero()});
  };
  for(const auto& e : samples.edge_z) {
    if(in_canyon && !(e.second < th.edge_canyon_z)) continue; // the cheapest test first
    const std::size_t i = std::size_t(e.first.first), j = std::size_t(e.first.second);
    const double angle = edge_dihedral_angle(input, i, j);
    const bool crease = angle >= a.crease_angle_radians ||
                        (a.lone_crease_radians > 0 && angle >= a.lone_crease_radians &&
                         bends_alone(input, i, j, angle, a.crease_angle_radians, th));
    if(crease && (a.min_fold <= 0 || edge_fold(input, i, j) >= a.min_fold))
      vg.add_segment(node(e.first.first), node(e.first.second));
  }
  prune_spurs(vg, o.spur_length, samples.h);
  // No T(C) (see above), and every input edge that passed is kept: lines beside each other are distinct creases.
  return filtered_polylines(vg, 0., o.gap_bridging, samples.h, Keep_all_chains(), false);
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif
