// Quality benchmark (issue 5): our detector against crease ground truth, beside the best
// single angle of CGAL's detect_sharp_edges and the best strength threshold of CGAL's Ridges_3
// crest lines (ridges_baseline.h), on clean and noisy meshes.
//
// Usage: quality_benchmark [key=value ...] [MESH ...]
//   keys: beta, alpha, iterations, roi, saliency, unit, scale, gap, spur, snap (0/1), paper (0/1 symmetric)
//   Without a mesh: the generated irregular cube and capped cylinder.
#include "../../test/Feature_lines/cad_meshes.h"
#include "../../test/Feature_lines/quality_metrics.h"
#include "ridges_baseline.h"

#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

typedef CGAL::Surface_mesh<quality::Point> Mesh;
namespace FL = CGAL::Feature_lines;

namespace {

const double sigmas[] = {0., 0.1, 0.2, 0.4};
const double angles[] = {20., 30., 45., 60.};
// Ridges_3 lines kept: strength >= fraction x the strongest line of the mesh (ridges_baseline.h).
const double strength_fractions[] = {0., 0.05, 0.1, 0.2};
std::map<std::string, double> knobs;

double knob(const std::string& key, double fallback) { return knobs.count(key) ? knobs[key] : fallback; }

quality::Polylines ours(const Mesh& m)
{
  const FL::internal::Canyon_parameters c;
  const FL::internal::Valley_options v;
  std::vector<std::vector<quality::Point> > lines;
  auto np = FL::parameters::beta(knob("beta", c.beta))
                .alpha(knob("alpha", c.alpha))
                .number_of_iterations(unsigned(knob("iterations", 20)))
                .roi_threshold(knob("roi", v.roi_threshold))
                .saliency_threshold(knob("saliency", v.saliency_threshold))
                .edge_length_unit(knob("unit", FL::default_edge_length_unit))
                .gap_bridging(knob("gap", v.gap_bridging))
                .spur_length(knob("spur", v.spur_length))
                .snap_to_vertices(knob("snap", v.snap_to_vertices) != 0)
                .refinement(knob("refine", 0.01))
                .discretization(knob("symmetric", 0) != 0 ? FL::Smoothing_discretization::SYMMETRIC
                                                           : FL::Smoothing_discretization::PAPER);
  const FL::Measure measure = FL::Measure(int(knob("measure", int(FL::Measure::NORMALS))));
  if(knobs.count("scale"))
    FL::detect_feature_lines(m, std::back_inserter(lines), np.measure(measure).measure_scale(knobs["scale"]));
  else
    FL::detect_feature_lines(m, std::back_inserter(lines), np.measure(measure));
  return lines;
}

struct Totals { double ours = 0, baseline = 0, ridges = 0; int n = 0; };
std::map<double, Totals> totals;

// The Ridges_3 row of a case: crest lines once, scored at every strength fraction, best printed.
double ridges_row(const Mesh& noisy, const quality::Polylines& t, const quality::Protocol& pr, std::size_t n_truth)
{
  const ridges_baseline::Result r = ridges_baseline::crest_ridges(noisy);
  quality::Scores best, best_fine;
  double best_fraction = 0.;
  for(double fraction : strength_fractions) {
    const quality::Polylines pred = ridges_baseline::strong_ridges(r, fraction);
    const quality::Scores s = quality::score(pred, t, pr.tau(), pr.step());
    if(s.f1 > best.f1 || fraction == strength_fractions[0]) {
      best = s;
      best_fine = quality::score(pred, t, pr.tau_fine(), pr.step());
      best_fraction = fraction;
    }
  }
  std::printf("  CGAL Ridges_3 (crest, strength >= %.2f max) | %5.3f %5.3f %5.3f | %5.3f | %4zu/%-3zu %5.2f | "
              "failed vertices %zu | %6.2fs\n",
              best_fraction, best.precision, best.recall, best.f1, best_fine.f1, best.predicted_polylines, n_truth,
              best.fragmentation, r.failed_vertices, r.seconds_fitting + r.seconds_ridges);
  return best.f1;
}

void run_mesh(const std::string& name, const Mesh& clean)
{
  const quality::Crease_truth truth = quality::crease_ground_truth(clean);
  const quality::Protocol pr{quality::bbox_diagonal(clean)};
  for(double sigma : sigmas) {
    Mesh noisy = clean;
    if(sigma > 0.) quality::add_gaussian_noise(noisy, sigma, 1);
    const quality::Polylines t = quality::carry_polylines(truth.chains, noisy);
    double best = 0., best_angle = 0.;
    for(double angle : angles) {
      const double f1 = quality::score(quality::sharp_edge_polylines(noisy, angle), t, pr.tau(), pr.step()).f1;
      if(f1 > best) { best = f1; best_angle = angle; }
    }
    const auto t0 = std::chrono::steady_clock::now();
    const quality::Polylines pred = ours(noisy);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const quality::Scores s = quality::score(pred, t, pr.tau(), pr.step());
    const quality::Scores fine = quality::score(pred, t, pr.tau_fine(), pr.step());
    std::printf("%-16s %6zu %5.2f | %5.3f %5.3f %5.3f | %5.3f | %4zu/%-3zu %5.2f | sharp %2.0f: %5.3f | %6.2fs\n", name.c_str(),
                std::size_t(num_vertices(clean)), sigma, s.precision, s.recall, s.f1, fine.f1, s.predicted_polylines,
                truth.chains.size(), s.fragmentation, best_angle, best, secs);
    const double ridges = ridges_row(noisy, t, pr, truth.chains.size());
    auto& tt = totals[sigma];
    tt.ours += s.f1; tt.baseline += best; tt.ridges += ridges; tt.n++;
  }
}

std::string base_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> paths;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const std::size_t eq = a.find('=');
    if(eq != std::string::npos) knobs[a.substr(0, eq)] = std::stod(a.substr(eq + 1));
    else paths.push_back(a);
  }
  std::printf("%-16s %6s %5s | %5s %5s %5s | %5s | %8s %5s | %14s | %7s\n", "mesh", "|V|", "noise", "P", "R", "F1",
              "F1.5%", "lines/GT", "frag", "best sharp F1", "time");
  if(paths.empty()) {
    run_mesh("irregular_cube", test_meshes::to_mesh<Mesh>(cad_meshes::irregular_cube().soup));
    run_mesh("capped_cylinder", test_meshes::to_mesh<Mesh>(cad_meshes::capped_cylinder().soup));
  }
  for(const std::string& path : paths) {
    Mesh m;
    if(!CGAL::IO::read_polygon_mesh(path, m) || !CGAL::is_triangle_mesh(m)) {
      std::cerr << "quality_benchmark: cannot read a triangle mesh from " << path << "\n";
      return 1;
    }
    run_mesh(base_name(path), m);
  }
  for(const auto& [sigma, t] : totals)
    std::printf("mean F1 at noise %.2f: ours %.3f, best single-angle detect_sharp_edges %.3f, best single-threshold "
                "Ridges_3 %.3f\n", sigma, t.ours / t.n, t.baseline / t.n, t.ridges / t.n);
  return 0;
}
