// Reading and writing the polylines text format (CGAL/Feature_lines/IO/polylines.h).
#include <CGAL/Feature_lines/IO/polylines.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <iomanip>
#include <limits>
#include <list>
#include <sstream>
#include <string>
#include <vector>

namespace FLIO = CGAL::Feature_lines::IO;
typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
typedef CGAL::Simple_cartesian<double>::Point_3 SC_point;
typedef std::vector<std::vector<Point>> Polylines;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

template <class P>
void expect_bitwise_equal(const std::vector<std::vector<P>>& a, const std::vector<std::vector<P>>& b)
{
  ASSERT_EQ(a.size(), b.size());
  for(std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size()) << "polyline " << i;
    for(std::size_t j = 0; j < a[i].size(); ++j)
      for(int c = 0; c < 3; ++c)
        EXPECT_TRUE(same_bits(a[i][j][c], b[i][j][c])) << "polyline " << i << " point " << j << " coordinate " << c
                                                       << ": " << a[i][j][c] << " vs " << b[i][j][c];
  }
}

template <class P>
std::vector<std::vector<P>> round_trip(const std::vector<std::vector<P>>& in)
{
  std::stringstream ss;
  EXPECT_TRUE(FLIO::write_polylines(ss, in));
  std::vector<std::vector<P>> out;
  EXPECT_TRUE(FLIO::read_polylines(ss, out)) << ss.str();
  return out;
}

// Doubles that a 15-digit or locale-dependent writer would not give back.
std::vector<double> hard_doubles()
{
  typedef std::numeric_limits<double> L;
  return {0.1, 1. / 3., -2. / 3., 0., -0., 1e-300, -1e300, L::max(), L::lowest(), L::min(), L::denorm_min(),
          -L::denorm_min(), L::epsilon(), 1 + L::epsilon(), 123456789.123456789, 3.141592653589793};
}

template <class P>
std::vector<std::vector<P>> hard_polylines()
{
  const std::vector<double> d = hard_doubles();
  std::vector<P> open, closed;
  for(std::size_t i = 0; i + 2 < d.size(); ++i) open.emplace_back(d[i], d[i + 1], d[i + 2]);
  closed = {P(0.1, 0.2, 0.3), P(1. / 3., 0., 1.), P(-0., 2. / 3., 1e-7), P(0.1, 0.2, 0.3)};
  return {open, closed};
}

std::string temp_file(const std::string& name) { return ::testing::TempDir() + "feature_lines_test_io_" + name; }

typedef bool (*Stream_reader)(std::istream&, Polylines&);

bool read_string(const std::string& text, Polylines& out, Stream_reader read = FLIO::read_polylines<Point>)
{
  std::istringstream is(text);
  return read(is, out);
}

} // namespace

TEST(WritePolylines, WritesOnePolylinePerLineAsCountThenCoordinates)
{
  Polylines in = {{Point(0, 0, 0), Point(1, 2, 3)}, {Point(0.5, -1, 0), Point(1, 1, 1), Point(0.5, -1, 0)}};
  std::ostringstream os;
  ASSERT_TRUE(FLIO::write_polylines(os, in));
  EXPECT_EQ(os.str(), "2 0 0 0 1 2 3\n3 0.5 -1 0 1 1 1 0.5 -1 0\n");
}

TEST(WritePolylines, IgnoresTheStreamsPrecisionAndFlags)
{
  Polylines in = {{Point(1. / 3., 1000000, 0), Point(1, 2, 3)}};
  std::ostringstream os;
  os << std::setprecision(3) << std::fixed << std::showpos;
  ASSERT_TRUE(FLIO::write_polylines(os, in));
  EXPECT_EQ(os.str(), "2 0.33333333333333331 1000000 0 1 2 3\n");
}

TEST(WritePolylines, LowerPrecisionRoundsAndOutOfRangePrecisionIsClamped)
{
  Polylines in = {{Point(1. / 3., 2, 0), Point(1, 2, 3)}};
  std::ostringstream three, zero, huge;
  ASSERT_TRUE(FLIO::write_polylines(three, in, 3));
  ASSERT_TRUE(FLIO::write_polylines(zero, in, 0));
  ASSERT_TRUE(FLIO::write_polylines(huge, in, 1000));
  EXPECT_EQ(three.str(), "2 0.333 2 0 1 2 3\n");
  EXPECT_EQ(zero.str(), "2 0.3 2 0 1 2 3\n");
  EXPECT_EQ(huge.str(), "2 0.33333333333333331 2 0 1 2 3\n");
}

