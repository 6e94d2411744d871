// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Line drawings of feature lines as SVG: perspective projection for a camera, hidden parts removed
// by occlusion tests against the mesh (CGAL's AABB_tree), over a light shading or silhouette of the mesh.

#ifndef CGAL_FEATURE_LINES_IO_SVG_H
#define CGAL_FEATURE_LINES_IO_SVG_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Feature_lines/named_parameters.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace IO {

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief how `write_svg()` draws the mesh under the feature lines.
 */
enum class Svg_mesh_style
{
  SHADED,  ///< visible triangles filled in light grey (or the vertex colours) with a Lambert shade lit from the camera, and the outline
  OUTLINE, ///< only the visible silhouette and border edges of the mesh, in grey
  NONE     ///< the feature lines alone
};

namespace internal {

// The drawing is computed in double precision, whatever the kernel of the mesh.
typedef CGAL::Simple_cartesian<double> Svg_kernel;
typedef Svg_kernel::Point_3 Point;
typedef Svg_kernel::Vector_3 Vector;

inline double norm(const Vector& v) { return std::sqrt(v.squared_length()); }
inline Vector unit(const Vector& v) { return v / norm(v); }
template <class P> Point to_point(const P& p) { return Point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())); }
template <class V> Vector to_vector(const V& v) { return Vector(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())); }
inline Point centre(const Bbox_3& b)
{
  return Point(0.5 * (b.xmin() + b.xmax()), 0.5 * (b.ymin() + b.ymax()), 0.5 * (b.zmin() + b.zmax()));
}

inline double diagonal(const Bbox_3& b)
{
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
}

// A pinhole camera: image x to the right, image y downwards (SVG), depth along the viewing direction.
class Svg_camera
{
public:
  Svg_camera(const Point& eye, const Point& target, const Vector& up) : m_eye(eye)
  {
    m_forward = unit(target - eye);
    Vector right = cross_product(m_forward, up);
    // Fall back to another up axis when `up` is (nearly) the viewing direction.
    for(const Vector& other : {Vector(0., 1., 0.), Vector(1., 0., 0.)})
      if(norm(right) < 1e-6 * norm(up)) right = cross_product(m_forward, other);
    m_right = unit(right);
    m_up = cross_product(m_right, m_forward);
  }
  const Point& eye() const { return m_eye; }
  double depth(const Point& p) const { return (p - m_eye) * m_forward; }
  std::array<double, 2> project(const Point& p) const
  {
    const Vector d = p - m_eye;
    const double z = d * m_forward;
    return {{(d * m_right) / z, -(d * m_up) / z}};
  }

private:
  Point m_eye;
  Vector m_forward, m_right, m_up;
};

// Maps projected coordinates to pixels so that the mesh fills the width, with a margin.
struct Svg_frame
{
  double x0 = 0., y0 = 0., scale = 1., margin = 8., width = 0., height = 0.;
  std::array<double, 2> pixel(const std::array<double, 2>& q) const
  {
    return {{margin + (q[0] - x0) * scale, margin + (q[1] - y0) * scale}};
  }
};

// Occlusion of points by the faces of the mesh, tested with one segment query per point.
template <class TriangleMesh, class VPM>
class Occlusion_test
{
  typedef typename Kernel_traits<typename boost::property_traits<VPM>::value_type>::Kernel K;
  typedef AABB_face_graph_triangle_primitive<TriangleMesh, VPM> Primitive;
  typedef AABB_tree<AABB_traits<K, Primitive> > Tree;

public:
  Occlusion_test(const TriangleMesh& tm, VPM vpm, const Point& eye, double tolerance)
      : m_tree(faces(tm).first, faces(tm).second, tm, vpm), m_eye(eye), m_tolerance(tolerance)
  {
    m_tree.build(); // here rather than lazily at the first query
  }
  // Visible iff no face crosses the segment from the camera to the point moved `tolerance` towards the camera.
  bool visible(const Point& p) const
  {
    const Vector d = m_eye - p;
    const double length = norm(d);
    if(length <= m_tolerance) return true;
    const Point q = p + (m_tolerance / length) * d;
    const typename K::Segment_3 s(typename K::Point_3(q.x(), q.y(), q.z()), typename K::Point_3(m_eye.x(), m_eye.y(), m_eye.z()));
    return !m_tree.do_intersect(s);
  }

private:
  Tree m_tree;
  Point m_eye;
  double m_tolerance;
};

