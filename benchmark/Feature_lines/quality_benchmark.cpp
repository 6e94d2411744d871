// Quality benchmark (issue 5): our detector against crease ground truth, beside the best
// single angle of CGAL's detect_sharp_edges and the best strength threshold of CGAL's Ridges_3
// crest lines (ridges_baseline.h), on clean and noisy meshes.
//
// Usage: quality_benchmark [key=value ...] [MESH ...]
//   keys: beta, alpha, iterations, roi, saliency, unit, scale, gap, spur, snap (0/1), paper (0/1 symmetric), contrast
//   Without a mesh: the generated irregular cube and capped cylinder, then the contours and colour edges
//   (sphere and torus contours for a perspective camera, painted sphere and bunny00): see
//   run_contours_and_colour_edges().
//   --contours-colours: run those also after the given meshes; --no-contours-colours: never;
//   --contours-colours-only: only those; --bunny=PATH: the bunny (default FEATURE_LINES_DATA_DIR/meshes/bunny00.off).
//   --cad=DIR: only the CAD-exact cases written by cad_cases.py into DIR (truth: the solids' creases).
//   --no-ridges: no Ridges_3 column; --seed=N: the vertex noise drawn with seed N (default 1).
#include "cad_case_files.h"
#include "cad_meshes.h"
#include "quality_metrics.h"
#include "ridges_baseline.h"

#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#ifndef FEATURE_LINES_DATA_DIR
#define FEATURE_LINES_DATA_DIR "" // set by CMake to the folder of CGAL's data set
#endif

typedef CGAL::Surface_mesh<quality::Point> Mesh;
namespace FL = CGAL::Feature_lines;