TEST(WritePolylines, RefusesPolylinesWithFewerThanTwoPointsAndWritesNothing)
{
  for(const Polylines& in : {Polylines(1), Polylines{{Point(1, 2, 3)}},
                             Polylines{{Point(0, 0, 0), Point(1, 1, 1)}, {Point(1, 2, 3)}}}) {
    std::ostringstream os;
    EXPECT_FALSE(FLIO::write_polylines(os, in));
    EXPECT_EQ(os.str(), "");
  }
}

TEST(WritePolylines, RefusesNonFiniteCoordinatesAndWritesNothing)
{
  for(double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity()}) {
    Polylines in = {{Point(0, 0, 0), Point(1, 1, 1)}, {Point(0, 0, 0), Point(1, bad, 1)}};
    std::ostringstream os;
    EXPECT_FALSE(FLIO::write_polylines(os, in));
    EXPECT_EQ(os.str(), "");
  }
}

TEST(WritePolylines, FailsOnAFailedStream)
{
  std::ostringstream os;
  os.setstate(std::ios::failbit);
  EXPECT_FALSE(FLIO::write_polylines(os, Polylines{{Point(0, 0, 0), Point(1, 1, 1)}}));
}

TEST(RoundTrip, IsBitwiseExactForEpickPoints)
{
  const Polylines in = hard_polylines<Point>();
  expect_bitwise_equal(round_trip(in), in);
}

TEST(RoundTrip, IsBitwiseExactForSimpleCartesianPoints)
{
  const std::vector<std::vector<SC_point>> in = hard_polylines<SC_point>();
  expect_bitwise_equal(round_trip(in), in);
}

TEST(RoundTrip, KeepsClosedPolylinesClosed)
{
  const Polylines out = round_trip(hard_polylines<Point>());
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NE(out[0].front(), out[0].back());
  EXPECT_EQ(out[1].front(), out[1].back());
  EXPECT_EQ(out[1].size(), 4u);
}

TEST(RoundTrip, KeepsAZeroLengthPolylineOfTwoEqualPoints)
{
  const Polylines in = {{Point(0.1, 0.2, 0.3), Point(0.1, 0.2, 0.3)}};
  expect_bitwise_equal(round_trip(in), in);
}

TEST(RoundTrip, EmptyRangeWritesNothingAndReadsBackEmpty)
{
  std::stringstream ss;
  ASSERT_TRUE(FLIO::write_polylines(ss, Polylines()));
  EXPECT_EQ(ss.str(), "");
  Polylines out = {{Point(1, 1, 1), Point(2, 2, 2)}};
  ASSERT_TRUE(FLIO::read_polylines(ss, out));
  EXPECT_TRUE(out.empty());
}

TEST(RoundTrip, AcceptsAnyRangeOfRanges)
{
  const std::vector<std::vector<Point>> a = {{Point(0, 0, 0), Point(1, 0, 0)}};
  std::vector<std::list<Point>> in = {{Point(0, 0, 0), Point(1, 0, 0)}};
  std::stringstream ss;
  ASSERT_TRUE(FLIO::write_polylines(ss, in));
  Polylines out;
  ASSERT_TRUE(FLIO::read_polylines(ss, out));
  expect_bitwise_equal(out, a);
}

TEST(ReadPolylines, SkipsBlankAndCommentLinesAndAcceptsAnyBlanksAndCrlf)
{
  Polylines out;
  ASSERT_TRUE(read_string("# feature lines\n\n   \t\n  2\t0 0 0   1 1 1 \r\n  # indented comment\r\n"
                          "3 1e-3 -2.5E+2 .5 1 2 3 4 5 6",
                          out));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0][1], Point(1, 1, 1));
  EXPECT_EQ(out[1][0], Point(1e-3, -250, 0.5));
  EXPECT_EQ(out[1][2], Point(4, 5, 6));
}

TEST(ReadPolylines, ReplacesThePreviousContent)
{
  Polylines out = {{Point(9, 9, 9), Point(8, 8, 8)}, {Point(7, 7, 7), Point(6, 6, 6)}};
  ASSERT_TRUE(read_string("2 0 0 0 1 1 1\n", out));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0][0], Point(0, 0, 0));
}

class MalformedInput : public ::testing::TestWithParam<const char*> {};

TEST_P(MalformedInput, ReturnsFalseAndLeavesTheOutputUnchanged)
{
  const Polylines before = {{Point(9, 9, 9), Point(8, 8, 8)}};
  Polylines out = before;
  EXPECT_FALSE(read_string(GetParam(), out));
  expect_bitwise_equal(out, before);
}