// Short decimal numbers keep the file small: a tenth of a pixel is invisible.
inline void write_pixel(std::ostream& os, const std::array<double, 2>& q)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1f %.1f", q[0], q[1]);
  os << buffer;
}

// The visible runs of a polyline, sampled at most `spacing` apart; each run keeps the polyline's
// own vertices and its two end samples. Runs of a single sample are dropped (not drawable).
template <class Occlusion>
std::vector<std::vector<Point> > visible_runs(const std::vector<Point>& polyline, const Occlusion& occlusion, double spacing)
{
  std::vector<std::vector<Point> > runs;
  std::vector<Point> run;
  bool last_kept = true; // whether the last visible sample is already in `run`
  Point last = ORIGIN;
  auto visit = [&](const Point& p, bool is_vertex) {
    if(occlusion.visible(p)) {
      if(run.empty() || is_vertex) run.push_back(p), last_kept = true;
      else last = p, last_kept = false;
    } else {
      if(!last_kept) run.push_back(last);
      if(run.size() >= 2) runs.push_back(run);
      run.clear();
      last_kept = true;
    }
  };
  for(std::size_t i = 0; i < polyline.size(); ++i) {
    if(i > 0) {
      const Vector d = polyline[i] - polyline[i - 1];
      const std::size_t n = static_cast<std::size_t>(std::ceil(norm(d) / spacing));
      for(std::size_t k = 1; k < n; ++k) visit(polyline[i - 1] + (double(k) / n) * d, false);
    }
    visit(polyline[i], true);
  }
  if(!last_kept) run.push_back(last);
  if(run.size() >= 2) runs.push_back(run);
  return runs;
}

inline void write_fill_path_start(std::ostream& os, unsigned rgb)
{
  char colour[16];
  std::snprintf(colour, sizeof colour, "#%06x", rgb & 0xffffffu);
  // The stroke of the fill colour closes the hairline seams that anti-aliasing leaves between polygons.
  os << "<path fill=\"" << colour << "\" stroke=\"" << colour << "\" d=\"";
}

// The fill of a face: its base colour (light grey, or the mean vertex colour quantized to 8 levels per
// channel so that faces merge) times a light Lambert factor of one of `levels` shade levels.
inline unsigned shaded_fill(const std::array<double, 3>& base, int level, int levels)
{
  const double light = (150. + (95. * level) / (levels - 1)) / 255.; // light only: the lines stay readable
  unsigned rgb = 0;
  for(int c = 0; c < 3; ++c) {
    const double quantized = (std::floor(std::clamp(base[c], 0., 255.) / 32.) + 0.5) * 32.;
    rgb = (rgb << 8) | unsigned(std::lround((std::min)(255., quantized * light)));
  }
  return rgb;
}

struct No_vertex_colours {};

