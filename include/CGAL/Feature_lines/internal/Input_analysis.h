// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one place where detect_feature_lines() decides how to process a mesh: its regime, decided from
// named statistics of the input against the gates of `Regime_thresholds`, and the parameters that
// follow from it. The user manual's "Architecture" section describes each regime.

#ifndef CGAL_FEATURE_LINES_INTERNAL_INPUT_ANALYSIS_H
#define CGAL_FEATURE_LINES_INTERNAL_INPUT_ANALYSIS_H

#include <CGAL/Feature_lines/internal/Mesh_statistics.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace internal {

/// How a mesh is processed.
enum class Regime {
  FINE,              ///< valley lines of z on the input itself (fine enough, or refinement off or impossible)
  REFINED,           ///< valley lines of z on the input refined by midpoint subdivision
  CLEAN_COARSE,      ///< input edges that are creases: no noise, no canyon solve needed (coarse input, or a
                     ///< fine clean CAD tessellation)
  NOISY_COARSE,      ///< input edges of at least the crease angle that lie in the canyon of z
  NOISY_COARSE_THIN  ///< as NOISY_COARSE, and folding enough: thin triangles whose normals noise flips
};

inline const char* regime_name(Regime r)
{
  switch(r) {
    case Regime::FINE: return "fine";
    case Regime::REFINED: return "refined";
    case Regime::CLEAN_COARSE: return "clean coarse";
    case Regime::NOISY_COARSE: return "noisy coarse";
    case Regime::NOISY_COARSE_THIN: return "noisy coarse, thin triangles";
  }
  return "";
}

/// Every gate of the regime and every parameter it derives, with its unit. Chosen on the quality
/// benchmark (benchmark/README.md).
struct Regime_thresholds
{
  // Refinement: midpoint subdivision until the mean edge is at most the `refinement` parameter times
  // the bounding-box diagonal, without exceeding this many faces.
  std::size_t max_refined_faces = 250000;
  // Noisy input that needs two or more subdivisions gets one fewer where that brings the mean edge nearer
  // to the target on a log scale (within √2 of it) and the noise floor (median dihedral angle) is at least
  // this: the noise leaves nothing to resolve at the finer scale, and each level costs 4 times the last.
  double coarser_refinement_noise_floor_degrees = 18.;
  // Noisy input that needs one subdivision gets none where that is the nearer level (its mean edge within
  // √2 of the target), its noise floor is below `single_refinement_noise_floor_degrees` and its edges are
  // uniform (the mean edge at most `uniform_edge_ratio` times the median): the refined run's factors below
  // smooth as much as a coarser mesh would, which flattens creases of 40° under mild noise; they pay off
  // under heavy noise, and on graded meshes, whose small faces carry noise of the mean edge's size.
  double single_refinement_noise_floor_degrees = 35.;
  double uniform_edge_ratio = 1.1;
  // On a refined mesh β is multiplied and u0 scaled, so that z reacts to the same jumps per input edge.
  double refined_beta_factor = 4.;
  double refined_measure_factor = 0.5;
  // Refined input under mild noise (a noise floor below `coarser_refinement_noise_floor_degrees`) has the
  // ROI threshold ϵ multiplied by this: the two factors above make the valleys of z shallower, and mild
  // noise makes few valleys of that depth.
  double refined_mild_noise_roi_factor = 4. / 3.; // ϵ .15 → .2 with the default
  // Input traced without refinement (FINE) with a noise floor in [`clean_noise_floor_degrees`,
  // `fine_roi_max_noise_floor_degrees`) and the normals measure: the ROI threshold is raised to this
  // fraction of the median of z, so that the shallow valleys of creases of 15–30° (z about .2–.6 where the
  // median is about .9) enter it; the lines found only there must pass the contrast filter and the
  // shallow-line test, which tells them from rounded edges (Valley_tuning). Smooth clean meshes are left
  // out: their ROI would grow over their curved parts, to no line. Under heavier noise (σ = .4 mean edges:
  // noise floors of 48° and more) the valleys of the noise are as shallow.
  double fine_roi_median_fraction = 0.75;
  double fine_roi_max_noise_floor_degrees = 25.;
  // Refined input under heavy noise (a noise floor of at least `heavy_noise_floor_degrees`) that is
  // subdivided once has β multiplied by `heavy_noise_refined_beta_factor` instead: z then opens its
  // canyons along creases of 15–40° that the noise of the normals hides. With two or more subdivisions the
  // noise spans several refined edges, and a stronger β turns it into canyons as well.
  double heavy_noise_floor_degrees = 35.;
  double heavy_noise_refined_beta_factor = 7.;