INSTANTIATE_TEST_SUITE_P(
    ReadPolylines, MalformedInput,
    ::testing::Values("abc\n",                                   // not a number
                      "2 0 0 0 1 1 x\n",                         // non-numeric coordinate
                      "2 0 0 0 1 1 1x\n",                        // number followed by garbage in a token
                      "2 0x1p3 0 0 1 1 1\n",                     // hexadecimal is not decimal
                      "-1\n",                                    // negative count
                      "-2 0 0 0 1 1 1\n",                        // negative count with points
                      "2.0 0 0 0 1 1 1\n",                       // non-integer count
                      "+2 0 0 0 1 1 1\n",                        // signed count
                      "0\n",                                     // no point
                      "1 0 0 0\n",                               // a single point is not a polyline
                      "2 0 0 0 1 1\n",                           // missing coordinate
                      "2 0 0 0\n",                               // missing point
                      "2\n0 0 0 1 1 1\n",                        // a polyline spans one line only
                      "2 0 0 0 1 1 1 7\n",                       // trailing number
                      "2 0 0 0 1 1 1 # comment\n",               // trailing comment
                      "2 nan 0 0 1 1 1\n",                       // NaN
                      "2 0 inf 0 1 1 1\n",                       // infinity
                      "2 0 0 -infinity 1 1 1\n",                 // infinity
                      "2 1e400 0 0 1 1 1\n",                     // overflow
                      "2 1e-400 0 0 1 1 1\n",                    // underflow
                      "99999999999999999999 0 0 0 1 1 1\n",      // count overflows
                      "1000000000000000000 0 0 0 1 1 1\n",       // absurd count: must not allocate it
                      "2 0 0 0 1 1 1\nnot a polyline\n",         // a bad line after a good one
                      "2 0 0 0 1 1 1\n3 0 0 0 1 1 1\n"));        // a short line after a good one

TEST(ReadPolylines, FailsOnAFailedStream)
{
  std::istringstream is("2 0 0 0 1 1 1\n");
  is.setstate(std::ios::failbit);
  Polylines out;
  EXPECT_FALSE(FLIO::read_polylines(is, out));
}

TEST(PolylinesFiles, RoundTripThroughAFileIsBitwiseExact)
{
  const std::string fname = temp_file("round_trip.polylines.txt");
  const Polylines in = hard_polylines<Point>();
  ASSERT_TRUE(FLIO::write_polylines(fname, in));
  Polylines out;
  ASSERT_TRUE(FLIO::read_polylines(fname, out));
  expect_bitwise_equal(out, in);
  std::remove(fname.c_str());
}

TEST(PolylinesFiles, ReadingANonExistentFileFails)
{
  Polylines out;
  EXPECT_FALSE(FLIO::read_polylines(temp_file("does_not_exist.polylines.txt"), out));
  EXPECT_FALSE(FLIO::read_polylines(std::string("/nonexistent_directory/x.polylines.txt"), out));
}

TEST(PolylinesFiles, WritingIntoANonExistentDirectoryFails)
{
  EXPECT_FALSE(FLIO::write_polylines(std::string("/nonexistent_directory/x.polylines.txt"),
                                     Polylines{{Point(0, 0, 0), Point(1, 1, 1)}}));
}

TEST(PolylinesFiles, RefusedPolylinesLeaveAnExistingFileUntouched)
{
  const std::string fname = temp_file("untouched.polylines.txt");
  const Polylines good = {{Point(0, 0, 0), Point(1, 1, 1)}};
  ASSERT_TRUE(FLIO::write_polylines(fname, good));
  EXPECT_FALSE(FLIO::write_polylines(fname, Polylines{{Point(1, 2, 3)}}));
  Polylines out;
  ASSERT_TRUE(FLIO::read_polylines(fname, out));
  expect_bitwise_equal(out, good);
  std::remove(fname.c_str());
}

// ---- SVG line drawings (CGAL/Feature_lines/IO/svg.h) ----
#include <CGAL/Feature_lines/IO/svg.h>

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <set>

namespace FLP = CGAL::Feature_lines::parameters;

namespace {

typedef CGAL::Surface_mesh<Point> Mesh;

// The unit cube [0,1]^3, triangulated, and its 12 edges as two-point polylines.
Mesh unit_cube()
{
  Mesh m;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 1, 1), Point(0, 0, 1),
                        Point(1, 0, 1), Point(1, 1, 1), m);
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  return m;
}

