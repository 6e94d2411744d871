// feature_lines: the command-line tool of the package.
//
//   feature_lines INPUT [-o OUT.polylines.txt|OUT.obj|OUT.ply|OUT.vtk] [--measure normals|mean|gaussian|contour|contour-band|view|lightness|scalar:NAME]
//                 [--camera X,Y,Z] [--alpha A] [--beta B] [--gamma G] [--epsilon E] [--time-step T]
//                 [--iterations N] [--roi R] [--saliency S] [--refinement F] [--canyon-out MESH.ply|MESH.vtk]
//                 [--svg OUT.svg] [--svg-style shaded|outline|none] [--up X,Y,Z] [--loop N]
//                 [--contrast K] [--sharp-edge-angle DEG] [--quiet] [--record]
//   feature_lines --batch LIST|DIR --out-dir D [--format polylines|obj|ply|vtk] [--jobs N] [...] (batch.h)
//
// Reads any mesh CGAL::IO::read_polygon_mesh reads (OFF, OBJ, PLY, STL, ...), triangulates polygon
// faces, detects the feature lines and writes them in the format of the extension of -o (IO::write_lines():
// CGAL's polylines text, OBJ, PLY or VTK lines); --svg also draws the
// visible lines over the shaded mesh, seen from --camera (default: IO::automatic_svg_camera()), which
// is also the camera of the view-dependent measures.
#include <CGAL/Feature_lines/IO/lines.h>
#include <CGAL/Feature_lines/IO/mesh_file_check.h>
#include <CGAL/Feature_lines/IO/svg.h>
#include <CGAL/Feature_lines/detect_feature_lines.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "batch.h"
#include "run_record.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace FL = CGAL::Feature_lines;

