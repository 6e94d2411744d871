// Performance benchmark (issue 5): time per stage and peak memory of detect_feature_lines on
// meshes from ~40K to ~700K vertices (CGAL's data set and its Loop subdivisions), beside the
// paper's Table 5.1, with CGAL's detect_sharp_edges and, up to 250K vertices, Ridges_3 (jet fitting
// + crest lines, ridges_baseline.h) measured in the same run.
//
// Usage: performance_benchmark [--loop K] [--symmetric] MESH ...   (each mesh, then K Loop subdivisions of
// it; --symmetric: the symmetric u-system, Smoothing_discretization::SYMMETRIC, in every run)
#include "ridges_baseline.h"

#include <CGAL/Feature_lines/detect_feature_lines.h>
#include <CGAL/Feature_lines/internal/Discrete_geometry.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace FL = CGAL::Feature_lines;
typedef std::chrono::steady_clock Clock;

namespace {

FL::Smoothing_discretization discretization = FL::Smoothing_discretization::PAPER;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double peak_rss_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.;
}

// A field of /proc/self/status in MB (Linux), or -1.
double status_mb(const std::string& key)
{
  std::ifstream status("/proc/self/status");
  for(std::string line; std::getline(status, line);)
    if(line.compare(0, key.size(), key) == 0) return std::stod(line.substr(key.size())) / 1024.;
  return -1.;
}

// Resets the peak resident size VmHWM to the current size (Linux >= 4.0); false where that is not possible.
bool reset_peak_rss()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return bool(clear);
}

