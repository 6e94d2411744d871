// Baseline table of the quality benchmark (issue 5): CGAL's detect_sharp_edges at 20/30/45/60°,
// chained into polylines, scored against the crease ground truth of the clean mesh, on the clean
// mesh and with Gaussian vertex noise of sigma = 0.1, 0.2, 0.4 (and 0.5, the peers' table column)
// mean edge lengths. The truth is carried to the noisy positions.
//
// Usage: baseline_table [--truth-at-clean] [MESH ...]
//   Without a mesh it scores the generated irregular cube and capped cylinder (analytic creases).
//   --truth-at-clean scores noisy runs against the clean truth positions instead (for comparison
//   with tables that did so).
// Output: one row per (mesh, noise, angle) with P/R/F1 at tau = 1% (and F1 at 0.5%) of the bbox
// diagonal, samples every 0.2%, plus the polyline count and fragmentation.
#include "cad_meshes.h"
#include "quality_metrics.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Surface_mesh<quality::Point> Mesh;

namespace {

const double sigmas[] = {0., 0.1, 0.2, 0.4, 0.5};
const double angles[] = {20., 30., 45., 60.};
const std::uint32_t noise_seed = 1;

void print_header()
{
  std::printf("%-16s %5s %5s | %5s %5s %5s | %7s | %6s %6s\n", "mesh", "noise", "angle", "P", "R", "F1",
              "F1@.5%", "lines", "frag");
}

void print_row(const std::string& name, double sigma, double angle, const quality::Scores& s,
               const quality::Scores& fine)
{
  std::printf("%-16s %5.2f %5.0f | %5.3f %5.3f %5.3f | %7.3f | %6zu %6.2f\n", name.c_str(), sigma, angle,
              s.precision, s.recall, s.f1, fine.f1, s.predicted_polylines, s.fragmentation);
}

void run_mesh(const std::string& name, const Mesh& clean, bool truth_at_clean)
{
  const quality::Crease_truth truth = quality::crease_ground_truth(clean);
  const quality::Protocol pr{quality::bbox_diagonal(clean)};
  std::printf("# %s: %zu vertices, ground truth threshold %.1f deg, %zu edges, %zu chains\n", name.c_str(),
              std::size_t(num_vertices(clean)), truth.threshold_deg, truth.edges.size(), truth.chains.size());
  for(double sigma : sigmas) {
    Mesh noisy = clean;
    if(sigma > 0.) quality::add_gaussian_noise(noisy, sigma, noise_seed);
    const quality::Polylines t = truth_at_clean ? truth.polylines : quality::carry_polylines(truth.chains, noisy);
    double best_f1 = -1., best_angle = 0.;
    for(double angle : angles) {
      const quality::Polylines pred = quality::sharp_edge_polylines(noisy, angle);
      const quality::Scores s = quality::score(pred, t, pr.tau(), pr.step());
      const quality::Scores fine = quality::score(pred, t, pr.tau_fine(), pr.step());
      print_row(name, sigma, angle, s, fine);
      if(s.f1 > best_f1) {
        best_f1 = s.f1;
        best_angle = angle;
      }
    }
    std::printf("%-16s %5.2f  best angle %.0f: F1 %.3f\n", name.c_str(), sigma, best_angle, best_f1);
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
  bool truth_at_clean = false;
  std::vector<std::string> paths;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--truth-at-clean")
      truth_at_clean = true;
    else
      paths.push_back(a);
  }
  print_header();
  if(paths.empty()) {
    run_mesh("irregular_cube", test_meshes::to_mesh<Mesh>(cad_meshes::irregular_cube().soup), truth_at_clean);
    run_mesh("capped_cylinder", test_meshes::to_mesh<Mesh>(cad_meshes::capped_cylinder().soup), truth_at_clean);
  }
  for(const std::string& path : paths) {
    Mesh m;
    if(!CGAL::IO::read_polygon_mesh(path, m) || !CGAL::is_triangle_mesh(m)) {
      std::cerr << "baseline_table: cannot read a triangle mesh from " << path << "\n";
      return 1;
    }
    run_mesh(base_name(path), m, truth_at_clean);
  }
  return 0;
}