// Light shading of the visible faces, quantized to a few shade levels and colours. The faces whose centroid
// and corners are all visible cannot overlap each other in the image, so the faces of one fill are merged
// into regions and written as their boundary loops (this keeps the file small). The partly hidden faces, near
// silhouettes, are painted first, back to front, each on its own, and the fully visible regions cover
// their hidden parts.
template <class TriangleMesh, class VPM, class Occlusion, class VertexColorMap>
void write_shading(std::ostream& os, const TriangleMesh& tm, VPM vpm, const Svg_camera& camera, const Svg_frame& frame,
                   const Occlusion& occlusion, VertexColorMap colours)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  const auto vim = get_initialized_vertex_index_map(tm);
  const auto fim = get_initialized_face_index_map(tm);
  const auto him = get_initialized_halfedge_index_map(tm);
  auto pixel = [&](typename GT::vertex_descriptor v) { return frame.pixel(camera.project(to_point(get(vpm, v)))); };
  std::vector<char> vertex_visible(num_vertices(tm));
  for(auto v : vertices(tm)) vertex_visible[get(vim, v)] = occlusion.visible(to_point(get(vpm, v)));

  // Area vectors of the faces, for smooth shading.
  std::vector<Vector> area(num_faces(tm));
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const Point a = to_point(get(vpm, source(h, tm))), b = to_point(get(vpm, target(h, tm)));
    area[get(fim, f)] = cross_product(b - a, to_point(get(vpm, target(next(h, tm), tm))) - a);
  }
  // The Lambert shade at a corner of `f`, lit from the camera, with the normal averaged over the faces around
  // the corner that make less than 40 degrees with `f`: smooth surfaces get smooth bands (few, large regions),
  // creases stay sharp. Both sides are lit alike, so the orientation of the mesh does not matter.
  auto corner_shade = [&](typename GT::face_descriptor f, typename GT::halfedge_descriptor at) {
    const Vector nf = unit(area[get(fim, f)]);
    Vector n = NULL_VECTOR;
    for(auto g : faces_around_target(at, tm)) {
      if(g == GT::null_face()) continue;
      const Vector& ng = area[get(fim, g)];
      if(norm(ng) > 0 && nf * ng > 0.766 * norm(ng)) n = n + ng;
    }
    const Vector to_eye = camera.eye() - to_point(get(vpm, target(at, tm)));
    return norm(n) > 0 ? std::abs(n * to_eye) / (norm(n) * norm(to_eye)) : 0.;
  };

  const int levels = 6;
  auto base_colour = [&](const std::array<typename GT::vertex_descriptor, 3>& v) -> std::array<double, 3> {
    if constexpr(std::is_same<VertexColorMap, No_vertex_colours>::value) {
      return {{255., 255., 255.}};
    } else {
      std::array<double, 3> mean = {{0., 0., 0.}};
      for(int k = 0; k < 3; ++k) {
        const auto c = get(colours, v[k]);
        mean[0] += c.r() / 3.; mean[1] += c.g() / 3.; mean[2] += c.b() / 3.;
      }
      return mean;
    }
  };
  const long long none = -1;
  std::vector<long long> region_fill(num_faces(tm), none); // none: not in a merged region
  struct Partial { double depth; unsigned fill; std::array<std::array<double, 2>, 3> corners; };
  std::vector<Partial> partial;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const std::array<typename GT::vertex_descriptor, 3> v = {{source(h, tm), target(h, tm), target(next(h, tm), tm)}};
    std::array<Point, 3> p;
    for(int k = 0; k < 3; ++k) p[k] = to_point(get(vpm, v[k]));
    const Point centroid((p[0].x() + p[1].x() + p[2].x()) / 3, (p[0].y() + p[1].y() + p[2].y()) / 3, (p[0].z() + p[1].z() + p[2].z()) / 3);
    if(norm(area[get(fim, f)]) == 0. || !occlusion.visible(centroid)) continue; // hidden faces need no painting
    const double cosine = (corner_shade(f, h) + corner_shade(f, next(h, tm)) + corner_shade(f, prev(h, tm))) / 3;
    const unsigned fill = shaded_fill(base_colour(v), (std::min)(levels - 1, int(cosine * levels)), levels);
    if(vertex_visible[get(vim, v[0])] && vertex_visible[get(vim, v[1])] && vertex_visible[get(vim, v[2])])
      region_fill[get(fim, f)] = fill;
    else
      partial.push_back(Partial{camera.depth(centroid), fill, {{pixel(v[0]), pixel(v[1]), pixel(v[2])}}});
  }
  std::sort(partial.begin(), partial.end(), [](const Partial& a, const Partial& b) { return a.depth > b.depth; });

  os << "<g id=\"mesh\" stroke-width=\"0.6\" stroke-linejoin=\"round\" fill-rule=\"evenodd\">\n";
  for(std::size_t i = 0; i < partial.size();) {
    const unsigned fill = partial[i].fill;
    write_fill_path_start(os, fill);
    for(; i < partial.size() && partial[i].fill == fill; ++i) {
      for(int k = 0; k < 3; ++k) os << (k == 0 ? "M" : "L"), write_pixel(os, partial[i].corners[k]);
      os << "Z";
    }
    os << "\"/>\n";
  }
  // The boundary loops of the regions, one pass: a halfedge of a region face whose opposite face is not in
  // the same region starts a loop, written into the path of the region's fill.
  auto fill_of = [&](typename GT::halfedge_descriptor h) { return is_border(h, tm) ? none : region_fill[get(fim, face(h, tm))]; };
  std::vector<char> traced(num_halfedges(tm), 0);
  std::map<long long, std::ostringstream> loops;
  for(auto start : halfedges(tm)) {
    const long long fill = fill_of(start);
    if(fill == none || fill_of(opposite(start, tm)) == fill || traced[get(him, start)]) continue;
    std::ostringstream& out = loops[fill];
    auto h = start;
    out << "M";
    std::size_t steps = 0;
    do {
      traced[get(him, h)] = 1;
      if(h != start) out << "L";
      write_pixel(out, pixel(source(h, tm)));
      h = next(h, tm); // turn around target(h) to the next boundary halfedge of the region
      while(fill_of(opposite(h, tm)) == fill) h = next(opposite(h, tm), tm);
    } while(h != start && ++steps < traced.size());
    out << "Z";
  }
  for(const auto& loop : loops) {
    write_fill_path_start(os, unsigned(loop.first));
    os << loop.second.str() << "\"/>\n";
  }
  os << "</g>\n";
}