namespace {

struct Usage_error : std::runtime_error { using std::runtime_error::runtime_error; };

const char* usage =
    "usage: feature_lines INPUT [-o OUT.polylines.txt|OUT.obj|OUT.ply|OUT.vtk] [--measure normals|mean|gaussian|contour|contour-band|view|lightness|scalar:NAME]\n"
    "                     [--camera X,Y,Z] [--alpha A] [--beta B] [--gamma G] [--epsilon E] [--time-step T]\n"
    "                     [--iterations N] [--roi R] [--saliency S] [--refinement F] [--canyon-out MESH.ply|MESH.vtk]\n"
    "                     [--svg OUT.svg] [--svg-style shaded|outline|none] [--up X,Y,Z] [--loop N]\n"
    "                     [--contrast K] [--sharp-edge-angle DEG] [--quiet]\n"
    "  -o: the lines, in the format of the extension (default INPUT's name .polylines.txt)\n"
    "  --canyon-out: the mesh with z per vertex (PLY: quality, canyon and a white-to-red colour; VTK: scalars canyon)\n"
    "  --measure: u0 (default normals); --refinement: internal subdivision to a mean edge of at most F x bbox diagonal (0: off)\n"
    "  --contrast, --sharp-edge-angle: the contrast filter on noisy meshes and the lines on input edges of clean coarse\n"
    "    meshes (defaults 1 and -1, automatic: from the angle histogram, with the normals measure; 0 otherwise; 0: off)\n"
    "  --roi: the ROI threshold of z (default -1, automatic: 0.15, raised on fine noisy input; see detect_feature_lines)\n"
    "  --svg: line drawing of the visible lines for --camera (default: an oblique view of the bounding box)\n"
    "  --loop: N steps of Loop subdivision of the input first (4^N times the faces)\n"
    "  --record: print the run's record, one JSON line, to stdout instead of the summary (ok or failed)\n";

struct Options
{
  std::string input, output, measure = "normals", canyon_out, svg;
  FL::IO::Svg_mesh_style svg_style = FL::IO::Svg_mesh_style::SHADED;
  std::optional<K::Point_3> camera;
  K::Point_3 up = K::Point_3(0, 0, 1); // the direction that is up in the SVG drawing
  std::map<std::string, double> numbers; // --alpha etc.
  bool quiet = false;
};

double parse_number(const std::string& option, const std::string& text)
{
  std::size_t used = 0;
  double x = 0.;
  try { x = std::stod(text, &used); } catch(const std::exception&) { used = 0; }
  if(used != text.size() || text.empty()) throw Usage_error("option " + option + " expects a number, got '" + text + "'");
  return x;
}

K::Point_3 parse_point(const std::string& option, const std::string& text)
{
  std::stringstream ss(text);
  std::string a, b, c, rest;
  if(!std::getline(ss, a, ',') || !std::getline(ss, b, ',') || !std::getline(ss, c, ',') || std::getline(ss, rest))
    throw Usage_error("option " + option + " expects X,Y,Z, got '" + text + "'");
  return K::Point_3(parse_number(option, a), parse_number(option, b), parse_number(option, c));
}

// An output whose extension names no format is a usage error before any work.
void check_output_extensions(const Options& o)
{
  try {
    FL::IO::lines_format(o.output);
  } catch(const std::invalid_argument& e) {
    throw Usage_error(e.what());
  }
  const std::string ext = o.canyon_out.substr(o.canyon_out.find_last_of('.') + 1);
  if(!o.canyon_out.empty() && ext != "ply" && ext != "PLY" && ext != "vtk" && ext != "VTK")
    throw Usage_error("--canyon-out expects a .ply or .vtk file, got '" + o.canyon_out + "'");
}

Options parse(int argc, char** argv)
{
  Options o;
  const std::map<std::string, std::string> numeric = {
      {"--alpha", "alpha"}, {"--beta", "beta"}, {"--gamma", "gamma"}, {"--epsilon", "epsilon"},
      {"--time-step", "time_step"}, {"--iterations", "iterations"}, {"--roi", "roi"}, {"--saliency", "saliency"},
      {"--refinement", "refinement"}, {"--loop", "loop"}, {"--contrast", "contrast"},
      {"--sharp-edge-angle", "sharp_edge_angle"}};
  const std::map<std::string, FL::IO::Svg_mesh_style> styles = {
      {"shaded", FL::IO::Svg_mesh_style::SHADED}, {"outline", FL::IO::Svg_mesh_style::OUTLINE}, {"none", FL::IO::Svg_mesh_style::NONE}};
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) throw Usage_error("option " + a + " expects a value");
      return argv[++i];
    };
    if(a == "-o" || a == "--output") o.output = value();
    else if(a == "--measure") o.measure = value();
    else if(a == "--camera") o.camera = parse_point(a, value());
    else if(a == "--up") {
      o.up = parse_point(a, value());
      if(o.up == CGAL::ORIGIN) throw Usage_error("--up expects a non-zero direction");
    }
    else if(a == "--canyon-out") o.canyon_out = value();
    else if(a == "--svg") o.svg = value();
    else if(a == "--svg-style") {
      const std::string style = value();
      if(!styles.count(style)) throw Usage_error("--svg-style expects shaded, outline or none, got '" + style + "'");
      o.svg_style = styles.at(style);
    }
    else if(a == "--quiet" || a == "-q") o.quiet = true;
    else if(a == "--record") continue; // main() reads it first: a usage error has its record too
    else if(a == "-h" || a == "--help") { std::cout << usage << batch::usage; std::exit(0); }
    else if(numeric.count(a)) o.numbers[numeric.at(a)] = parse_number(a, value());
    else if(!a.empty() && a[0] == '-') throw Usage_error("unknown option " + a);
    else if(o.input.empty()) o.input = a;
    else throw Usage_error("more than one input file: '" + o.input + "' and '" + a + "'");
  }
  if(o.input.empty()) throw Usage_error("no input file");
  if(o.numbers.count("iterations")) {
    const double n = o.numbers["iterations"];
    if(!(n >= 0 && n <= 1e6 && n == std::floor(n))) throw Usage_error("--iterations expects a non-negative integer");
  }
  if(o.numbers.count("loop")) {
    const double n = o.numbers["loop"];
    if(!(n >= 0 && n <= 6 && n == std::floor(n))) throw Usage_error("--loop expects an integer from 0 to 6");
  }
  const std::string m = o.measure;
  if(m != "normals" && m != "mean" && m != "gaussian" && m != "contour" && m != "contour-band" && m != "view" && m != "lightness" && m.rfind("scalar:", 0) != 0)
    throw Usage_error("unknown measure '" + m + "'");
  if(o.output.empty()) {
    std::string stem = o.input.substr(o.input.find_last_of("/\\") + 1);
    stem = stem.substr(0, stem.find_last_of('.'));
    o.output = stem + ".polylines.txt";
  }
  check_output_extensions(o);
  return o;
}