Polylines cube_edges()
{
  Polylines edges;
  for(int a = 0; a < 8; ++a)
    for(int b = a + 1; b < 8; ++b)
      if(((a ^ b) & ((a ^ b) - 1)) == 0) // corners differing in one coordinate
        edges.push_back({Point(a & 1, (a >> 1) & 1, (a >> 2) & 1), Point(b & 1, (b >> 1) & 1, (b >> 2) & 1)});
  return edges;
}

template <class NamedParameters>
std::string svg_of(const Mesh& m, const Polylines& lines, const NamedParameters& np)
{
  std::ostringstream os;
  EXPECT_TRUE(FLIO::write_svg(os, m, lines, np));
  return os.str();
}

std::size_t count(const std::string& text, const std::string& what)
{
  std::size_t n = 0;
  for(std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The indices of the polylines drawn, one entry per visible piece (data-line="i" of the feature-lines group).
std::multiset<int> drawn_lines(const std::string& svg)
{
  std::multiset<int> drawn;
  const std::size_t group = svg.find("<g id=\"feature-lines\"");
  EXPECT_NE(group, std::string::npos);
  const std::string tag = "<path data-line=\"";
  for(std::size_t at = svg.find(tag, group); at != std::string::npos; at = svg.find(tag, at + 1))
    drawn.insert(std::stoi(svg.substr(at + tag.size())));
  return drawn;
}

// Well-formed enough for a browser: one root, balanced groups, every path closed.
void expect_xml_shape(const std::string& svg)
{
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count(svg, "<svg "), 1u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(count(svg, "<g "), count(svg, "</g>"));
  EXPECT_EQ(count(svg, "<path "), count(svg, "\"/>\n") - 1); // every path and the background rect end with "/>
}

} // namespace

TEST(WriteSvg, CubeFromACornerShowsExactlyTheNineEdgesAwayFromTheHiddenCorner)
{
  const Mesh cube = unit_cube();
  const Polylines edges = cube_edges();
  for(const Point eye : {Point(4, 4.5, 5), Point(-3, -3.5, -4)}) {
    const Point hidden_corner = eye.x() > 0 ? Point(0, 0, 0) : Point(1, 1, 1);
    for(auto style : {FLIO::Svg_mesh_style::SHADED, FLIO::Svg_mesh_style::NONE}) {
      const std::string svg = svg_of(cube, edges, FLP::camera_position(eye).mesh_style(style));
      expect_xml_shape(svg);
      std::multiset<int> expected;
      for(std::size_t i = 0; i < edges.size(); ++i)
        if(edges[i][0] != hidden_corner && edges[i][1] != hidden_corner) expected.insert(int(i));
      EXPECT_EQ(expected.size(), 9u);
      EXPECT_EQ(drawn_lines(svg), expected) << "camera " << eye; // each visible edge once, in one piece
      EXPECT_EQ(count(svg, "<g id=\"mesh\""), style == FLIO::Svg_mesh_style::SHADED ? 1u : 0u);
    }
  }
}

TEST(WriteSvg, ALinePassingBehindTheCubeIsSplitInTwo)
{
  const auto options = FLP::camera_position(Point(0.5, 0.5, 10.))
                           .camera_target(Point(0.5, 0.5, 0.5))
                           .up_direction(CGAL::Epick::Vector_3(0., 1., 0.))
                           .mesh_style(FLIO::Svg_mesh_style::NONE);
  // At z = -1 the cube hides x in [-0.11, 1.11] from the camera; the line is longer on both sides.
  const Polylines behind = {{Point(-2, 0.5, -1), Point(3, 0.5, -1)}};
  EXPECT_EQ(drawn_lines(svg_of(unit_cube(), behind, options)), (std::multiset<int>{0, 0}));
  const Polylines beside = {{Point(-2, -1, -1), Point(3, -1, -1)}}; // projects outside the cube: one piece
  EXPECT_EQ(drawn_lines(svg_of(unit_cube(), beside, options)), (std::multiset<int>{0}));
}

TEST(WriteSvg, OutlineOfTheCubeIsItsSixSilhouetteEdgesAndShadingIsSmall)
{
  const auto camera = FLP::camera_position(Point(4., 4.5, 5.));
  const std::string outline = svg_of(unit_cube(), Polylines(), camera.mesh_style(FLIO::Svg_mesh_style::OUTLINE));
  EXPECT_EQ(count(outline, "<g id=\"outline\""), 1u);
  EXPECT_EQ(count(outline, "<g id=\"mesh\""), 0u);
  const std::size_t group = outline.find("<g id=\"outline\"");
  EXPECT_EQ(count(outline.substr(group), "M"), 6u); // the hexagon seen from a corner, one move per edge
  // Shading: the three visible faces merge into at most one loop each (plus the outline).
  const std::string shaded = svg_of(unit_cube(), Polylines(), camera.mesh_style(FLIO::Svg_mesh_style::SHADED));
  const std::size_t mesh = shaded.find("<g id=\"mesh\""), end = shaded.find("</g>", mesh);
  EXPECT_LE(count(shaded.substr(mesh, end - mesh), "Z"), 3u);
  EXPECT_GE(count(shaded.substr(mesh, end - mesh), "Z"), 1u);
}

TEST(WriteSvg, BadCameraAndOptionsThrowAndAFailedFileReturnsFalse)
{
  const Mesh cube = unit_cube();
  std::ostringstream os;
  EXPECT_THROW(FLIO::write_svg(os, cube, cube_edges(), FLP::camera_position(Point(0.5, 0.5, 0.5))), std::invalid_argument);
  EXPECT_THROW(FLIO::write_svg(os, cube, cube_edges(), FLP::camera_position(Point(std::nan(""), 0., 0.))), std::invalid_argument);
  EXPECT_THROW(FLIO::write_svg(os, cube, cube_edges(), FLP::image_width(0.)), std::invalid_argument);
  EXPECT_THROW(FLIO::write_svg(os, Mesh(), cube_edges()), std::invalid_argument);
  EXPECT_FALSE(FLIO::write_svg(temp_file("no_such_dir/out.svg"), cube, cube_edges()));
  EXPECT_TRUE(FLIO::write_svg(temp_file("cube.svg"), cube, cube_edges())); // the automatic camera
}

TEST(WriteSvg, ShadingTakesTheVertexColours)
{
  Mesh cube = unit_cube();
  auto colours = cube.add_property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color", CGAL::IO::Color(200, 40, 40)).first;
  std::ostringstream os;
  ASSERT_TRUE(FLIO::write_svg(os, cube, cube_edges(), FLP::camera_position(Point(4., 4.5, 5.)).vertex_color_map(colours)));
  const std::string svg = os.str(), tag = "<path fill=\"#";
  const std::size_t mesh = svg.find("<g id=\"mesh\""), end = svg.find("</g>", mesh);
  std::size_t fills = 0;
  for(std::size_t at = svg.find(tag, mesh); at != std::string::npos && at < end; at = svg.find(tag, at + 1), ++fills) {
    const int r = std::stoi(svg.substr(at + tag.size(), 2), nullptr, 16), g = std::stoi(svg.substr(at + tag.size() + 2, 2), nullptr, 16);
    EXPECT_GT(r, 2 * g) << svg.substr(at, 30); // red, shaded: never grey
  }
  EXPECT_GE(fills, 1u);
  EXPECT_EQ(drawn_lines(svg).size(), 9u); // the colours change nothing else
}

TEST(WriteSvg, TheMeshIsDrawnAtItsVertexPointMapAndTheTitleIsWritten)
{
  // The cube moved away by its vertex_point_map hides no edge of the unit cube: all 12 are drawn.
  Mesh cube = unit_cube();
  auto moved = cube.add_property_map<Mesh::Vertex_index, Point>("v:moved").first;
  for(auto v : vertices(cube)) moved[v] = cube.point(v) + CGAL::Epick::Vector_3(10., 0., 0.);
  const auto camera = FLP::camera_position(Point(4., 4.5, 5.)).mesh_style(FLIO::Svg_mesh_style::NONE);
  EXPECT_EQ(drawn_lines(svg_of(cube, cube_edges(), camera)).size(), 9u);
  EXPECT_EQ(drawn_lines(svg_of(cube, cube_edges(), camera.vertex_point_map(moved))).size(), 12u);
  const std::string titled = svg_of(cube, cube_edges(), camera.title("a <cube>"));
  EXPECT_EQ(count(titled, "<title>a &lt;cube&gt;</title>"), 1u);
  EXPECT_EQ(count(svg_of(cube, cube_edges(), camera.title(std::string("cube"))), "<title>cube</title>"), 1u);
  EXPECT_EQ(count(svg_of(cube, cube_edges(), camera), "<title>"), 0u);
}

// ---- OBJ, PLY and VTK lines, and the format chosen by extension (CGAL/Feature_lines/IO/lines.h) ----
#include <CGAL/Feature_lines/IO/lines.h>

#include <cstdlib>

namespace {

struct Line_format_case
{
  const char* extension;
  bool (*write)(std::ostream&, const Polylines&, int);
  bool (*read)(std::istream&, Polylines&);
};

const Line_format_case line_formats[] = {
    {".obj", FLIO::write_OBJ_lines<Polylines>, FLIO::read_OBJ_lines<Point>},
    {".ply", FLIO::write_PLY_lines<Polylines>, FLIO::read_PLY_lines<Point>},
    {".vtk", FLIO::write_VTK_lines<Polylines>, FLIO::read_VTK_lines<Point>}};

class LineFormat : public ::testing::TestWithParam<Line_format_case> {};

std::string written(const Line_format_case& format, const Polylines& in, int precision = 17)
{
  std::ostringstream os;
  EXPECT_TRUE(format.write(os, in, precision));
  return os.str();
}

bool read_text(const Line_format_case& format, const std::string& text, Polylines& out)
{
  return read_string(text, out, format.read);
}

std::size_t count_lines_starting_with(const std::string& text, const std::string& start)
{
  std::istringstream is(text);
  std::size_t n = 0;
  for(std::string line; std::getline(is, line);) n += line.rfind(start, 0) == 0;
  return n;
}

} // namespace

TEST_P(LineFormat, RoundTripIsBitwiseExactAndKeepsClosedPolylinesClosed)
{
  const Polylines in = hard_polylines<Point>(); // one open, one closed
  Polylines out;
  ASSERT_TRUE(read_text(GetParam(), written(GetParam(), in), out)) << written(GetParam(), in);
  expect_bitwise_equal(out, in);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NE(out[0].front(), out[0].back());
  EXPECT_EQ(out[1].front(), out[1].back());
}

TEST_P(LineFormat, AClosedPolylineWritesItsFirstPointOnce)
{
  const Polylines square = {{Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 0, 0)}};
  const std::string text = written(GetParam(), square);
  // Four distinct points, whatever the layout: each coordinate line "x y z" appears once.
  EXPECT_EQ(count(text, "0 0 0\n"), 1u) << text;
  Polylines out;
  ASSERT_TRUE(read_text(GetParam(), text, out));
  expect_bitwise_equal(out, square);
}

