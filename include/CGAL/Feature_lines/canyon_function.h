// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The canyon function z of the Ambrosio–Tortorelli approximation (§3): from a measure u0,
// iterate the semi-implicit systems (3.10)/(3.11) for the smoothed function u and z.

#ifndef CGAL_FEATURE_LINES_CANYON_FUNCTION_H
#define CGAL_FEATURE_LINES_CANYON_FUNCTION_H

#include <CGAL/Feature_lines/named_parameters.h>
#include <CGAL/Feature_lines/internal/Adaptive_solver.h>
#include <CGAL/Feature_lines/internal/Ambrosio_tortorelli.h>
#include <CGAL/Feature_lines/internal/Discrete_geometry.h>
#include <CGAL/Feature_lines/internal/measure_channels.h>

#include <CGAL/Eigen_solver_traits.h>
#include <Eigen/IterativeLinearSolvers>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace CGAL {
namespace Feature_lines {

/// \ingroup PkgFeatureLinesCanyon
/// The mean edge length, in the internal length unit, to which the mesh is scaled before the
/// iterations (the "units" decision of the manual): parameters are then independent of the
/// mesh's size and resolution.
constexpr double default_edge_length_unit = 0.07;

/// \ingroup PkgFeatureLinesCanyon
/// Default solver of the u-system (3.10): an `Adaptive_sparse_solver` with a relative tolerance of
/// \f$10^{-4}\f$, ten times that of the z-system: u enters z only through \f$|\nabla u|^2\f$ in (3.11),
/// smoothed again by the z-system (measurements in benchmark/README.md).
class Default_smoothing_solver : public Adaptive_sparse_solver
{
public:
  Default_smoothing_solver() { set_tolerance(1e-4); }
};
/// \ingroup PkgFeatureLinesCanyon
/// Default solver of the z-system (3.11), symmetric positive definite once scaled by A_M.
typedef Adaptive_sparse_solver Default_canyon_solver;

namespace internal {

template <class NP>
Canyon_parameters canyon_parameters(const NP& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Canyon_parameters p;
  p.alpha = choose_parameter(get_parameter(np, internal_np::alpha), p.alpha);
  p.beta = choose_parameter(get_parameter(np, internal_np::beta), p.beta);
  p.gamma = choose_parameter(get_parameter(np, internal_np::gamma), p.gamma);
  p.epsilon = choose_parameter(get_parameter(np, internal_np::epsilon), p.epsilon);
  p.time_step = choose_parameter(get_parameter(np, internal_np::time_step), p.time_step);
  p.discretization = choose_parameter(get_parameter(np, internal_np::discretization), p.discretization);
  p.check();
  return p;
}

// The solver of one system: its own named parameter, else CGAL's `sparse_linear_solver`, else Default.
template <class NP, class OwnTag, class Default>
struct Get_system_solver
{
  typedef typename CGAL::internal_np::Lookup_named_param_def<
      OwnTag, NP,
      typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::sparse_linear_solver_t, NP,
                                                         Default>::type>::type type;
};

template <class Default, class NP, class Tag>
typename Get_system_solver<NP, Tag, Default>::type system_solver(const NP& np, Tag tag)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  if(parameters::is_default_parameter<NP, Tag>::value &&
     parameters::is_default_parameter<NP, CGAL::internal_np::sparse_linear_solver_t>::value) {
    Default s; // a fresh solver: copies of solver traits share their state
    return choose_parameter(get_parameter(np, tag), choose_parameter(get_parameter(np, CGAL::internal_np::sparse_linear_solver), s));
  }
  return choose_parameter(get_parameter(np, tag),
                          choose_parameter<Default>(get_parameter(np, CGAL::internal_np::sparse_linear_solver)));
}

template <class NP>
double edge_length_unit(const NP& np)
{
  const double h = parameters::choose_parameter(parameters::get_parameter(np, internal_np::edge_length_unit),
                                                default_edge_length_unit);
  if(!(std::isfinite(h) && h >= 0))
    throw std::invalid_argument("CGAL::Feature_lines: edge_length_unit must be >= 0 (0 keeps the input units)");
  return h;
}

template <class NP>
double measure_scale(const NP& np, double default_scale = 1.)
{
  const double s = parameters::choose_parameter(parameters::get_parameter(np, internal_np::measure_scale), default_scale);
  if(!(std::isfinite(s) && s > 0))
    throw std::invalid_argument("CGAL::Feature_lines: measure_scale must be a positive finite number");
  return s;
}

template <class Geometry, class VertexMeasureMap>
Eigen::MatrixXd read_measure(const Geometry& g, VertexMeasureMap u0, double scale = 1.)
{
  typedef Measure_channels<typename boost::property_traits<VertexMeasureMap>::value_type> Channels;
  Eigen::MatrixXd m(Eigen::Index(g.number_of_vertices()), Channels::size);
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i) {
    const auto value = get(u0, g.vertex_handles[i]);
    for(int c = 0; c < Channels::size; ++c) m(Eigen::Index(i), c) = scale * Channels::get(value, c);
  }
  return m; // non-finite values are rejected by Ambrosio_tortorelli's constructor
}