Mesh read_mesh(const std::string& path)
{
  Mesh mesh;
  const std::string ext = path.substr(path.find_last_of('.') + 1);
  std::ifstream probe(path);
  if(!probe) throw std::runtime_error("cannot open '" + path + "'");
  // Counts and list lengths against the file size, before CGAL's readers allocate what they announce.
  std::string problem;
  if(!FL::IO::check_mesh_file(path, problem)) throw std::runtime_error("'" + path + "': " + problem);
  // The stream overload of read_PLY is Surface_mesh's own: it keeps vertex colours ("v:color") and
  // other vertex properties (for --measure scalar:NAME); the file-name overload is the generic one.
  std::ifstream ply(path, std::ios::binary);
  const bool is_ply = ext == "ply" || ext == "PLY";
  const bool ok = is_ply ? CGAL::IO::read_PLY(ply, mesh) : CGAL::IO::read_polygon_mesh(path, mesh);
  if(!ok) throw std::runtime_error("cannot read a polygon mesh from '" + path + "' (unknown format or invalid mesh)");
  if(mesh.number_of_faces() == 0) throw std::runtime_error("'" + path + "' has no faces");
  if(!CGAL::is_triangle_mesh(mesh) && !CGAL::Polygon_mesh_processing::triangulate_faces(mesh))
    throw std::runtime_error("'" + path + "' has polygon faces that could not be triangulated");
  return mesh;
}

// z as legacy VTK polygonal data with the point scalars "canyon", which ParaView colours by.
bool write_canyon_VTK(std::ostream& os, const Mesh& mesh, Mesh::Property_map<Vertex, double> z)
{
  std::map<Vertex, std::size_t> index;
  for(Vertex v : mesh.vertices()) index.emplace(v, index.size());
  os.precision(17);
  os << "# vtk DataFile Version 3.0\ncanyon function z\nASCII\nDATASET POLYDATA\nPOINTS " << index.size() << " double\n";
  for(Vertex v : mesh.vertices()) os << mesh.point(v) << "\n";
  os << "POLYGONS " << mesh.number_of_faces() << " " << 4 * mesh.number_of_faces() << "\n";
  for(auto f : mesh.faces()) {
    os << 3;
    for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) os << " " << index.at(v);
    os << "\n";
  }
  os << "POINT_DATA " << index.size() << "\nSCALARS canyon float 1\nLOOKUP_TABLE default\n";
  for(Vertex v : mesh.vertices()) os << float(z[v]) << "\n";
  return bool(os);
}

// z per vertex: a PLY with the vertex properties quality (MeshLab's colour by quality) and canyon, and
// a white (1) to red (0) colour ramp; or a legacy VTK file with the point scalars canyon (ParaView).
void write_canyon_mesh(const Mesh& mesh, Mesh::Property_map<Vertex, double> z, const std::string& path)
{
  const std::string ext = path.substr(path.find_last_of('.') + 1);
  std::ofstream os(path, std::ios::binary);
  if(ext == "vtk" || ext == "VTK") {
    if(!os || !write_canyon_VTK(os, mesh, z) || !os.flush()) throw std::runtime_error("cannot write '" + path + "'");
    return;
  }
  Mesh out = mesh;
  auto color = out.add_property_map<Vertex, CGAL::IO::Color>("v:color").first;
  auto quality = out.add_property_map<Vertex, float>("v:quality").first;
  auto canyon = out.add_property_map<Vertex, float>("v:canyon").first;
  for(Vertex v : out.vertices()) {
    const double t = std::clamp(z[v], 0., 1.);
    const auto g = static_cast<unsigned char>(255 * t);
    color[v] = CGAL::IO::Color(255, g, g);
    quality[v] = canyon[v] = float(z[v]);
  }
  if(!os || !CGAL::IO::write_PLY(os, out) || !os.flush()) throw std::runtime_error("cannot write '" + path + "'");
}

