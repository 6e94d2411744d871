// detect_feature_lines() compiled once for the tests and examples instead of in each of their
// translation units: one instantiation of the pipeline costs about 90 s of CPU and 1 GB at -O2
// (benchmark/README.md, "Build cost"), and most of it (the geometry, the two solvers, the valley
// extraction, on the input mesh type and on the refined mesh) is shared by every named-parameter pack.
//
// With -DFEATURE_LINES_SHARED_INSTANCES=ON, CMake force-includes this header (-include) into the tests
// and examples that call the pipeline:
// the packs listed here are then declared `extern template` there and defined in instances_*.cpp,
// which the `feature_lines_instances` library compiles. A call with a pack that is not listed still
// compiles and runs, instantiated in its own translation unit (slower to build, nothing else).
// The sources themselves do not depend on this header: they stay plain examples of the library.
#ifndef FEATURE_LINES_PIPELINE_INSTANCES_H
#define FEATURE_LINES_PIPELINE_INSTANCES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/IO/Color.h>

#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <array>
#include <iterator>
#include <utility>
#include <vector>

namespace feature_lines_instances {
namespace FL = CGAL::Feature_lines;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef Mesh::Vertex_index V;
typedef std::back_insert_iterator<std::vector<std::vector<K::Point_3> > > Out;
typedef FL::parameters::Default_named_parameters Default;
template <class T> T value(); // stands for a value of type T in the decltype()s below (never defined)
typedef Mesh::Property_map<V, double> Double_map;
typedef Mesh::Property_map<V, float> Float_map;
typedef Mesh::Property_map<V, std::array<double, 3> > Array_map;
typedef Mesh::Property_map<V, CGAL::IO::Color> Color_map;
typedef boost::property_map<Polyhedron, CGAL::dynamic_vertex_property_t<double> >::type Polyhedron_double_map;
} // namespace feature_lines_instances

// The packs that the tests and examples pass (one type per distinct chain of parameters and value types).
namespace feature_lines_instances {
typedef Default Mesh_default;
typedef Default Polyhedron_default;
typedef decltype(FL::parameters::vertex_canyon_map(value<Polyhedron_double_map>())) Polyhedron_canyon;
typedef decltype(FL::parameters::sharp_edge_angle(0.)) Sharp_edge_angle;
typedef decltype(FL::parameters::saliency_threshold(0.)) Saliency;
typedef decltype(FL::parameters::refinement(0.)) Refinement;
typedef decltype(FL::parameters::beta(0.)) Beta;
typedef decltype(FL::parameters::roi_threshold(0.)) Roi;
typedef decltype(FL::parameters::alpha(0.)) Alpha;
typedef decltype(FL::parameters::gamma(0.)) Gamma;
typedef decltype(FL::parameters::epsilon(0.)) Epsilon;
typedef decltype(FL::parameters::time_step(0.)) Time_step;
typedef decltype(FL::parameters::measure_scale(0.)) Measure_scale;
typedef decltype(FL::parameters::spur_length(0.)) Spur_length;
typedef decltype(FL::parameters::gap_bridging(0.)) Gap_bridging;
typedef decltype(FL::parameters::edge_length_unit(0.)) Edge_length_unit;
typedef decltype(FL::parameters::convergence_tolerance(0.)) Convergence_tolerance;
typedef decltype(FL::parameters::number_of_iterations(0)) Iterations;
typedef decltype(FL::parameters::measure(FL::Measure::NORMALS)) Measure_only;
typedef decltype(FL::parameters::measure(FL::Measure::NORMALS).camera_position(value<K::Point_3>())) Measure_camera;
typedef decltype(FL::parameters::measure(FL::Measure::NORMALS).camera_position(value<K::Point_3>()).contour_threshold(0.)) Measure_camera_threshold;
typedef decltype(FL::parameters::measure(FL::Measure::NORMALS).vertex_color_map(value<Color_map>())) Measure_colors;
typedef decltype(FL::parameters::vertex_canyon_map(value<Double_map>())) Canyon;
typedef decltype(FL::parameters::vertex_measure_map(value<Double_map>())) User;
typedef decltype(FL::parameters::vertex_measure_map(value<Array_map>())) User_array;
typedef decltype(FL::parameters::vertex_measure_map(value<Double_map>()).measure_scale(0.)) User_scale;
typedef decltype(FL::parameters::vertex_measure_map(value<Double_map>()).vertex_canyon_map(value<Double_map>())) User_canyon;
typedef decltype(FL::parameters::vertex_measure_map(value<Double_map>()).measure_scale(0.).vertex_canyon_map(value<Double_map>()).vertex_smoothed_map(value<Double_map>())) User_scale_outputs;
typedef decltype(FL::parameters::refinement(0.).vertex_canyon_map(value<Double_map>())) Refinement_canyon;
typedef decltype(FL::parameters::sharp_edge_angle(0.).contrast_threshold(0.)) Angle_contrast;
typedef decltype(FL::parameters::number_of_iterations(0).sharp_edge_angle(0.)) Iterations_angle;
typedef decltype(FL::parameters::alpha(0.).beta(0.).time_step(0.)) Alpha_beta_time_step;
typedef decltype(FL::parameters::roi_threshold(0.).saliency_threshold(0.).refinement(0.)) Roi_saliency_refinement;
typedef decltype(FL::parameters::measure(FL::Measure::NORMALS).alpha(0.).beta(0.).gamma(0.).epsilon(0.).time_step(0.).number_of_iterations(0u).roi_threshold(0.).saliency_threshold(0.).refinement(0.)) Random;
} // namespace feature_lines_instances