TEST_P(LineFormat, ZeroLengthPolylineOfTwoEqualPointsRoundTrips)
{
  const Polylines in = {{Point(0.1, 0.2, 0.3), Point(0.1, 0.2, 0.3)}, {Point(0, 0, 0), Point(1, 0, 0)}};
  Polylines out;
  ASSERT_TRUE(read_text(GetParam(), written(GetParam(), in), out));
  expect_bitwise_equal(out, in);
}

TEST_P(LineFormat, EmptySetRoundTripsToEmpty)
{
  Polylines out = {{Point(1, 1, 1), Point(2, 2, 2)}};
  ASSERT_TRUE(read_text(GetParam(), written(GetParam(), Polylines()), out));
  EXPECT_TRUE(out.empty());
}

TEST_P(LineFormat, LowerPrecisionGivesTheCoordinatesAsPrinted)
{
  const Polylines in = {{Point(1. / 3., -2. / 3., 123456.789), Point(0.1, 1e-7, 2)}};
  Polylines out;
  ASSERT_TRUE(read_text(GetParam(), written(GetParam(), in, 4), out));
  ASSERT_EQ(out.size(), 1u);
  ASSERT_EQ(out[0].size(), 2u);
  for(std::size_t j = 0; j < 2; ++j)
    for(int c = 0; c < 3; ++c) {
      char printed[64];
      std::snprintf(printed, sizeof(printed), "%.4g", in[0][j][c]);
      EXPECT_TRUE(same_bits(out[0][j][c], std::strtod(printed, nullptr))) << printed << " vs " << out[0][j][c];
    }
}