namespace {

const double sigmas[] = {0., 0.1, 0.2, 0.4};
const double angles[] = {20., 30., 45., 60.};
// Ridges_3 lines kept: strength >= fraction x the strongest line of the mesh (ridges_baseline.h).
const double strength_fractions[] = {0., 0.05, 0.1, 0.2};
std::map<std::string, double> knobs;
bool with_ridges = true; // --no-ridges: skip the Ridges_3 rows (quicker comparisons of our settings)
std::uint32_t noise_seed = 1; // --seed=N: another draw of the vertex noise (the tables are made with 1)

double knob(const std::string& key, double fallback) { return knobs.count(key) ? knobs[key] : fallback; }

// Our detector with the default parameters (or the key=value overrides); `with_measure` adds the
// measure and its input (camera, colours) to the named parameters.
template <class With_measure>
quality::Polylines ours(const Mesh& m, With_measure with_measure)
{
  const FL::internal::Canyon_parameters c;
  const FL::internal::Valley_options v;
  std::vector<std::vector<quality::Point> > lines;
  auto np = FL::parameters::beta(knob("beta", c.beta))
                .alpha(knob("alpha", c.alpha))
                .gamma(knob("gamma", c.gamma))
                .epsilon(knob("epsilon", c.epsilon))
                .time_step(knob("dt", c.time_step))
                .number_of_iterations(unsigned(knob("iterations", FL::internal::default_number_of_iterations)))
                .roi_threshold(knob("roi", -1.)) // negative: automatic
                .saliency_threshold(knob("saliency", v.saliency_threshold))
                .edge_length_unit(knob("unit", FL::default_edge_length_unit))
                .gap_bridging(knob("gap", v.gap_bridging))
                .spur_length(knob("spur", v.spur_length))
                .snap_to_vertices(knob("snap", v.snap_to_vertices) != 0)
                .refinement(knob("refine", 0.01))
                .discretization(knob("symmetric", 0) != 0 ? FL::Smoothing_discretization::SYMMETRIC
                                                           : FL::Smoothing_discretization::PAPER);
  auto detect = [&](const auto& p) { // `contrast` given: overrides the default of detect_feature_lines
    if(knobs.count("contrast"))
      FL::detect_feature_lines(m, std::back_inserter(lines), p.contrast_threshold(knobs["contrast"]));
    else
      FL::detect_feature_lines(m, std::back_inserter(lines), p);
  };
  if(knobs.count("scale"))
    detect(with_measure(np).measure_scale(knobs["scale"]));
  else
    detect(with_measure(np));
  return lines;
}

quality::Polylines ours(const Mesh& m)
{
  const FL::Measure measure = FL::Measure(int(knob("measure", int(FL::Measure::NORMALS))));
  return ours(m, [&](const auto& np) { return np.measure(measure); });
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

// ridges_row() in a child process, whose F1 comes back through a pipe: CGAL 5.5's Ridges_3 can crash
// on noisy meshes (a segmentation fault on the noisy uniform drafted boss), which then scores 0.
double ridges_row_apart(const Mesh& noisy, const quality::Polylines& t, const quality::Protocol& pr, std::size_t n_truth)
{
  int fd[2];
  if(pipe(fd) != 0) return ridges_row(noisy, t, pr, n_truth);
  std::fflush(stdout);
  const pid_t child = fork();
  if(child == 0) {
    close(fd[0]);
    const double f1 = ridges_row(noisy, t, pr, n_truth);
    std::fflush(stdout);
    const ssize_t written = write(fd[1], &f1, sizeof f1);
    _exit(written == ssize_t(sizeof f1) ? 0 : 1);
  }
  close(fd[1]);
  double f1 = 0.;
  const bool read_back = child > 0 && read(fd[0], &f1, sizeof f1) == ssize_t(sizeof f1);
  close(fd[0]);
  int status = 0;
  if(child > 0) waitpid(child, &status, 0);
  if(!read_back) {
    std::printf("  CGAL Ridges_3 crashed (%s), scored 0\n", child > 0 && WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : "no result");
    return 0.;
  }
  return f1;
}

struct Row { double ours = 0., baseline = 0., ridges = 0., lines_per_chain = 0.; };

// One case: the clean mesh and its true crease chains, at every noise level; a row each.
std::vector<Row> run_case(const std::string& name, const Mesh& clean, const quality::Vertex_chains& chains,
                          const std::vector<double>& sharp_angles)
{
  const quality::Protocol pr{quality::bbox_diagonal(clean)};
  std::vector<Row> rows;
  for(double sigma : sigmas) {
    Mesh noisy = clean;
    if(sigma > 0.) quality::add_gaussian_noise(noisy, sigma, noise_seed);
    const quality::Polylines t = quality::carry_polylines(chains, noisy);
    double best = 0., best_angle = 0.;
    for(double angle : sharp_angles) {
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
                chains.size(), s.fragmentation, best_angle, best, secs);
    const double ridges = with_ridges ? ridges_row_apart(noisy, t, pr, chains.size()) : 0.;
    rows.push_back({s.f1, best, ridges, chains.empty() ? 0. : double(s.predicted_polylines) / double(chains.size())});
  }
  return rows;
}

// A case whose truth is the detector's own rule: the chains of edges above the gap of the angle histogram.
void run_mesh(const std::string& name, const Mesh& clean)
{
  const std::vector<Row> rows =
      run_case(name, clean, quality::crease_ground_truth(clean).chains, std::vector<double>(std::begin(angles), std::end(angles)));
  for(std::size_t k = 0; k < rows.size(); ++k) {
    auto& tt = totals[sigmas[k]];
    tt.ours += rows[k].ours; tt.baseline += rows[k].baseline; tt.ridges += rows[k].ridges; tt.n++;
  }
}

// The CAD-exact cases of cad_cases.py in `directory`, then the means of each meshing and noise level.
// detect_sharp_edges also gets the low angles of these solids' creases.
int run_cad_cases(const std::string& directory)
{
  typedef cad_case_files::Cad_case<Mesh> Case;
  std::vector<Case> cases;
  try { cases = cad_case_files::read_cases<Mesh>(directory); }
  catch(const std::exception& e) { std::cerr << "quality_benchmark: " << e.what() << "\n"; return 1; }
  if(cases.empty()) { std::cerr << "quality_benchmark: no *.creases in " << directory << "\n"; return 1; }
  const std::vector<double> cad_angles = {10., 15., 20., 30., 45., 60.};
  std::map<std::string, std::vector<std::vector<Row> > > by_meshing;
  for(const Case& c : cases) by_meshing[c.meshing].push_back(run_case(c.name + "-" + c.meshing, c.mesh, c.truth, cad_angles));
  std::printf("\nCAD-exact means over %zu solids: meshing, noise | F1 ours, best detect_sharp_edges, best Ridges_3 | "
              "lines per true chain (ours): median, max\n", by_meshing.begin()->second.size());
  for(const auto& [meshing, solids] : by_meshing)
    for(std::size_t k = 0; k < std::size(sigmas); ++k) {
      Row mean;
      std::vector<double> lines;
      for(const auto& rows : solids) {
        mean.ours += rows[k].ours / double(solids.size());
        mean.baseline += rows[k].baseline / double(solids.size());
        mean.ridges += rows[k].ridges / double(solids.size());
        lines.push_back(rows[k].lines_per_chain);
      }
      std::sort(lines.begin(), lines.end());
      std::printf("%-8s %4.2f | %5.3f %5.3f %5.3f | %5.2f %5.2f\n", meshing.c_str(), sigmas[k], mean.ours, mean.baseline,
                  mean.ridges, lines[lines.size() / 2], lines.back());
    }
  return 0;
}

// ---------------------------------------------------------------------------------------------
// Contours and colour edges (issue 5): no crease, so no detect_sharp_edges or Ridges_3 row.

const double contour_delta = FL::internal::default_contour_threshold();  // cos(3 pi / 8), the default of (5.1)

// A closed circle of `n` segments: centre c, unit normal a, radius r.
quality::Polyline circle(const quality::Point& c, const quality::Vector& a, double r, std::size_t n = 2048)
{
  const quality::Vector helper = std::abs(a.x()) < 0.9 ? quality::Vector(1, 0, 0) : quality::Vector(0, 1, 0);
  quality::Vector e1 = CGAL::cross_product(a, helper);
  e1 = e1 / std::sqrt(e1.squared_length());
  const quality::Vector e2 = CGAL::cross_product(a, e1);
  quality::Polyline p;
  for(std::size_t i = 0; i < n; ++i) {
    const double t = 2. * CGAL_PI * double(i) / double(n);
    p.push_back(c + r * std::cos(t) * e1 + r * std::sin(t) * e2);
  }
  p.push_back(p.front());
  return p;
}

// On the sphere (centre o, radius r) seen from camera cam: the circle where n.(cam - p)/|cam - p| = s.
// With theta the angle of p - o to cam - o (distance d): (d cos theta - r) / sqrt(d^2 - 2 d r cos theta + r^2) = s,
// increasing in cos theta from -1 to 1; solved by bisection. s = 0 gives cos theta = r / d (tangency of the view cone).
quality::Polyline sphere_view_circle(const quality::Point& o, double r, const quality::Point& cam, double s)
{
  const quality::Vector axis = cam - o;
  const double d = std::sqrt(axis.squared_length());
  auto g = [&](double c) { return (d * c - r) / std::sqrt(d * d - 2. * d * r * c + r * r); };
  double lo = -1., hi = 1.;
  for(int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < s ? lo : hi) = mid;
  }
  const double c = 0.5 * (lo + hi);
  return circle(o + r * c * (axis / d), axis / d, r * std::sqrt(1. - c * c));
}

// The curves f(u, w) = 0 of a doubly periodic parametric surface: f on an nu x nw grid over
// [0, 2pi)^2, zero crossings on the grid edges (linear interpolation of the parameters, mapped
// back onto the surface), joined cell by cell (marching squares, saddles split by the cell
// centre's value) and chained into polylines by quality::chain_edges.
template <class F, class Surface>
quality::Polylines periodic_zero_set(F f, Surface surface, std::size_t nu, std::size_t nw)
{
  const double du = 2. * CGAL_PI / double(nu), dw = 2. * CGAL_PI / double(nw);
  std::vector<double> v(nu * nw);
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nw; ++j) v[i * nw + j] = f(du * double(i), dw * double(j));
  auto at = [&](std::size_t i, std::size_t j) { return v[(i % nu) * nw + (j % nw)]; };
  std::map<std::size_t, std::size_t> id_of;  // grid edge (2 * vertex + direction) -> crossing index
  std::vector<quality::Point> points;
  // The crossing on the grid edge from (i, j) along u (dir 0) or w (dir 1), or -1.
  auto crossing = [&](std::size_t i, std::size_t j, int dir) -> long {
    const std::size_t i2 = dir == 0 ? i + 1 : i, j2 = dir == 0 ? j : j + 1;
    const double a = at(i, j), b = at(i2, j2);
    if((a >= 0.) == (b >= 0.)) return -1;
    const std::size_t key = 2 * ((i % nu) * nw + (j % nw)) + std::size_t(dir);
    const auto it = id_of.find(key);
    if(it != id_of.end()) return long(it->second);
    const double t = a / (a - b);
    points.push_back(surface(du * (double(i) + (dir == 0 ? t : 0.)), dw * (double(j) + (dir == 1 ? t : 0.))));
    id_of[key] = points.size() - 1;
    return long(points.size() - 1);
  };
  std::vector<quality::Vertex_pair> segments;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nw; ++j) {
      // corners a (i,j), b (i+1,j), c (i+1,j+1), d (i,j+1); edges e0 = ab, e1 = bc, e2 = dc, e3 = ad
      const long e[4] = {crossing(i, j, 0), crossing(i + 1, j, 1), crossing(i, j + 1, 0), crossing(i, j, 1)};
      std::vector<long> cut;
      for(long x : e)
        if(x >= 0) cut.push_back(x);
      if(cut.size() == 2) segments.emplace_back(std::size_t(cut[0]), std::size_t(cut[1]));
      else if(cut.size() == 4) {
        const double centre = f(du * (double(i) + 0.5), dw * (double(j) + 0.5));
        if((centre >= 0.) == (at(i, j) >= 0.)) {  // a and c joined through the centre: cut off b and d
          segments.emplace_back(std::size_t(e[0]), std::size_t(e[1]));
          segments.emplace_back(std::size_t(e[2]), std::size_t(e[3]));
        } else {
          segments.emplace_back(std::size_t(e[0]), std::size_t(e[3]));
          segments.emplace_back(std::size_t(e[1]), std::size_t(e[2]));
        }
      }
    }
  quality::Polylines out;
  for(const quality::Vertex_chain& c : quality::chain_edges(segments, points.size())) {
    quality::Polyline p;
    for(std::size_t k : c) p.push_back(points[k]);
    out.push_back(p);
  }
  return out;
}