// X(pack, mesh type): half of the packs in each list, one list per instances_*.cpp, so that -j2 compiles
// the two halves in parallel.
#define FEATURE_LINES_INSTANCES_A(X) \
  X(Mesh_default, Mesh) \
  X(Polyhedron_default, Polyhedron) \
  X(Polyhedron_canyon, Polyhedron) \
  X(Sharp_edge_angle, Mesh) \
  X(Saliency, Mesh) \
  X(Refinement, Mesh) \
  X(Beta, Mesh) \
  X(Roi, Mesh) \
  X(Alpha, Mesh) \
  X(Gamma, Mesh) \
  X(Epsilon, Mesh) \
  X(Time_step, Mesh) \
  X(Measure_scale, Mesh) \
  X(Spur_length, Mesh) \
  X(Gap_bridging, Mesh) \
  X(Edge_length_unit, Mesh) \
  X(Convergence_tolerance, Mesh) \
  X(Iterations, Mesh)

#define FEATURE_LINES_INSTANCES_B(X) \
  X(Measure_only, Mesh) \
  X(Measure_camera, Mesh) \
  X(Measure_camera_threshold, Mesh) \
  X(Measure_colors, Mesh) \
  X(Canyon, Mesh) \
  X(User, Mesh) \
  X(User_array, Mesh) \
  X(User_scale, Mesh) \
  X(User_canyon, Mesh) \
  X(User_scale_outputs, Mesh) \
  X(Refinement_canyon, Mesh) \
  X(Angle_contrast, Mesh) \
  X(Iterations_angle, Mesh) \
  X(Alpha_beta_time_step, Mesh) \
  X(Roi_saliency_refinement, Mesh) \
  X(Random, Mesh)

#define FEATURE_LINES_INSTANCE(KEYWORD, NP, TM)                                                             \
  KEYWORD template feature_lines_instances::Out                                                            \
  CGAL::Feature_lines::detect_feature_lines<feature_lines_instances::TM, feature_lines_instances::Out,     \
                                            feature_lines_instances::NP>(                                  \
      const feature_lines_instances::TM&, feature_lines_instances::Out, const feature_lines_instances::NP&);
#define FEATURE_LINES_EXTERN_INSTANCE(NP, TM) FEATURE_LINES_INSTANCE(extern, NP, TM)

// The stages that depend on no mesh type and no pack (the solve, the refinement and the valley extraction,
// on `Surface_geometry`), which every pack and mesh type shares: declared here for every translation unit
// (a pack or mesh type missing from the lists above then compiles only its own glue), defined in
// instances_A.cpp (the solve) and instances_B.cpp (the others).
#define FEATURE_LINES_SHARED_STAGES_A(KEYWORD)                                                               \
  KEYWORD template CGAL::Feature_lines::internal::Canyon_solution                                           \
  CGAL::Feature_lines::internal::iterate_canyon<CGAL::Feature_lines::Default_smoothing_solver,              \
                                                CGAL::Feature_lines::Default_canyon_solver>(                \
      const CGAL::Feature_lines::internal::Surface_geometry&, Eigen::MatrixXd,                              \
      const CGAL::Feature_lines::internal::Canyon_parameters&, const CGAL::Feature_lines::Default_smoothing_solver&, \
      const CGAL::Feature_lines::Default_canyon_solver&, const CGAL::Feature_lines::internal::Iteration_controls&, bool);
#define FEATURE_LINES_SHARED_STAGES_B(KEYWORD)                                                               \
  KEYWORD template std::vector<std::vector<CGAL::Feature_lines::internal::Vec3> >                          \
  CGAL::Feature_lines::internal::extract_valley_polylines<void>(                                           \
      const CGAL::Feature_lines::internal::Surface_geometry&, const std::vector<double>&,                   \
      const CGAL::Feature_lines::internal::Valley_options&, std::vector<double>*);                          \
  KEYWORD template std::unique_ptr<const CGAL::Feature_lines::internal::Refined_surface>                   \
  CGAL::Feature_lines::internal::refine_surface<void>(const CGAL::Feature_lines::internal::Surface_geometry&, int, double);
FEATURE_LINES_SHARED_STAGES_A(extern)
FEATURE_LINES_SHARED_STAGES_B(extern)

// instances_*.cpp define FEATURE_LINES_DEFINE_INSTANCES before including this header.
#ifndef FEATURE_LINES_DEFINE_INSTANCES
FEATURE_LINES_INSTANCES_A(FEATURE_LINES_EXTERN_INSTANCE)
FEATURE_LINES_INSTANCES_B(FEATURE_LINES_EXTERN_INSTANCE)
#endif

#endif