TEST_P(LineFormat, RefusesWhatThePolylinesFormatRefusesAndWritesNothing)
{
  for(const Polylines& in : {Polylines{{Point(1, 2, 3)}}, Polylines{{Point(0, 0, 0), Point(1, std::nan(""), 1)}}}) {
    std::ostringstream os;
    EXPECT_FALSE(GetParam().write(os, in, 17));
    EXPECT_EQ(os.str(), "");
  }
}

TEST_P(LineFormat, WriteLinesAndReadLinesChooseTheFormatByExtension)
{
  const std::string fname = temp_file(std::string("by_extension") + GetParam().extension);
  const Polylines in = hard_polylines<Point>();
  ASSERT_TRUE(FLIO::write_lines(fname, in));
  EXPECT_FALSE(std::ifstream(fname + ".tmp").good());
  std::ifstream is(fname);
  Polylines direct, dispatched;
  ASSERT_TRUE(GetParam().read(is, direct)); // the file is in the format of its extension
  expect_bitwise_equal(direct, in);
  ASSERT_TRUE(FLIO::read_lines(fname, dispatched));
  expect_bitwise_equal(dispatched, in);
  std::remove(fname.c_str());
}

TEST_P(LineFormat, TruncatedFilesAreRejected)
{
  if(std::string(GetParam().extension) == ".obj") GTEST_SKIP() << "OBJ has no counts: a prefix that ends at a line end is an OBJ file";
  const std::string text = written(GetParam(), hard_polylines<Point>());
  Polylines out;
  // Cut among the vertices: OBJ lines then refer to missing vertices, PLY and VTK miss counted tokens.
  EXPECT_FALSE(read_text(GetParam(), text.substr(0, text.size() / 2), out)) << text.substr(0, text.size() / 2);
}