  // Clean input (`looks_clean`): a median dihedral angle below `clean_noise_floor_degrees`, or at least
  // `clean_flat_share` of the interior edges below `flat_edge_degrees`, or less than
  // `polyhedral_bent_share` of them in [`bent_edge_degrees`, `flipped_noise_floor_degrees`) (a regular
  // polyhedron, all of whose edges are creases).
  double clean_noise_floor_degrees = 8.;
  double flat_edge_degrees = 1.;
  double clean_flat_share = 0.15;      // fraction of the interior edges
  double bent_edge_degrees = 5.;
  double polyhedral_bent_share = 0.05; // fraction of the interior edges

  // The crease angle of clean input (`histogram_gap_angle`), over 1° bins from `gap_floor_degrees` up.
  double gap_floor_degrees = 10.;
  std::size_t min_gap_degrees = 5;          // empty 1° bins a gap needs
  std::size_t min_occupied_angles = 3;      // a bin is occupied from max(this, share × angles) angles on
  double occupied_share = 0.005;            // fraction of the angles above the floor
  double gap_position = 0.1;                // where in the gap the angle lies, 0 (its start) to 1 (its end)
  double default_sharp_edge_angle_degrees = 30.; // where there is no gap, and on noisy coarse input

  // Clean input also takes the edges below the gap that bend alone (`bends_alone`): of at least
  // `lone_crease_degrees`, with no edge beside them (within `beside_direction_degrees` of their
  // direction, across a face) bending within a factor `similar_bend_ratio` of their angle, or more while
  // below the crease angle, as the parallel edges of a tessellated fillet do.
  double lone_crease_degrees = 12.;
  double beside_direction_degrees = 30.;
  double similar_bend_ratio = 2.;

  // Fine input is a clean CAD tessellation, whose lines are its creases, where at least
  // `cad_flat_share` of the interior edges are flatter than `cad_flat_edge_degrees` (exactly coplanar
  // triangles: scans, smooth and noisy surfaces have almost none).
  double cad_flat_edge_degrees = 0.1;
  double cad_flat_share = 0.1;              // fraction of the interior edges

  // Noisy coarse input: coarse (mean edge at least `coarse_mean_edge_fraction` of the bounding-box
  // diagonal) with a noise floor of at least `flipped_noise_floor_degrees`; thin triangles (the first
  // quartile of the face quality below `thin_face_quality`) add the fold test: an edge folds by at least
  // min(`edge_fold_factor` × the median fold, `crease_fold_edges` mean edge lengths).
  double coarse_mean_edge_fraction = 0.07;
  double flipped_noise_floor_degrees = 30.;
  double thin_face_quality = 0.5;           // 1: equilateral, 0: degenerate
  // The automatic crease angle of noisy coarse input with well-shaped triangles: at least
  // `default_sharp_edge_angle_degrees`, and this many noise floors up to `noisy_coarse_max_crease_degrees`
  // (an edge that bends less is as bent as the noise makes a flat one; with thin triangles the noise floor
  // measures the normals that the noise flips, and the fold test selects instead). Only where at least
  // `noise_spread_share` of the edges bend by less than half the noise floor: noise spreads the bends of
  // flat edges from 0, while a polyhedron whose edges are all creases has its median at their angle and
  // almost no edge below half of it.
  double noisy_coarse_crease_floors = 1.5;
  double noisy_coarse_max_crease_degrees = 60.;
  double noise_spread_share = 0.1;
  double edge_fold_factor = 1.5;            // times the median fold of the input's edges
  double crease_fold_edges = 0.6;           // in mean edge lengths of the input
  double edge_canyon_z = 0.5;               // mean z inside an input edge below which it lies in the canyon
};

/// The statistics a regime was decided from; NaN where not needed (and so not computed).
struct Input_statistics
{
  static constexpr double not_computed = std::numeric_limits<double>::quiet_NaN();
  std::size_t vertices = 0, faces = 0;
  double mean_edge_fraction = not_computed;    // mean edge length / bounding-box diagonal
  int refinement_levels = 0;
  double noise_floor_radians = not_computed;   // the median dihedral angle
  double crease_angle_degrees = not_computed;  // of the lines on input edges
  double flat_edge_share = not_computed;       // fine input: edges flatter than `cad_flat_edge_degrees`
  double face_quality_quartile = not_computed; // first quartile of the face quality
  double median_fold = not_computed;           // in input units
};