// Silhouette edges (between a face turned to the camera and one turned away) and border edges.
template <class TriangleMesh, class VPM>
std::vector<std::vector<Point> > outline_edges(const TriangleMesh& tm, VPM vpm, const Svg_camera& camera)
{
  auto faces_camera = [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) {
    const Point a = to_point(get(vpm, source(h, tm))), b = to_point(get(vpm, target(h, tm)));
    const Point c = to_point(get(vpm, target(next(h, tm), tm)));
    return cross_product(b - a, c - a) * (camera.eye() - a) > 0;
  };
  std::vector<std::vector<Point> > result;
  for(auto e : edges(tm)) {
    const auto h = halfedge(e, tm), o = opposite(h, tm);
    if(is_border(h, tm) || is_border(o, tm) || faces_camera(h) != faces_camera(o))
      result.push_back(std::vector<Point>{to_point(get(vpm, source(h, tm))), to_point(get(vpm, target(h, tm)))});
  }
  return result;
}

template <class Occlusion>
void write_lines(std::ostream& os, const std::vector<std::vector<Point> >& lines, const Svg_camera& camera,
                 const Svg_frame& frame, const Occlusion& occlusion, double spacing, bool one_path_per_run)
{
  std::size_t index = 0;
  bool open = false;
  for(const auto& line : lines) {
    for(const auto& run : visible_runs(line, occlusion, spacing)) {
      if(one_path_per_run) os << "<path data-line=\"" << index << "\" d=\"";
      else if(!open) os << "<path d=\"", open = true;
      for(std::size_t k = 0; k < run.size(); ++k) {
        os << (k == 0 ? "M" : "L");
        write_pixel(os, frame.pixel(camera.project(run[k])));
      }
      if(one_path_per_run) os << "\"/>\n";
    }
    ++index;
  }
  if(open) os << "\"/>\n";
}