INSTANTIATE_TEST_SUITE_P(Formats, LineFormat, ::testing::ValuesIn(line_formats),
                         [](const auto& info) { return std::string(info.param.extension + 1); });

TEST(LinesFormat, ExtensionsAreMatchedIgnoringCaseAndAnUnknownOneThrows)
{
  EXPECT_EQ(FLIO::lines_format("a/b.polylines.txt"), FLIO::Lines_format::POLYLINES);
  EXPECT_EQ(FLIO::lines_format("b.OBJ"), FLIO::Lines_format::OBJ);
  EXPECT_EQ(FLIO::lines_format("b.Ply"), FLIO::Lines_format::PLY);
  EXPECT_EQ(FLIO::lines_format("b.vtk"), FLIO::Lines_format::VTK);
  for(const char* bad : {"b.txt", "b.svg", "b", "obj", ".vtk", "b.vtp"}) {
    EXPECT_THROW(FLIO::lines_format(bad), std::invalid_argument) << bad;
    EXPECT_THROW(FLIO::write_lines(bad, Polylines()), std::invalid_argument) << bad;
  }
}

TEST(LinesFormat, AFailedWriteLeavesAnExistingFileAndNoTemporary)
{
  const std::string fname = temp_file("untouched.obj");
  const Polylines good = {{Point(0, 0, 0), Point(1, 1, 1)}};
  ASSERT_TRUE(FLIO::write_lines(fname, good));
  EXPECT_FALSE(FLIO::write_lines(fname, Polylines{{Point(1, 2, 3)}}));
  EXPECT_FALSE(std::ifstream(fname + ".tmp").good());
  Polylines out;
  ASSERT_TRUE(FLIO::read_lines(fname, out));
  expect_bitwise_equal(out, good);
  EXPECT_FALSE(FLIO::write_lines(temp_file("no_such_dir/x.vtk"), good));
  std::remove(fname.c_str());
}

TEST(ReadOBJLines, ReadsRelativeAndSlashIndicesAndSkipsOtherElements)
{
  Polylines out;
  ASSERT_TRUE(read_string("# a mesh with lines\nv 0 0 0\nv 1 0 0 0.5 0.5 0.5\nvn 0 0 1\nf 1 2 1\n"
                        "v 1 1 0\ng lines\nl -3 -2/2 -1\nl 3 1\n",
                          out, FLIO::read_OBJ_lines<Point>));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], (std::vector<Point>{Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0)}));
  EXPECT_EQ(out[1], (std::vector<Point>{Point(1, 1, 0), Point(0, 0, 0)}));
}

TEST(ReadOBJLines, RejectsBadIndicesAndVertices)
{
  for(const char* bad : {"v 0 0 0\nv 1 0 0\nl 1 3\n", "v 0 0 0\nv 1 0 0\nl 0 1\n", "v 0 0 0\nv 1 0 0\nl 1\n",
                         "v 0 0 0\nv 1 0 0\nl -3 1\n", "v 0 0 0\nv 1 0 0\nl 1 x\n", "v 0 0\nl 1 1\n",
                         "v 0 nan 0\nv 1 0 0\nl 1 2\n"}) {
    Polylines out;
    EXPECT_FALSE(read_string(bad, out, FLIO::read_OBJ_lines<Point>)) << bad;
  }
}

TEST(ReadPLYLines, ChainsEdgesInFileOrderAndSkipsOtherElements)
{
  Polylines out;
  ASSERT_TRUE(read_string("ply\nformat ascii 1.0\ncomment other tool\nelement vertex 4\nproperty float x\n"
                        "property uchar red\nproperty float y\nproperty float z\nelement face 1\n"
                        "property list uchar int vertex_indices\nelement edge 4\nproperty int vertex1\n"
                        "property int vertex2\nproperty uchar green\nend_header\n"
                        "0 9 0 0\n1 9 0 0\n1 9 1 0\n0 9 1 0\n3 0 1 2\n0 1 7\n1 2 7\n3 2 7\n1 3 7\n",
                          out, FLIO::read_PLY_lines<Point>));
  ASSERT_EQ(out.size(), 3u); // 0-1-2, then 3-2 (does not start at 2), then 1-3 (does not start at 2)
  EXPECT_EQ(out[0], (std::vector<Point>{Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0)}));
  EXPECT_EQ(out[1], (std::vector<Point>{Point(0, 1, 0), Point(1, 1, 0)}));
  EXPECT_EQ(out[2], (std::vector<Point>{Point(1, 0, 0), Point(0, 1, 0)}));
}