template <class NP>
std::vector<std::vector<K::Point_3> > detect(const Mesh& mesh, const Options& o, const NP& np)
{
  std::vector<std::vector<K::Point_3> > lines;
  if(o.measure.rfind("scalar:", 0) == 0) {
    const std::string name = o.measure.substr(7);
    auto d = mesh.property_map<Vertex, double>("v:" + name);
    auto f = mesh.property_map<Vertex, float>("v:" + name);
    if(d.second) FL::detect_feature_lines(mesh, std::back_inserter(lines), np.vertex_measure_map(d.first));
    else if(f.second) FL::detect_feature_lines(mesh, std::back_inserter(lines), np.vertex_measure_map(f.first));
    else throw std::runtime_error("the input has no floating-point vertex property '" + name + "'");
    return lines;
  }
  const std::map<std::string, FL::Measure> measures = {{"normals", FL::Measure::NORMALS}, {"mean", FL::Measure::MEAN_CURVATURE},
      {"gaussian", FL::Measure::GAUSSIAN_CURVATURE}, {"contour", FL::Measure::CONTOUR},
      {"contour-band", FL::Measure::CONTOUR_BAND},
      {"view", FL::Measure::VIEW_ALIGNMENT}, {"lightness", FL::Measure::LIGHTNESS}};
  const FL::Measure m = measures.at(o.measure);
  if(m == FL::Measure::LIGHTNESS) {
    auto colors = mesh.property_map<Vertex, CGAL::IO::Color>("v:color");
    if(!colors.second) throw std::runtime_error("the lightness measure needs vertex colours (PLY or COFF input)");
    FL::detect_feature_lines(mesh, std::back_inserter(lines), np.measure(m).vertex_color_map(colors.first));
  } else {
    FL::detect_feature_lines(mesh, std::back_inserter(lines), np.measure(m));
  }
  return lines;
}

// The regime detect_feature_lines() gives the mesh (its input analysis, run again for the record; a
// non-manifold mesh that cannot be refined is then processed as fine).
std::string regime_name(const Mesh& mesh, double refinement, double sharp_edge_angle)
{
  const FL::internal::Discrete_geometry<Mesh> g(mesh, get(CGAL::vertex_point, mesh));
  if(g.number_of_faces() == 0) return "empty";
  const FL::internal::Mesh_statistics<FL::internal::Surface_geometry> statistics(g);
  return FL::internal::regime_name(FL::internal::analyze_input(statistics, {refinement, sharp_edge_angle}).regime);
}

// In the format of the extension; IO::write_lines() writes a temporary file first and renames it, so
// that a failure leaves no partial output behind.
void write_lines(const std::vector<std::vector<K::Point_3> >& lines, const std::string& path)
{
  if(!FL::IO::write_lines(path, lines)) throw std::runtime_error("cannot write '" + path + "'");
}

// The camera of the SVG drawing and of the view-dependent measures when --camera is not given.
K::Point_3 default_camera(const Mesh& mesh, const K::Point_3& up)
{
  const auto c = FL::IO::automatic_svg_camera(CGAL::Polygon_mesh_processing::bbox(mesh), {{up.x(), up.y(), up.z()}});
  return K::Point_3(c[0], c[1], c[2]);
}

// Opens the temporary file before the detection runs, so that a bad path fails at once and leaves nothing behind.
class Svg_output
{
public:
  explicit Svg_output(const std::string& path) : m_path(path), m_tmp(path + ".tmp")
  {
    if(path.empty()) return;
    m_os.open(m_tmp);
    if(!m_os) throw std::runtime_error("cannot write '" + path + "'");
  }
  ~Svg_output() { if(!m_path.empty() && !m_done) std::remove(m_tmp.c_str()); }
  void write(const Mesh& mesh, const std::vector<std::vector<K::Point_3> >& lines, const K::Point_3& camera,
             const K::Point_3& up, FL::IO::Svg_mesh_style style, const std::string& input)
  {
    if(m_path.empty()) return;
    const auto options = FL::parameters::camera_position(camera).up_direction(up).mesh_style(style).title(
        "feature lines of " + input.substr(input.find_last_of("/\\") + 1));
    // A mesh with vertex colours (PLY, COFF) is drawn in its colours.
    const auto colours = mesh.property_map<Vertex, CGAL::IO::Color>("v:color");
    const bool ok = colours.second ? FL::IO::write_svg(m_os, mesh, lines, options.vertex_color_map(colours.first))
                                   : FL::IO::write_svg(m_os, mesh, lines, options);
    m_os.close();
    if(!ok || !m_os || std::rename(m_tmp.c_str(), m_path.c_str()) != 0) throw std::runtime_error("cannot write '" + m_path + "'");
    m_done = true;
  }

private:
  std::string m_path, m_tmp;
  std::ofstream m_os;
  bool m_done = false;
};

} // namespace