// Camera-facing test n(p).(cam - p) / |cam - p| - s on the torus of radii R, r around z (the
// parametrisation of test_meshes::torus), its zero set on a 2880 x 1440 grid.
quality::Polylines torus_view_curves(double R, double r, const quality::Point& cam, double s)
{
  auto surface = [=](double u, double w) {
    return quality::Point((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w));
  };
  auto f = [=](double u, double w) {
    const quality::Vector n(std::cos(w) * std::cos(u), std::cos(w) * std::sin(u), std::sin(w));
    const quality::Vector v = cam - surface(u, w);
    return (n * v) / std::sqrt(v.squared_length()) - s;
  };
  return periodic_zero_set(f, surface, 2880, 1440);
}

quality::Polylines concatenate(quality::Polylines a, const quality::Polylines& b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Mesh::Property_map<Mesh::Vertex_index, CGAL::IO::Color> paint(Mesh& m, const std::function<bool(const quality::Point&)>& red)
{
  auto colour = m.add_property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
  for(auto v : m.vertices()) colour[v] = red(m.point(v)) ? CGAL::IO::Color(255, 0, 0) : CGAL::IO::Color(255, 255, 255);
  return colour;
}

void print_row(const std::string& name, const Mesh& m, const std::string& setting, const quality::Polylines& pred,
               const quality::Polylines& truth, double secs, const char* label = nullptr)
{
  const quality::Protocol pr{quality::bbox_diagonal(m)};
  const quality::Scores s = quality::score(pred, truth, pr.tau(), pr.step());
  const quality::Scores fine = quality::score(pred, truth, pr.tau_fine(), pr.step());
  if(label == nullptr)
    std::printf("%-16s %6zu %-40s | %5.3f %5.3f %5.3f | %5.3f | %6.2f%% | %4zu/%-3zu %5.2f | %6.2fs\n", name.c_str(),
                std::size_t(num_vertices(m)), setting.c_str(), s.precision, s.recall, s.f1, fine.f1,
                100. * s.chamfer / pr.diagonal, s.predicted_polylines, truth.size(), s.fragmentation, secs);
  else
    std::printf("%-16s %6s %-40s | %5.3f %5.3f %5.3f | %5.3f | %6.2f%% | %4zu/%-3zu %5.2f |\n", "", "", label,
                s.precision, s.recall, s.f1, fine.f1, 100. * s.chamfer / pr.diagonal, s.predicted_polylines,
                truth.size(), s.fragmentation);
}

void run_contours_and_colour_edges(const std::string& bunny_path)
{
  std::printf("\nContours (Measure::CONTOUR and CONTOUR_BAND, camera_position) and colour edges (Measure::LIGHTNESS, vertex_color_map),\n"
              "default parameters; chamfer in %% of the bbox diagonal; no crease baselines apply\n");
  std::printf("%-16s %6s %-40s | %5s %5s %5s | %5s | %7s | %8s %5s | %7s\n", "case", "|V|", "setting", "P", "R", "F1",
              "F1.5%", "chamfer", "lines/GT", "frag", "time");
  auto timed = [](auto&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    quality::Polylines p = f();
    return std::make_pair(p, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  };

  // (1) Contours for a perspective camera: CONTOUR against the contour generator, then the paper's (5.1)
  // (CONTOUR_BAND) against it and, as a diagnostic, against the borders of its band.
  auto contour_rows = [&](const std::string& name, const Mesh& m, const std::string& setting, const quality::Point& cam,
                          const quality::Polylines& truth, const quality::Polylines& band) {
    auto run = [&](FL::Measure measure) {
      return timed([&] { return ours(m, [&](const auto& np) { return np.measure(measure).camera_position(cam); }); });
    };
    const auto [pred, secs] = run(FL::Measure::CONTOUR);
    print_row(name, m, setting, pred, truth, secs);
    const auto [pred_band, secs_band] = run(FL::Measure::CONTOUR_BAND);
    print_row("", m, "", pred_band, truth, 0., "CONTOUR_BAND (5.1), vs the contour");
    print_row("", m, "", pred_band, band, 0., "CONTOUR_BAND vs band edges |n.v| = .383");
  };
  for(auto [level, sigma] : {std::make_pair(3, 0.), std::make_pair(5, 0.), std::make_pair(5, 0.2)}) {
    Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(level));
    if(sigma > 0) quality::add_gaussian_noise(m, sigma, noise_seed);
    const quality::Point cam(0., -3.2, 2.4), o(0., 0., 0.);  // 4 radii from the centre
    const std::string noise = sigma > 0 ? ", noise .2" : "";
    contour_rows("sphere contour", m, "icosphere " + std::to_string(level) + noise + ", camera (0,-3.2,2.4)", cam,
                 {sphere_view_circle(o, 1., cam, 0.)},
                 {sphere_view_circle(o, 1., cam, contour_delta), sphere_view_circle(o, 1., cam, -contour_delta)});
  }
  {
    const double R = 1., r = 0.4;
    const Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::torus(192, 96, R, r));
    const quality::Point cam(0.5, -3., 2.);
    contour_rows("torus contour", m, "192x96, R 1 r .4, camera (.5,-3,2)", cam, torus_view_curves(R, r, cam, 0.),
                 concatenate(torus_view_curves(R, r, cam, contour_delta), torus_view_curves(R, r, cam, -contour_delta)));
  }

  // (2) Painted colour boundaries: red (L* 53.2) against white (L* 100).
  {
    Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(5));
    const auto colour = paint(m, [](const quality::Point& p) { return p.z() > 0.3; });
    const quality::Polylines truth{circle(quality::Point(0., 0., 0.3), quality::Vector(0., 0., 1.), std::sqrt(1. - 0.09))};
    const auto [pred, secs] = timed([&] {
      return ours(m, [&](const auto& np) { return np.measure(FL::Measure::LIGHTNESS).vertex_color_map(colour); });
    });
    print_row("sphere colour", m, "icosphere 5, red above z = 0.3", pred, truth, secs);
  }
  {
    Mesh m;
    if(!CGAL::IO::read_polygon_mesh(bunny_path, m) || !CGAL::is_triangle_mesh(m)) {
      std::printf("bunny colour: cannot read %s (pass --bunny=PATH); row skipped\n", bunny_path.c_str());
      return;
    }
    const CGAL::Bbox_3 b = quality::bbox(m);
    const quality::Point c(0.5 * (b.xmin() + b.xmax()), 0.5 * (b.ymin() + b.ymax()), 0.5 * (b.zmin() + b.zmax()));
    const quality::Vector n(1., 1., 1.);
    const auto colour = paint(m, [&](const quality::Point& p) { return (p - c) * n > 0.; });
    quality::Polylines truth;
    CGAL::Polygon_mesh_slicer<Mesh, quality::K> slicer(m);
    slicer(quality::K::Plane_3(c, n), std::back_inserter(truth));
    const auto [pred, secs] = timed([&] {
      return ours(m, [&](const auto& np) { return np.measure(FL::Measure::LIGHTNESS).vertex_color_map(colour); });
    });
    print_row("bunny00 colour", m, "red where (p - bbox centre).(1,1,1) > 0", pred, truth, secs);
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
  // Contours and colour edges: by default after the generated crease cases (no mesh given).
  int contours_colours = -1;  // -1: when no mesh is given, 0: never, 1: always
  bool creases = true;
  std::string cad_directory; // --cad=DIR: only the CAD-exact cases of cad_cases.py in DIR
  std::string bunny = std::string(FEATURE_LINES_DATA_DIR).empty() ? std::string("data/meshes/bunny00.off")
                                                                  : std::string(FEATURE_LINES_DATA_DIR) + "/meshes/bunny00.off";
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--contours-colours") { contours_colours = 1; continue; }
    if(a == "--no-contours-colours") { contours_colours = 0; continue; }
    if(a == "--contours-colours-only") { contours_colours = 1; creases = false; continue; }
    if(a.rfind("--bunny=", 0) == 0) { bunny = a.substr(8); continue; }
    if(a == "--no-ridges") { with_ridges = false; continue; }
    if(a.rfind("--seed=", 0) == 0) { noise_seed = std::uint32_t(std::stoul(a.substr(7))); continue; }
    if(a.rfind("--cad=", 0) == 0) { cad_directory = a.substr(6); continue; }
    const std::size_t eq = a.find('=');
    if(eq != std::string::npos) knobs[a.substr(0, eq)] = std::stod(a.substr(eq + 1));
    else paths.push_back(a);
  }
  if(!cad_directory.empty()) {
    std::printf("%-16s %6s %5s | %5s %5s %5s | %5s | %8s %5s | %14s | %7s\n", "case", "|V|", "noise", "P", "R", "F1",
                "F1.5%", "lines/GT", "frag", "best sharp F1", "time");
    return run_cad_cases(cad_directory);
  }
  const bool run_contours_colours = contours_colours == 1 || (contours_colours == -1 && paths.empty());
  if(!creases) {
    run_contours_and_colour_edges(bunny);
    return 0;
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
  if(run_contours_colours) run_contours_and_colour_edges(bunny);
  return 0;
}