template <class Geometry, class Values, class VertexMap>
void write_rows(const Geometry& g, const Values& values, VertexMap map)
{
  typedef Measure_channels<typename boost::property_traits<VertexMap>::value_type> Channels;
  double row[64];
  const int k = (std::min)(int(values.cols()), 64);
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i) {
    for(int c = 0; c < Channels::size; ++c) row[c] = c < k ? values(Eigen::Index(i), c) : 0.;
    put(map, g.vertex_handles[i], Channels::make(row));
  }
}

// 10 steps of Δt = 0.002 (Canyon_parameters): see there.
constexpr unsigned default_number_of_iterations = 10;

/// The `convergence_tolerance` of `np`, checked (>= 0; default 0: all iterations).
template <class NP>
double convergence_tolerance(const NP& np)
{
  const double tol = parameters::choose_parameter(parameters::get_parameter(np, internal_np::convergence_tolerance), 0.);
  if(!(tol >= 0)) throw std::invalid_argument("CGAL::Feature_lines: convergence_tolerance must be >= 0");
  return tol;
}

/// When the iterations stop: after `iterations`, at a max|Δz| of at most `tolerance`, or when the visitor
/// returns false (type-erased, so that the loop does not depend on the named-parameter pack).
struct Iteration_controls
{
  unsigned iterations = default_number_of_iterations;
  double tolerance = 0.;
  std::function<bool(std::size_t, double)> visitor;
};

template <class NP>
Iteration_controls iteration_controls(const NP& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Iteration_controls c;
  c.iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), default_number_of_iterations);
  c.tolerance = convergence_tolerance(np);
  c.visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor), [](std::size_t, double) { return true; });
  return c;
}

// Runs the iterations of `at` (an `Ambrosio_tortorelli` or a `Canyon_function_stepper`) until `c` stops them.
template <class AT>
void iterate(AT& at, const Iteration_controls& c)
{
  for(unsigned k = 0; k < c.iterations; ++k) {
    const double change = at.step();
    if(!c.visitor(at.number_of_iterations(), change) || change <= c.tolerance) break;
  }
}

} // namespace internal

/*!
 * \ingroup PkgFeatureLinesCanyon
 * \brief Iterates the Ambrosio–Tortorelli systems (3.10)/(3.11) one step at a time: set up once,
 * call `step()` as long as wanted, read u and z at any time. This is the library form of the
 * paper's interactive termination; `compute_canyon_function()` is the loop around it.
 *
 * The mesh is scaled internally so that its mean edge length is `edge_length_unit` (default
 * `default_edge_length_unit`), which makes z independent of the size of the input.
 * z starts at 1 and u at u0; boundaries are Neumann (the available ring).
 *
 * The stepper works on the mesh as given: it neither refines it nor chooses a measure scale, which
 * `detect_feature_lines()` does (see its `refinement` and `measure_scale` parameters), so a stepper
 * followed by `extract_valley_lines()` reproduces `detect_feature_lines(..., refinement(0))` for the
 * same measure and scale, not the refined default.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam SmoothingSolver, CanyonSolver models of `SparseLinearAlgebraWithFactorTraits_d` for the u- and z-systems
 *
 * The constructor takes the mesh, a readable vertex map u0 (scalar values, or vectors with `x()`,`y()`,`z()`,
 * or `std::array<FT,k>`: k channels that share one z) and the named parameters of `compute_canyon_function()`.
 */