TEST(ReadPLYLines, AnEdgeBackToTheFirstVertexClosesTheChain)
{
  Polylines out;
  ASSERT_TRUE(read_string("ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                        "property double z\nelement edge 4\nproperty int vertex1\nproperty int vertex2\nend_header\n"
                        "0 0 0\n1 0 0\n1 1 0\n0 1\n1 2\n2 0\n0 1\n",
                          out, FLIO::read_PLY_lines<Point>));
  ASSERT_EQ(out.size(), 2u); // the loop 0-1-2-0, then 0-1 starts anew although it begins where the loop ends
  EXPECT_EQ(out[0].size(), 4u);
  EXPECT_EQ(out[0].front(), out[0].back());
  EXPECT_EQ(out[1], (std::vector<Point>{Point(0, 0, 0), Point(1, 0, 0)}));
}

TEST(ReadPLYLines, RejectsBinaryFilesBadHeadersAndBadIndices)
{
  const std::string vertices = "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string edge = "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n0 0 0\n1 0 0\n";
  for(const std::string bad : {"ply\nformat binary_little_endian 1.0\n" + vertices + edge + "0 1\n",
                               "ply\nformat ascii 1.0\n" + vertices + edge + "0 2\n",
                               "ply\nformat ascii 1.0\n" + vertices + edge + "0 -1\n",
                               "ply\nformat ascii 1.0\n" + vertices + edge + "0\n",
                               "ply\nformat ascii 1.0\nproperty float x\n" + vertices + edge + "0 1\n",
                               "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n" + edge + "0 1\n",
                               "ply\nformat ascii 1.0\nelement thing 1000000000000\n" + vertices + edge + "0 1\n",
                               std::string("ply\n") + vertices + edge + "0 1\n"}) {
    Polylines out;
    EXPECT_FALSE(read_string(bad, out, FLIO::read_PLY_lines<Point>)) << bad;
  }
}

TEST(ReadVTKLines, SkipsOtherCellsAndStopsAtAttributes)
{
  Polylines out;
  ASSERT_TRUE(read_string("# vtk DataFile Version 2.0\nfrom elsewhere\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
                        "0 0 0 1 0 0\n1 1 0\nVERTICES 1 2\n1 0\nLINES 2 7\n3 0 1 2\n2 2 0\nPOLYGONS 1 4 3 0 1 2\n"
                        "POINT_DATA 3\nSCALARS s float 1\nLOOKUP_TABLE default\n0 1 2\n",
                          out, FLIO::read_VTK_lines<Point>));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], (std::vector<Point>{Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0)}));
  EXPECT_EQ(out[1], (std::vector<Point>{Point(1, 1, 0), Point(0, 0, 0)}));
}

TEST(ReadVTKLines, RejectsBinaryOtherDatasetsVersion5AndBadCells)
{
  const std::string head = "# vtk DataFile Version 3.0\nt\n";
  const std::string points = "DATASET POLYDATA\nPOINTS 2 double\n0 0 0 1 0 0\n";
  for(const std::string bad : {head + "BINARY\n" + points + "LINES 1 3\n2 0 1\n",
                               head + "ASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 2 double\n0 0 0 1 0 0\n",
                               head + "ASCII\n" + points + "LINES 2 4\nOFFSETS vtktypeint64\n0 2\n",
                               head + "ASCII\n" + points + "LINES 1 4\n2 0 1\n",
                               head + "ASCII\n" + points + "LINES 1 3\n2 0 2\n",
                               head + "ASCII\n" + points + "LINES 1 2\n1 0\n",
                               head + "ASCII\n" + points + "LINES 1 3\n2 0\n",
                               head + "ASCII\nDATASET POLYDATA\nPOINTS 2 double\n0 0 0 1 0 inf\nLINES 1 3\n2 0 1\n",
                               "# not vtk\nt\nASCII\n" + points + "LINES 1 3\n2 0 1\n"}) {
    Polylines out;
    EXPECT_FALSE(read_string(bad, out, FLIO::read_VTK_lines<Point>)) << bad;
  }
}