inline std::string escape_xml(const std::string& text)
{
  std::string out;
  for(char c : text) {
    if(c == '<') out += "&lt;";
    else if(c == '>') out += "&gt;";
    else if(c == '&') out += "&amp;";
    else if(c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// The camera of automatic_svg_camera().
inline Point automatic_camera(const Bbox_3& box, const Vector& up)
{
  // A right-handed frame (ex, ey, ez = up); with up = z it is (x, y, z).
  const Vector ez = unit(up);
  int helper = 0; // the coordinate axis least aligned with up, the first one on ties
  for(int i = 1; i < 3; ++i)
    if(std::abs(ez[i]) < std::abs(ez[helper]) - 1e-12) helper = i;
  const Vector h(helper == 0 ? 1. : 0., helper == 1 ? 1. : 0., helper == 2 ? 1. : 0.);
  const Vector ex = unit(h + (-(h * ez)) * ez), ey = cross_product(ez, ex);
  const Vector direction = unit((ex + (-1.5) * ey) + ez);
  return centre(box) + (1.8 * diagonal(box)) * direction;
}

// A string parameter, given as a `std::string` or a C string (a string literal is held by reference).
inline std::string string_parameter(const std::string& value) { return value; }
inline std::string string_parameter(const char* value) { return value; }
template <class T> std::string string_parameter(const std::reference_wrapper<T>& value) { return std::string(value.get()); }

} // namespace internal

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief the camera that `write_svg()` uses when none is given: seen from the centre of `box` along the oblique
 * direction (1, -1.5, 1) of a frame whose third axis is `up` (with `up` = z: from the front right, above), at 1.8
 * times the diagonal of `box`, which leaves the whole box in a field of view of about 32 degrees.
 * \param box the bounding box to look at
 * \param up the direction that is up in the image (not zero)
 * \returns the position of the camera
 */
inline std::array<double, 3> automatic_svg_camera(const Bbox_3& box, const std::array<double, 3>& up = {{0., 0., 1.}})
{
  const internal::Point eye = internal::automatic_camera(box, internal::Vector(up[0], up[1], up[2]));
  return {{eye.x(), eye.y(), eye.z()}};
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief writes an SVG line drawing of `polylines` on `tm` to `os`: the polylines are projected for a perspective
 * camera, their hidden parts are removed, and they are drawn over a light shading or the silhouette of `tm`.
 *
 * Each polyline is sampled at most `sample_spacing` apart; a sample is visible when the segment from it (moved
 * `occlusion_tolerance` towards the camera) to the camera crosses no face of `tm`, as an `AABB_tree` of the faces
 * tells. A polyline is split where its visibility changes, and each visible piece becomes one
 * `<path data-line="i">` element of the group `<g id="feature-lines">`, where `i` is the index of the polyline in
 * `polylines`. The shaded mesh is the group `<g id="mesh">` (faces sorted back to front, grouped by grey level),
 * the visible silhouette and border edges the group `<g id="outline">`. Lengths in the image are in pixels;
 * lengths in space are fractions of the diagonal of the mesh's bounding box. The drawing is computed in double
 * precision.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
 * \tparam PolylineRange a range of ranges of points with `x()`, `y()`, `z()` (e.g. the output of `detect_feature_lines()`)
 * \tparam NP a sequence of named parameters (\ref PkgFeatureLinesNamedParameters)
 *
 * \param os the output stream
 * \param tm the mesh the polylines lie on; it is the occluder and the background
 * \param polylines the lines to draw
 * \param np optional named parameters:
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map} \cgalParamDescription{the points of the vertices of `tm`}
 *     \cgalParamType{a `ReadablePropertyMap` from vertices to `Point_3`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`} \cgalParamNEnd
 *   \cgalParamNBegin{camera_position} \cgalParamDescription{the eye of the perspective camera}
 *     \cgalParamType{`Point_3` (any type with `x()`, `y()`, `z()`)}
 *     \cgalParamDefault{`automatic_svg_camera()` of the bounding box of `tm` and `up_direction`} \cgalParamNEnd
 *   \cgalParamNBegin{camera_target} \cgalParamDescription{the point the camera looks at}
 *     \cgalParamType{`Point_3` (any type with `x()`, `y()`, `z()`)}
 *     \cgalParamDefault{the centre of the bounding box of `tm`} \cgalParamNEnd
 *   \cgalParamNBegin{up_direction} \cgalParamDescription{the direction that is up in the image; if it is parallel to
 *     the viewing direction, y or x is used}
 *     \cgalParamType{`Vector_3` (any type with `x()`, `y()`, `z()`), not zero} \cgalParamDefault{(0, 0, 1)} \cgalParamNEnd
 *   \cgalParamNBegin{image_width} \cgalParamDescription{the width of the image in pixels; its height follows from the
 *     projected mesh} \cgalParamType{`double`, at least 32} \cgalParamDefault{600} \cgalParamNEnd
 *   \cgalParamNBegin{line_width} \cgalParamDescription{the stroke width of the feature lines, in pixels}
 *     \cgalParamType{`double` > 0} \cgalParamDefault{1.6} \cgalParamNEnd
 *   \cgalParamNBegin{line_color} \cgalParamDescription{the colour of the feature lines (any SVG colour)}
 *     \cgalParamType{`std::string`} \cgalParamDefault{`"#000000"`} \cgalParamNEnd
 *   \cgalParamNBegin{mesh_style} \cgalParamDescription{how the mesh is drawn under the lines; `SHADED` falls back to
 *     `OUTLINE` above `max_shaded_faces` faces} \cgalParamType{`Svg_mesh_style`}
 *     \cgalParamDefault{`Svg_mesh_style::SHADED`} \cgalParamNEnd
 *   \cgalParamNBegin{max_shaded_faces} \cgalParamDescription{the largest number of faces drawn shaded (about 40 bytes
 *     each in the file)} \cgalParamType{`std::size_t`} \cgalParamDefault{200000} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_color_map} \cgalParamDescription{the colours of the shaded mesh: each face takes the mean
 *     of its vertices, lightened and quantized to 8 levels per channel (e.g. the `"v:color"` map that `read_PLY()`
 *     fills in a `Surface_mesh`)} \cgalParamType{a `ReadablePropertyMap` from vertices to `CGAL::IO::Color`}
 *     \cgalParamDefault{none: the mesh is shaded in grey} \cgalParamNEnd
 *   \cgalParamNBegin{occlusion_tolerance} \cgalParamDescription{a point is hidden when a face lies between it and the
 *     camera farther than this from the point (fraction of the bounding-box diagonal)}
 *     \cgalParamType{`double` >= 0} \cgalParamDefault{0.001} \cgalParamNEnd
 *   \cgalParamNBegin{sample_spacing} \cgalParamDescription{the polylines are tested for visibility at points at most
 *     this far apart (fraction of the bounding-box diagonal)} \cgalParamType{`double` > 0}
 *     \cgalParamDefault{0.002} \cgalParamNEnd
 *   \cgalParamNBegin{title} \cgalParamDescription{the title of the drawing (an SVG `<title>` element), if not empty}
 *     \cgalParamType{`std::string`} \cgalParamDefault{empty} \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns `true` on success, `false` if writing to `os` failed
 * \throws std::invalid_argument if `tm` has no faces, if a parameter is not finite or not positive, or if a vertex of
 * `tm` is not in front of the camera (the camera must be outside the mesh, looking at it)
 */
template <class TriangleMesh, class PolylineRange, class NP = parameters::Default_named_parameters>
bool write_svg(std::ostream& os, const TriangleMesh& tm, const PolylineRange& polylines,
               const NP& np = parameters::default_values())
{
  using namespace internal;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NP>::const_type VPM;
  const VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm));
  const auto vertex_colours = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_color_map), No_vertex_colours());
  const double width = choose_parameter(get_parameter(np, Feature_lines::internal_np::image_width), 600.);
  const double line_width = choose_parameter(get_parameter(np, Feature_lines::internal_np::line_width), 1.6);
  const std::string line_color =
      string_parameter(choose_parameter(get_parameter(np, Feature_lines::internal_np::line_color), std::string("#000000")));
  const Svg_mesh_style mesh_style = choose_parameter(get_parameter(np, Feature_lines::internal_np::mesh_style), Svg_mesh_style::SHADED);
  const std::size_t max_shaded_faces =
      choose_parameter(get_parameter(np, Feature_lines::internal_np::max_shaded_faces), std::size_t(200000));
  const double occlusion_tolerance = choose_parameter(get_parameter(np, Feature_lines::internal_np::occlusion_tolerance), 1e-3);
  const double sample_spacing = choose_parameter(get_parameter(np, Feature_lines::internal_np::sample_spacing), 2e-3);
  const std::string title = string_parameter(choose_parameter(get_parameter(np, Feature_lines::internal_np::title), std::string()));

  Bbox_3 box;
  for(auto v : vertices(tm)) box += get(vpm, v).bbox();
  if(faces(tm).first == faces(tm).second) throw std::invalid_argument("write_svg: the mesh has no faces");
  const double diag = diagonal(box);
  auto finite = [](const auto& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); };
  const Vector up = to_vector(choose_parameter(get_parameter(np, Feature_lines::internal_np::up_direction), Vector(0., 0., 1.)));
  if(!finite(up) || norm(up) == 0.) throw std::invalid_argument("write_svg: the up vector must be finite and not zero");
  Point eye, target = centre(box);
  if constexpr(is_default_parameter<NP, Feature_lines::internal_np::camera_position_t>::value)
    eye = automatic_camera(box, up);
  else
    eye = to_point(get_parameter(np, Feature_lines::internal_np::camera_position));
  if constexpr(!is_default_parameter<NP, Feature_lines::internal_np::camera_target_t>::value)
    target = to_point(get_parameter(np, Feature_lines::internal_np::camera_target));
  if(!finite(eye) || !finite(target) || !finite(up) || norm(target - eye) == 0. || norm(up) == 0.)
    throw std::invalid_argument("write_svg: the camera, target and up vector must be finite, the camera distinct from the target");
  if(!(width >= 32) || !(line_width > 0) || !(occlusion_tolerance >= 0) || !(sample_spacing > 0) ||
     !std::isfinite(width) || !std::isfinite(sample_spacing))
    throw std::invalid_argument("write_svg: image_width must be at least 32, line_width and sample_spacing positive, occlusion_tolerance >= 0");
  if(!(diag > 0) || !std::isfinite(diag)) throw std::invalid_argument("write_svg: the mesh has no finite extent");

  const Svg_camera camera(eye, target, up);
  // Fit the projected mesh into the image.
  double xmin = HUGE_VAL, xmax = -HUGE_VAL, ymin = HUGE_VAL, ymax = -HUGE_VAL;
  for(auto v : vertices(tm)) {
    const Point p = to_point(get(vpm, v));
    if(!(camera.depth(p) > 1e-6 * diag))
      throw std::invalid_argument("write_svg: the camera must be outside the mesh, with the whole mesh in front of it");
    const auto q = camera.project(p);
    xmin = (std::min)(xmin, q[0]); xmax = (std::max)(xmax, q[0]);
    ymin = (std::min)(ymin, q[1]); ymax = (std::max)(ymax, q[1]);
  }
  Svg_frame frame;
  const double available = width - 2 * frame.margin;
  frame.scale = available / (std::max)((std::max)(xmax - xmin, ymax - ymin), 1e-12); // at most a square image
  frame.x0 = 0.5 * (xmin + xmax) - 0.5 * available / frame.scale;
  frame.y0 = ymin;
  frame.width = width;
  frame.height = std::ceil((ymax - ymin) * frame.scale + 2 * frame.margin);

  const Occlusion_test<TriangleMesh, VPM> occlusion(tm, vpm, eye, occlusion_tolerance * diag);
  const double spacing = sample_spacing * diag;

  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << frame.width << "\" height=\"" << frame.height
     << "\" viewBox=\"0 0 " << frame.width << " " << frame.height << "\">\n";
  if(!title.empty()) os << "<title>" << escape_xml(title) << "</title>\n";
  os << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";

  Svg_mesh_style style = mesh_style;
  if(style == Svg_mesh_style::SHADED && num_faces(tm) > max_shaded_faces) style = Svg_mesh_style::OUTLINE;
  if(style == Svg_mesh_style::SHADED) write_shading(os, tm, vpm, camera, frame, occlusion, vertex_colours);
  if(style != Svg_mesh_style::NONE) {
    os << "<g id=\"outline\" fill=\"none\" stroke=\"#9a9a9a\" stroke-width=\"0.8\" stroke-linecap=\"round\">\n";
    write_lines(os, outline_edges(tm, vpm, camera), camera, frame, occlusion, spacing, false);
    os << "</g>\n";
  }

  std::vector<std::vector<Point> > lines;
  for(const auto& polyline : polylines) {
    lines.emplace_back();
    for(const auto& p : polyline) lines.back().push_back(to_point(p));
  }
  os << "<g id=\"feature-lines\" fill=\"none\" stroke=\"" << escape_xml(line_color) << "\" stroke-width=\""
     << line_width << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  write_lines(os, lines, camera, frame, occlusion, spacing, true);
  os << "</g>\n</svg>\n";
  return bool(os.flush());
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief writes an SVG line drawing of `polylines` on `tm` to the file `filename`; see the stream overload.
 * \param filename the SVG file to write
 * \param tm the mesh the polylines lie on
 * \param polylines the lines to draw
 * \param np optional named parameters, those of the stream overload
 * \returns `true` on success, `false` if the file cannot be written
 * \throws std::invalid_argument as the stream overload
 */
template <class TriangleMesh, class PolylineRange, class NP = parameters::Default_named_parameters>
bool write_svg(const std::string& filename, const TriangleMesh& tm, const PolylineRange& polylines,
               const NP& np = parameters::default_values())
{
  std::ofstream os(filename);
  return os && write_svg(os, tm, polylines, np);
}

} // namespace IO
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_IO_SVG_H