template <class TriangleMesh, class SmoothingSolver = Default_smoothing_solver, class CanyonSolver = Default_canyon_solver>
class Canyon_function_stepper
{
  typedef internal::Discrete_geometry<TriangleMesh> Geometry;
  // on the geometry without the mesh type: the solvers are compiled once for all mesh types
  typedef internal::Ambrosio_tortorelli<internal::Surface_geometry, SmoothingSolver, CanyonSolver> AT;

public:
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  template <class VertexMeasureMap, class NP = parameters::Default_named_parameters>
  Canyon_function_stepper(const TriangleMesh& tm, VertexMeasureMap u0, const NP& np = parameters::default_values())
    : geometry_(internal::geometry_from_parameters(tm, np, internal::edge_length_unit(np))),
      measure_scale_(internal::measure_scale(np)),
      at_(geometry_, internal::read_measure(geometry_, u0, measure_scale_), internal::canyon_parameters(np),
          internal::system_solver<SmoothingSolver>(np, internal_np::smoothing_solver),
          internal::system_solver<CanyonSolver>(np, internal_np::canyon_solver))
  {}

  Canyon_function_stepper(const Canyon_function_stepper&) = delete;
  Canyon_function_stepper& operator=(const Canyon_function_stepper&) = delete;

  /// performs one iteration and returns \f$\max_i |z_i^{n+1} - z_i^n|\f$.
  /// \throws std::runtime_error if a linear solver fails.
  double step() { return at_.step(); }
  /// the number of iterations done so far.
  std::size_t number_of_iterations() const { return at_.number_of_iterations(); }
  /// z at vertex `v`.
  double canyon(vertex_descriptor v) const { return at_.canyon()[Eigen::Index(geometry_.index(v))]; }
  /// channel `c` of u at vertex `v`.
  double smoothed(vertex_descriptor v, int c = 0) const
  { return at_.smoothed()(Eigen::Index(geometry_.index(v)), c) / measure_scale_; }
  /// writes z into a writable vertex map of a floating-point type.
  template <class VertexScalarMap>
  void write_canyon(VertexScalarMap z) const { internal::write_rows(geometry_, at_.canyon(), z); }
  /// writes u into a writable vertex map with the value type of u0.
  template <class VertexMeasureMap>
  void write_smoothed(VertexMeasureMap u) const
  { internal::write_rows(geometry_, Eigen::MatrixXd(at_.smoothed() / measure_scale_), u); }

  /// \cond SKIP_IN_MANUAL
  const Geometry& geometry() const { return geometry_; }
  const AT& solver() const { return at_; }
  /// \endcond

private:
  Geometry geometry_;
  double measure_scale_;
  AT at_;
};