/// What the user asked for that the regime depends on.
struct Analysis_request
{
  double refinement = 0.01;      // the `refinement` parameter; 0: off
  double sharp_edge_angle = -1.; // the `sharp_edge_angle` parameter in degrees: < 0 automatic, 0 off
};

/// The regime of an input, its statistics, and the parameters derived from them.
struct Input_analysis
{
  Regime regime = Regime::FINE;
  Input_statistics statistics;
  double crease_angle_radians = 0.; // lines on input edges: their least dihedral angle
  double lone_crease_radians = 0.;  // and the least of those that bend alone below it (0: none)
  double min_fold = 0.;             // and their least fold, in input units (0: no fold test)
  double beta_factor = 1.;          // applied to β
  double measure_factor = 1.;       // applied to u0
  double roi_factor = 1.;           // applied to the ROI threshold ϵ

  bool refines() const { return statistics.refinement_levels > 0; }
  bool on_input_edges() const { return regime == Regime::CLEAN_COARSE || regime == Regime::NOISY_COARSE || regime == Regime::NOISY_COARSE_THIN; }
  /// Whether the lines read z: all but those of clean coarse input, which has no noise to filter.
  bool reads_canyon() const { return regime != Regime::CLEAN_COARSE; }
  /// Whether the stages need the refined surface: to compute z on it, for the lines or for `outputs`
  /// (whether u or z is asked for). The lines of clean coarse input are on its own edges.
  bool needs_refined_surface(bool outputs) const { return refines() && (reads_canyon() || outputs); }
};

/// Number of midpoint subdivisions that bring the mean edge length to at most `relative_edge_length`
/// times the bounding-box diagonal, without exceeding `max_faces` faces.
template <class Geometry>
int refinement_levels(const Geometry& g, double relative_edge_length, std::size_t max_faces)
{
  if(!(relative_edge_length > 0) || g.bbox_diagonal <= 0) return 0;
  int levels = 0;
  double edge = g.mean_edge_length;
  std::size_t faces = g.number_of_faces();
  while(edge > relative_edge_length * g.bbox_diagonal && 4 * faces <= max_faces) {
    edge *= 0.5;
    faces *= 4;
    ++levels;
  }
  return levels;
}

/// `levels` subdivisions of `refinement_levels()` less the last, where that leaves at least one and the
/// mean edge nearer to `relative_edge_length` times the bounding-box diagonal on a log scale (the last
/// one brings it to 1/√2 of that or below, the one before ends within √2 of it); otherwise `levels`.
template <class Geometry>
int nearer_refinement_levels(const Geometry& g, double relative_edge_length, int levels)
{
  if(levels < 2) return levels;
  const double last = g.mean_edge_length * std::ldexp(1., -levels);
  return last * std::sqrt(2.) <= relative_edge_length * g.bbox_diagonal ? levels - 1 : levels;
}

/// Whether noisy input that needs `levels` = 1 subdivision is better run without: its mean edge is within √2
/// of `relative_edge_length` times the bounding-box diagonal (no subdivision is the nearer level on a log
/// scale), its noise floor is below `single_refinement_noise_floor_degrees` and its edges are uniform (the
/// mean at most `uniform_edge_ratio` times the median) (see `Regime_thresholds`).
template <class Geometry>
bool drops_single_refinement(const Mesh_statistics<Geometry>& statistics, double relative_edge_length, int levels,
                             const Regime_thresholds& th = Regime_thresholds())
{
  const Geometry& g = statistics.geometry();
  return levels == 1 && g.mean_edge_length <= std::sqrt(2.) * relative_edge_length * g.bbox_diagonal &&
         statistics.median_dihedral_angle_radians() < th.single_refinement_noise_floor_degrees * CGAL_PI / 180. &&
         g.mean_edge_length <= th.uniform_edge_ratio * statistics.median_edge_length();
}

/// Whether dihedral angles (degrees) with this median look noise-free (see `Regime_thresholds`).
inline bool looks_clean(const std::vector<double>& angles, double median_degrees,
                        const Regime_thresholds& th = Regime_thresholds())
{
  if(median_degrees < th.clean_noise_floor_degrees || angles.empty()) return true;
  const auto flat = std::count_if(angles.begin(), angles.end(), [&](double a) { return a < th.flat_edge_degrees; });
  const auto bent = std::count_if(angles.begin(), angles.end(),
                                  [&](double a) { return a >= th.bent_edge_degrees && a < th.flipped_noise_floor_degrees; });
  const double n = double(angles.size());
  return double(flat) >= th.clean_flat_share * n || double(bent) < th.polyhedral_bent_share * n;
}