void run(const std::string& name, const Mesh& m)
{
  // End to end, default parameters, from the loaded mesh to polylines, with its own peak memory; first,
  // so that no earlier run's freed memory is reused and hides part of the peak.
  const bool peak_reset = reset_peak_rss();
  const double rss_before = status_mb("VmRSS:");
  auto t = Clock::now();
  std::vector<std::vector<K::Point_3> > out;
  FL::detect_feature_lines(m, std::back_inserter(out), FL::parameters::discretization(discretization));
  const double t_total = since(t);
  const double mb_total = peak_reset && rss_before >= 0 ? status_mb("VmHWM:") - rss_before : -1.;

  // The same on one thread: the time ratio, and whether the lines are the same.
  std::vector<std::vector<K::Point_3> > out_1;
  t = Clock::now();
#ifdef CGAL_LINKED_WITH_TBB
  tbb::task_arena(1).execute(
      [&] { FL::detect_feature_lines(m, std::back_inserter(out_1), FL::parameters::discretization(discretization)); });
#else
  FL::detect_feature_lines(m, std::back_inserter(out_1), FL::parameters::discretization(discretization));
#endif
  const double t_total_1 = since(t);
  const bool same = out == out_1;

  // Stages, timed one by one on the same internal objects the pipeline uses (after the end-to-end
  // run, whose peak their objects would otherwise raise).
  const bool stage_peak_reset = reset_peak_rss();
  const double rss0 = stage_peak_reset ? status_mb("VmRSS:") : peak_rss_mb();
  t = Clock::now();
  const FL::internal::Discrete_geometry<Mesh> g(m, get(CGAL::vertex_point, m), FL::default_edge_length_unit);
  const double t_geometry = since(t);
  t = Clock::now();
  Eigen::MatrixXd u0(Eigen::Index(g.number_of_vertices()), 3);
  for(std::size_t i = 0; i < g.number_of_vertices(); ++i)
    u0.row(Eigen::Index(i)) = (0.5 / FL::default_edge_length_unit) * g.vertex_normal(i).transpose();
  const double t_measure = since(t);
  t = Clock::now();
  FL::internal::Canyon_parameters canyon_parameters;
  canyon_parameters.discretization = discretization;
  FL::Default_smoothing_solver u_solver; // copies share their state: these count the iterations' Krylov steps
  FL::Default_canyon_solver z_solver;
  FL::internal::Ambrosio_tortorelli<FL::internal::Surface_geometry, FL::Default_smoothing_solver,
                                    FL::Default_canyon_solver>
      at(g, std::move(u0), canyon_parameters, u_solver, z_solver);
  const double t_setup = since(t);
  t = Clock::now();
  const int iterations = int(FL::internal::default_number_of_iterations);
  for(int i = 0; i < iterations; ++i) at.step();
  const double t_iteration = since(t) / iterations;
  const FL::internal::Step_timings split = at.timings();
  t = Clock::now();
  const std::vector<double> z(at.canyon().data(), at.canyon().data() + at.canyon().size());
  const auto lines = FL::internal::extract_valley_polylines(g, z, FL::internal::Valley_options());
  const double t_lines = since(t);
  const double rss_stages = stage_peak_reset ? status_mb("VmHWM:") : peak_rss_mb();

  t = Clock::now();
  auto sharp = get(CGAL::dynamic_edge_property_t<bool>(), m);
  CGAL::Polygon_mesh_processing::detect_sharp_edges(m, 60., sharp);
  const double t_sharp = since(t);

  double t_ridges = -1.; // Ridges_3 only up to ~200K vertices, as the issue asks (15 s at 151K)
  if(m.number_of_vertices() <= 250000) {
    const ridges_baseline::Result r = ridges_baseline::crest_ridges(m);
    t_ridges = r.seconds_fitting + r.seconds_ridges;
  }
  char ridges[32] = "-";
  if(t_ridges >= 0) std::snprintf(ridges, sizeof ridges, "%.2f (%.1fx)", t_ridges, t_ridges / t_total);

  auto per_it = [&](double s) { return s / iterations; };
  char mb_e2e[16] = "-";
  if(mb_total >= 0) std::snprintf(mb_e2e, sizeof mb_e2e, "%.0f", mb_total);
  std::printf("%-22s %8zu %8zu | %6.3f %6.3f %6.3f | %7.3f (%5.3f %5.3f %5.3f %5.3f) %4.1f %4.1f | %6.3f | %7.2f | %7.2f %s | %6zu | %7.0f %7s | %6.3f | %s\n",
              name.c_str(), std::size_t(m.number_of_vertices()), std::size_t(m.number_of_faces()), t_geometry, t_measure,
              t_setup, t_iteration, per_it(split.u_assembly), per_it(split.u_solve), per_it(split.z_assembly),
              per_it(split.z_solve), double(u_solver.krylov_iterations()) / iterations,
              double(z_solver.krylov_iterations()) / iterations, t_lines, t_total, t_total_1, same ? "same" : "DIFFERENT",
              out.size(), rss_stages - rss0 > 0 ? rss_stages - rss0 : 0., mb_e2e, t_sharp, ridges);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  int loops = 0;
  std::vector<std::string> paths;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--loop" && i + 1 < argc) loops = std::stoi(argv[++i]);
    else if(a == "--symmetric") discretization = FL::Smoothing_discretization::SYMMETRIC;
    else paths.push_back(a);
  }
  std::printf("%-22s %8s %8s | %6s %6s %6s | %7s (%5s %5s %5s %5s) %4s %4s | %6s | %7s | %7s %-4s | %6s | %7s %7s | %s | %s\n",
              "mesh", "|V|", "|F|", "geom", "u0", "setup", "per-it", "u-asm", "u-sol", "z-asm", "z-sol", "u-kr", "z-kr",
              "lines", "total", "1 thr", "", "#lines", "MB", "MB e2e", "detect_sharp_edges s",
              "Ridges_3 s (ratio to total)");
  std::printf("(u-kr, z-kr: Krylov iterations per solve; MB: peak growth over the stage run; MB e2e: peak of "
              "detect_feature_lines above the loaded mesh)\n");
  for(const std::string& path : paths) {
    Mesh m;
    if(!CGAL::IO::read_polygon_mesh(path, m) || !CGAL::is_triangle_mesh(m)) {
      std::fprintf(stderr, "performance_benchmark: cannot read a triangle mesh from %s\n", path.c_str());
      return 1;
    }
    std::string name = path.substr(path.find_last_of('/') + 1);
    run(name, m);
    for(int k = 1; k <= loops; ++k) {
      CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
      run(name + " +loop" + std::to_string(k), m);
    }
  }
  std::printf("\nPaper, Table 5.1 (2.6 GHz dual core, 2 GB): |V| 48,318: 1.18 s/it; 126,614: 6.56 s/it; "
              "187,644: 7.58 s/it; 437,372: 22.32 s/it; 724,569: 68.17 s/it, 838 MB\n");
  return 0;
}