/*!
 * \ingroup PkgFeatureLinesCanyon
 * \brief computes the smoothed function u and the canyon function z (≈0 on the discontinuity set Γ
 * of u0, 1 elsewhere) by iterating the semi-implicit systems (3.10) and (3.11).
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam VertexMeasureMap a `ReadablePropertyMap` from vertices to u0: a floating-point scalar, or a vector
 *         type with `x()`, `y()`, `z()` (e.g. `Vector_3` of normals), or `std::array<FT,k>` (k channels, one z)
 * \tparam VertexSmoothedMap a `WritablePropertyMap` with the value type of `VertexMeasureMap` (u out)
 * \tparam VertexCanyonMap a `WritablePropertyMap` with a floating-point value type (z out)
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{alpha} \cgalParamDescription{α, weight of the length of Γ} \cgalParamType{double > 0} \cgalParamDefault{0.2} \cgalParamNEnd
 *   \cgalParamNBegin{beta} \cgalParamDescription{β, the scale: small values find fine features, large values coarse ones (paper Fig. 5.6)}
 *     \cgalParamType{double > 0} \cgalParamDefault{0.18 (paper's fandisk)} \cgalParamNEnd
 *   \cgalParamNBegin{gamma} \cgalParamDescription{γ, fidelity of u to u0} \cgalParamType{double > 0} \cgalParamDefault{0.5} \cgalParamNEnd
 *   \cgalParamNBegin{epsilon} \cgalParamDescription{ε, width of the transition of z around Γ, in internal length units}
 *     \cgalParamType{double > 0} \cgalParamDefault{0.5} \cgalParamNEnd
 *   \cgalParamNBegin{time_step} \cgalParamDescription{Δt of the semi-implicit scheme} \cgalParamType{double > 0} \cgalParamDefault{0.002} \cgalParamNEnd
 *   \cgalParamNBegin{number_of_iterations} \cgalParamDescription{maximum number of iterations} \cgalParamType{unsigned int} \cgalParamDefault{10} \cgalParamNEnd
 *   \cgalParamNBegin{convergence_tolerance} \cgalParamDescription{stop when \f$\max_i|z_i^{n+1}-z_i^n|\f$ is at most this}
 *     \cgalParamType{double >= 0} \cgalParamDefault{0 (run all iterations)} \cgalParamNEnd
 *   \cgalParamNBegin{visitor} \cgalParamDescription{called after every iteration as `visitor(iteration, max_change)`; returning `false` stops}
 *     \cgalParamType{a callable `bool(std::size_t, double)`} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{discretization} \cgalParamDescription{the u-system: the paper's (3.10) or the symmetric finite-element variant}
 *     \cgalParamType{`Smoothing_discretization`} \cgalParamDefault{`Smoothing_discretization::PAPER`} \cgalParamNEnd
 *   \cgalParamNBegin{measure_scale} \cgalParamDescription{u0 is multiplied by this before the iterations (u is written
 *     back in the units of u0). z reacts to jumps of u0 of the order of 1/`edge_length_unit` (≈14, the mean curvature at a
 *     crease of one radian in internal units): a measure with other units, e.g. a 0/1 indicator, needs a scale of about 14.
 *     A geometric field computed in the input's units (e.g. `compute_mean_curvature()`, in 1/length) should be scaled
 *     by (input mean edge length)/`edge_length_unit` to behave like the built-in measure, independently of the mesh size.
 *     Unit normals use 0.5/`edge_length_unit` in `detect_feature_lines()`: across a crease of θ radians the normal jumps
 *     by about 2 sin(θ/2) ≈ θ, and the smaller scale keeps noisy normals out of the canyon.}
 *     \cgalParamType{double > 0} \cgalParamDefault{1 (u0 as given, the paper's behaviour)} \cgalParamNEnd
 *   \cgalParamNBegin{edge_length_unit} \cgalParamDescription{the mean edge length the mesh is scaled to before iterating; 0 keeps the input units}
 *     \cgalParamType{double >= 0} \cgalParamDefault{`default_edge_length_unit` (0.07)} \cgalParamNEnd
 *   \cgalParamNBegin{sparse_linear_solver} \cgalParamDescription{solver used for both systems unless the next two are given;
 *     it must handle the non-symmetric u-system of the PAPER discretization (copies of `Adaptive_sparse_solver`
 *     are told the symmetry of each system before its solve)}
 *     \cgalParamType{a model of `SparseLinearAlgebraWithFactorTraits_d`} \cgalParamDefault{see below} \cgalParamNEnd
 *   \cgalParamNBegin{smoothing_solver} \cgalParamDescription{solver of the u-system} \cgalParamDefault{`Default_smoothing_solver`} \cgalParamNEnd
 *   \cgalParamNBegin{canyon_solver} \cgalParamDescription{solver of the z-system} \cgalParamDefault{`Default_canyon_solver`} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map} \cgalParamDescription{the points of the vertices} \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`} \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns the number of iterations performed.
 * \throws std::invalid_argument on non-triangle faces, non-finite coordinates or measure values, or a parameter out of range.
 * \throws std::runtime_error if a linear solver fails (no NaN is ever written).
 * \warning floating-point linear algebra.
 */
template <class TriangleMesh, class VertexMeasureMap, class VertexSmoothedMap, class VertexCanyonMap,
          class NP = parameters::Default_named_parameters>
std::size_t compute_canyon_function(const TriangleMesh& tm, VertexMeasureMap u0, VertexSmoothedMap u,
                                    VertexCanyonMap z, const NP& np = parameters::default_values())
{
  typedef typename internal::Get_system_solver<NP, internal_np::smoothing_solver_t, Default_smoothing_solver>::type US;
  typedef typename internal::Get_system_solver<NP, internal_np::canyon_solver_t, Default_canyon_solver>::type ZS;
  Canyon_function_stepper<TriangleMesh, US, ZS> stepper(tm, u0, np);
  internal::iterate(stepper, internal::iteration_controls(np));
  stepper.write_smoothed(u);
  stepper.write_canyon(z);
  return stepper.number_of_iterations();
}

} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_CANYON_FUNCTION_H