/// Whether at least `noise_spread_share` of the dihedral angles (degrees) lie below half their median: the
/// median is then the noise's, not the angle of creases that most edges are (see `Regime_thresholds`).
inline bool spreads_like_noise(const std::vector<double>& angles, double median_degrees,
                               const Regime_thresholds& th = Regime_thresholds())
{
  const auto low = std::count_if(angles.begin(), angles.end(), [&](double a) { return a < 0.5 * median_degrees; });
  return !angles.empty() && double(low) >= th.noise_spread_share * double(angles.size());
}

/// The crease angle of a clean mesh, in degrees: on a CAD tessellation the edges of flat and smoothly
/// curved parts and the creases make separate clusters of dihedral angles. Of the stretches of
/// unoccupied 1° bins below an occupied one, the gap is the one with the most empty bins, and the angle
/// lies `gap_position` of the way up it (the few angles inside a gap are creases that fade out).
/// `fallback` where no stretch has `min_gap_degrees` empty bins.
inline double histogram_gap_angle(const std::vector<double>& angles, double fallback,
                                  const Regime_thresholds& th = Regime_thresholds())
{
  std::vector<std::size_t> bin(std::size_t(180. - th.gap_floor_degrees) + 1, 0);
  std::size_t above = 0;
  for(double a : angles)
    if(a >= th.gap_floor_degrees) {
      ++bin[(std::min)(bin.size() - 1, std::size_t(a - th.gap_floor_degrees))];
      ++above;
    }
  const std::size_t occupied = (std::max)(th.min_occupied_angles, std::size_t(std::ceil(th.occupied_share * double(above))));
  double start = th.gap_floor_degrees, angle = fallback;
  std::size_t empty = 0, most_empty = 0;
  for(std::size_t b = 0; b < bin.size(); ++b) {
    if(bin[b] < occupied) {
      empty += bin[b] == 0;
      continue;
    }
    const double end = th.gap_floor_degrees + double(b);
    if(empty >= th.min_gap_degrees && empty > most_empty) {
      most_empty = empty;
      angle = start + th.gap_position * (end - start);
    }
    start = end + 1.;
    empty = 0;
  }
  return angle;
}

/// The regime of the input of geometry `statistics.geometry()`, assuming that it can be refined (see
/// `without_refinement()`).
template <class Geometry>
Input_analysis analyze_input(const Mesh_statistics<Geometry>& statistics, const Analysis_request& request,
                             const Regime_thresholds& th = Regime_thresholds())
{
  const Geometry& g = statistics.geometry();
  constexpr double degree = CGAL_PI / 180.;
  Input_analysis a;
  Input_statistics& s = a.statistics;
  s.vertices = g.number_of_vertices();
  s.faces = g.number_of_faces();
  s.mean_edge_fraction = g.bbox_diagonal > 0 ? g.mean_edge_length / g.bbox_diagonal : Input_statistics::not_computed;
  s.refinement_levels = refinement_levels(g, request.refinement, th.max_refined_faces);
  const bool fine = s.refinement_levels == 0;
  if(request.sharp_edge_angle == 0 && fine) return a;
  if(fine) {
    s.flat_edge_share = statistics.flat_edge_share(th.cad_flat_edge_degrees);
    if(s.flat_edge_share < th.cad_flat_share) return a;
  } else {
    a.regime = Regime::REFINED;
    a.beta_factor = th.refined_beta_factor;
    a.measure_factor = th.refined_measure_factor;
    if(request.sharp_edge_angle == 0) return a;
  }

  const bool automatic = request.sharp_edge_angle < 0;
  const double angle_degrees = automatic ? th.default_sharp_edge_angle_degrees : request.sharp_edge_angle;
  s.noise_floor_radians = statistics.median_dihedral_angle_radians();
  const std::vector<double>& angles = statistics.interior_dihedral_angles_degrees();
  if(looks_clean(angles, s.noise_floor_radians / degree, th)) {
    a.regime = Regime::CLEAN_COARSE;
    s.crease_angle_degrees = automatic ? histogram_gap_angle(angles, angle_degrees, th) : angle_degrees;
    if(automatic && th.lone_crease_degrees < s.crease_angle_degrees) a.lone_crease_radians = th.lone_crease_degrees * degree;
  } else if(fine) {
    return a;
  } else {
    if(drops_single_refinement(statistics, request.refinement, s.refinement_levels, th)) {
      s.refinement_levels = 0; // noisy and fine: valley lines of z on the input itself
      a.regime = Regime::FINE;
      a.beta_factor = a.measure_factor = 1.;
      return a;
    }
    if(s.noise_floor_radians >= th.coarser_refinement_noise_floor_degrees * degree)
      s.refinement_levels = nearer_refinement_levels(g, request.refinement, s.refinement_levels);
    else
      a.roi_factor = th.refined_mild_noise_roi_factor;
    if(s.noise_floor_radians >= th.heavy_noise_floor_degrees * degree && s.refinement_levels == 1)
      a.beta_factor = th.heavy_noise_refined_beta_factor;
    if(s.noise_floor_radians >= th.flipped_noise_floor_degrees * degree &&
       g.mean_edge_length >= th.coarse_mean_edge_fraction * g.bbox_diagonal) {
      s.crease_angle_degrees = angle_degrees;
      s.face_quality_quartile = statistics.first_quartile_face_quality();
      if(s.face_quality_quartile >= th.thin_face_quality) {
        a.regime = Regime::NOISY_COARSE;
        if(automatic && spreads_like_noise(angles, s.noise_floor_radians / degree, th))
          s.crease_angle_degrees = (std::max)(angle_degrees, (std::min)(th.noisy_coarse_max_crease_degrees,
                                              th.noisy_coarse_crease_floors * s.noise_floor_radians / degree));
      } else {
        a.regime = Regime::NOISY_COARSE_THIN;
        s.median_fold = statistics.median_edge_fold();
        a.min_fold = (std::min)(th.edge_fold_factor * s.median_fold, th.crease_fold_edges * g.mean_edge_length);
      }
    }
  }
  a.crease_angle_radians = std::isnan(s.crease_angle_degrees) ? 0. : s.crease_angle_degrees * degree;
  return a;
}