int main(int argc, char** argv)
{
  if(batch::is_batch_run(argc, argv))
    return batch::run_batch(argc, argv, usage, [](const std::vector<std::string>& arguments) {
      std::vector<char*> a;
      for(const std::string& s : arguments) a.push_back(const_cast<char*>(s.c_str()));
      parse(int(a.size()), a.data());
    });
  const bool record = std::any_of(argv + 1, argv + argc, [](const char* a) { return std::string(a) == "--record"; });
  Run_record r;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const Options o = parse(argc, argv);
    r.input = o.input;
    Mesh mesh = read_mesh(o.input);
    r.vertices = mesh.number_of_vertices();
    if(o.numbers.count("loop") && o.numbers.at("loop") > 0)
      CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(int(o.numbers.at("loop"))));
    Svg_output svg(o.svg);
    const K::Point_3 camera = o.camera ? *o.camera : default_camera(mesh, o.up);
    auto z = mesh.add_property_map<Vertex, double>("v:feature_lines_canyon", 1.).first;
    auto number = [&](const char* key, double fallback) { return o.numbers.count(key) ? o.numbers.at(key) : fallback; };
    const FL::internal::Canyon_parameters defaults;
    const FL::internal::Valley_options valley_defaults;
    const bool quiet = o.quiet;
    const bool normals = o.measure == "normals"; // the measure whose defaults of the two filters are not 0
    auto np = FL::parameters::alpha(number("alpha", defaults.alpha))
                  .beta(number("beta", defaults.beta))
                  .gamma(number("gamma", defaults.gamma))
                  .epsilon(number("epsilon", defaults.epsilon))
                  .time_step(number("time_step", defaults.time_step))
                  .number_of_iterations(unsigned(number("iterations", FL::internal::default_number_of_iterations)))
                  .roi_threshold(number("roi", -1.)) // negative: automatic
                  .saliency_threshold(number("saliency", valley_defaults.saliency_threshold))
                  .refinement(number("refinement", 0.01))
                  .contrast_threshold(number("contrast", normals ? FL::internal::default_contrast_threshold : 0.))
                  .sharp_edge_angle(number("sharp_edge_angle", normals ? -1. : 0.)) // -1: automatic
                  .camera_position(camera)
                  .verbose(!quiet)
                  .visitor([quiet](std::size_t k, double change) {
                    if(!quiet) std::cerr << "\riteration " << k << ", max |dz| = " << change << "   " << std::flush;
                    return true;
                  });
    if(record) r.regime = regime_name(mesh, number("refinement", 0.01), number("sharp_edge_angle", normals ? -1. : 0.));
    // z is asked for only when it is written: on clean coarse input the lines do not read it.
    const auto lines = o.canyon_out.empty() ? detect(mesh, o, np) : detect(mesh, o, np.vertex_canyon_map(z));
    if(!quiet) std::cerr << "\n";
    write_lines(lines, o.output);
    if(!o.canyon_out.empty()) write_canyon_mesh(mesh, z, o.canyon_out);
    svg.write(mesh, lines, camera, o.up, o.svg_style, o.input);
    double length = 0.;
    for(const auto& l : lines)
      for(std::size_t i = 1; i < l.size(); ++i) length += std::sqrt(CGAL::squared_distance(l[i - 1], l[i]));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.lines = lines.size();
    r.total_length = length;
    r.ok = true;
    if(!quiet && !record)
      std::cout << o.input << ": " << mesh.number_of_vertices() << " vertices, " << lines.size()
                << " feature lines, total length " << length << ", " << seconds << " s; wrote " << o.output
                << (o.svg.empty() ? "" : " and " + o.svg) << "\n";
    return report(r, record, t0, 0);
  } catch(const Usage_error& e) {
    std::cerr << "feature_lines: " << e.what() << "\n" << usage << batch::usage;
    r.error = e.what();
    return report(r, record, t0, 2);
  } catch(const std::bad_alloc&) {
    r.error = out_of_memory_message();
    std::cerr << "feature_lines: " << r.error << "\n";
    return report(r, record, t0, 1);
  } catch(const std::exception& e) {
    std::cerr << "feature_lines: " << e.what() << "\n";
    r.error = e.what();
    return report(r, record, t0, 1);
  }
}