/// `Valley_options::roi_median_fraction` for the valley lines of input of analysis `a` whose noise floor
/// (median dihedral angle) is `noise_floor_radians`: `fine_roi_median_fraction` on FINE input whose noise
/// floor is in the range of `Regime_thresholds::fine_roi_max_noise_floor_degrees`, else 0.
inline double roi_median_fraction(const Input_analysis& a, double noise_floor_radians,
                                  const Regime_thresholds& th = Regime_thresholds())
{
  constexpr double degree = CGAL_PI / 180.;
  const bool raised = noise_floor_radians >= th.clean_noise_floor_degrees * degree &&
                      noise_floor_radians < th.fine_roi_max_noise_floor_degrees * degree;
  return a.regime == Regime::FINE && raised ? th.fine_roi_median_fraction : 0.;
}

/// The analysis of an input that cannot be refined (its faces do not make a manifold surface): FINE,
/// except CLEAN_COARSE, whose lines are on the input's edges and need no refinement.
inline Input_analysis without_refinement(const Input_analysis& a)
{
  Input_analysis b = a.regime == Regime::CLEAN_COARSE ? a : Input_analysis();
  b.statistics = a.statistics;
  b.beta_factor = b.measure_factor = b.roi_factor = 1.;
  if(b.regime == Regime::FINE) b.statistics.refinement_levels = 0;
  return b;
}

/// One line: the regime and the statistics that chose it.
inline std::ostream& operator<<(std::ostream& os, const Input_analysis& a)
{
  const Input_statistics& s = a.statistics;
  os << "regime " << regime_name(a.regime) << " (" << s.vertices << " vertices, mean edge "
     << s.mean_edge_fraction << " x diagonal, " << s.refinement_levels << " refinements";
  if(!std::isnan(s.noise_floor_radians)) os << ", noise floor " << s.noise_floor_radians * 180. / CGAL_PI << " deg";
  if(!std::isnan(s.flat_edge_share)) os << ", flat edge share " << s.flat_edge_share;
  if(!std::isnan(s.crease_angle_degrees)) os << ", crease angle " << s.crease_angle_degrees << " deg";
  if(a.lone_crease_radians > 0) os << ", lone creases from " << a.lone_crease_radians * 180. / CGAL_PI << " deg";
  if(!std::isnan(s.face_quality_quartile)) os << ", face quality quartile " << s.face_quality_quartile;
  if(!std::isnan(s.median_fold)) os << ", median fold " << s.median_fold << ", least fold " << a.min_fold;
  if(a.roi_factor != 1.) os << ", ROI threshold x " << a.roi_factor;
  return os << ")";
}

} // namespace internal
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_INTERNAL_INPUT_ANALYSIS_H
