// Batch mode of the command-line tool (`feature_lines --batch`, examples/Feature_lines/batch.h) and
// the record of a run (`--record`, run_record.h): one JSON line per input, outputs of the good
// inputs only, the exit status, the limits of a run.
#include <CGAL/Feature_lines/IO/polylines.h>

#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "batch.h"
#include "run_record.h"

namespace fs = std::filesystem;
typedef CGAL::Simple_cartesian<double>::Point_3 Point;

namespace {

// ---- a reader of records: one flat JSON object of strings, numbers and nulls --------------------

struct Json_value
{
  bool is_null = false;
  bool is_string = false;
  std::string text; // the string, or the number as written
  double number() const { return std::stod(text); }
};
typedef std::map<std::string, Json_value> Record;

std::string parse_json_string(const std::string& s, std::size_t& i)
{
  if(s.at(i++) != '"') throw std::runtime_error("expected a string");
  std::string out;
  for(char c; (c = s.at(i++)) != '"';) {
    if(static_cast<unsigned char>(c) < 0x20) throw std::runtime_error("control character in a string");
    if(c != '\\') { out += c; continue; }
    const char e = s.at(i++);
    const std::map<char, char> simple = {{'"', '"'}, {'\\', '\\'}, {'/', '/'}, {'n', '\n'}, {'t', '\t'}, {'r', '\r'}, {'b', '\b'}, {'f', '\f'}};
    if(simple.count(e)) out += simple.at(e);
    else if(e == 'u') {
      const unsigned code = unsigned(std::stoul(s.substr(i, 4), nullptr, 16));
      if(code > 0xff) throw std::runtime_error("\\u escape beyond one byte");
      out += char(code);
      i += 4;
    }
    else throw std::runtime_error(std::string("bad escape \\") + e);
  }
  return out;
}

Record parse_record(const std::string& line)
{
  Record r;
  std::size_t i = 0;
  const auto skip_spaces = [&] { while(i < line.size() && line[i] == ' ') ++i; };
  const auto expect = [&](char c) {
    skip_spaces();
    if(line.at(i++) != c) throw std::runtime_error(std::string("expected '") + c + "' in " + line);
  };
  expect('{');
  for(bool more = true; more;) {
    skip_spaces();
    const std::string key = parse_json_string(line, i);
    expect(':');
    skip_spaces();
    Json_value v;
    if(line.at(i) == '"') { v.is_string = true; v.text = parse_json_string(line, i); }
    else if(line.compare(i, 4, "null") == 0) { v.is_null = true; i += 4; }
    else {
      const std::size_t end = line.find_first_not_of("-+.0123456789eE", i);
      v.text = line.substr(i, end - i);
      i = end;
      if(v.text.empty()) throw std::runtime_error("expected a value in " + line);
    }
    if(!r.emplace(key, v).second) throw std::runtime_error("key twice: " + key);
    skip_spaces();
    more = line.at(i) == ',';
    ++i;
  }
  if(line[i - 1] != '}' || i != line.size()) throw std::runtime_error("not one object: " + line);
  return r;
}

// ---- running the tool -----------------------------------------------------------------------------

struct Tool_run
{
  int exit_code = -1; // -1 if it did not exit normally
  std::vector<std::string> stdout_lines, stderr_lines;
};

std::vector<std::string> lines_of(const fs::path& file)
{
  std::vector<std::string> lines;
  std::ifstream is(file);
  for(std::string line; std::getline(is, line);) lines.push_back(line);
  return lines;
}

// A fresh folder for the current test (ctest runs the tests of this file in parallel processes).
fs::path fresh_folder()
{
  const fs::path d = fs::path(testing::TempDir()) / ("fl_batch_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

Tool_run run_tool(const std::string& arguments, const fs::path& folder)
{
  const fs::path out = folder / "stdout.txt", err = folder / "stderr.txt";
  const int status = std::system((std::string(FEATURE_LINES_TOOL) + " " + arguments + " > " + quoted(out) + " 2> " + quoted(err)).c_str());
  Tool_run r;
  if(WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  r.stdout_lines = lines_of(out);
  r.stderr_lines = lines_of(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

// The records by input; fails the test on a line that is not a record or an input given twice.
std::map<std::string, Record> records_by_input(const std::vector<std::string>& lines)
{
  std::map<std::string, Record> records;
  for(const std::string& line : lines) {
    try {
      const Record r = parse_record(line);
      EXPECT_TRUE(records.emplace(r.at("input").text, r).second) << "two records of " << r.at("input").text;
    } catch(const std::exception& e) {
      ADD_FAILURE() << "not a record: " << line << " (" << e.what() << ")";
    }
  }
  return records;
}

void write_file(const fs::path& path, const std::string& content) { std::ofstream(path, std::ios::binary) << content; }

std::set<std::string> file_names_in(const fs::path& folder)
{
  std::set<std::string> names;
  for(const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

double total_length(const std::vector<std::vector<Point> >& lines)
{
  double length = 0.;
  for(const auto& l : lines)
    for(std::size_t i = 1; i < l.size(); ++i) length += std::sqrt(CGAL::squared_distance(l[i - 1], l[i]));
  return length;
}

// ---- inputs -----------------------------------------------------------------------------------------

const std::string cube_off = "OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                             "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n"
                             "3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";
const std::string octahedron_obj = "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
                                   "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
const std::string tetrahedron_ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                    "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                                    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const std::string box_of_quads_off = "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                                     "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

// A flat n x n grid of 2 n^2 triangles in the unit square.
std::string grid_off(int n)
{
  std::ostringstream os;
  os << "OFF\n" << (n + 1) * (n + 1) << " " << 2 * n * n << " 0\n";
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) os << double(i) / n << " " << double(j) / n << " " << 0.01 * ((i * 7 + j * 3) % 5) << "\n";
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      os << "3 " << a << " " << b << " " << c << "\n3 " << a << " " << c << " " << d << "\n";
    }
  return os.str();
}

const char* const fast_run = "--refinement 0.05"; // passed to each run: small refined meshes

// A batch over D/in holding grid_off(40) only, outputs in D/out; its one record.
Record batch_over_a_grid(const fs::path& d, const std::string& options)
{
  fs::create_directories(d / "in");
  write_file(d / "in" / "grid.off", grid_off(40));
  const Tool_run r = run_tool("--batch " + quoted(d / "in") + " --out-dir " + quoted(d / "out") + " " + options, d);
  EXPECT_EQ(r.exit_code, 3);
  if(r.stdout_lines.size() != 1u) throw std::runtime_error("not one record but " + std::to_string(r.stdout_lines.size()));
  return parse_record(r.stdout_lines[0]);
}

} // namespace

// ---- the record -----------------------------------------------------------------------------------

TEST(Record, StringsAreEscapedAndNonFiniteNumbersAreNull)
{
  EXPECT_EQ(json_string("a\"b\\c\nd\te\x01\x1f"), "\"a\\\"b\\\\c\\nd\\te\\u0001\\u001f\"");
  EXPECT_EQ(json_string("\xe2\x82\xac ok, \xff\xe2\x82 not UTF-8"), "\"\xe2\x82\xac ok, \\u00ff\\u00e2\\u0082 not UTF-8\"");
  EXPECT_EQ(json_number(std::nan(""), 6), "null");
  EXPECT_EQ(json_number(HUGE_VAL, 6), "null");
  Run_record r;
  r.input = "x\"y.off";
  const Record parsed = parse_record(to_json_line(r));
  EXPECT_EQ(parsed.at("input").text, "x\"y.off");
  for(const char* key : {"vertices", "regime", "lines", "total_length"}) EXPECT_TRUE(parsed.at(key).is_null) << key;
  EXPECT_EQ(parsed.at("status").text, "failed");
  EXPECT_EQ(parsed.size(), 9u);
}

TEST(Record, ASingleRunPrintsOneLineOkOrFailed)
{
  const fs::path d = fresh_folder();
  write_file(d / "cube.off", cube_off);
  write_file(d / "empty.off", "");
  const Tool_run ok = run_tool(quoted(d / "cube.off") + " -o " + quoted(d / "cube.polylines.txt") + " --record " + fast_run, d);
  EXPECT_EQ(ok.exit_code, 0);
  ASSERT_EQ(ok.stdout_lines.size(), 1u);
  const Record good = parse_record(ok.stdout_lines[0]);
  EXPECT_EQ(good.at("status").text, "ok");
  EXPECT_EQ(good.at("vertices").number(), 8);
  const Tool_run bad = run_tool(quoted(d / "empty.off") + " -o " + quoted(d / "empty.polylines.txt") + " --record --quiet", d);
  EXPECT_EQ(bad.exit_code, 1);
  ASSERT_EQ(bad.stdout_lines.size(), 1u);
  const Record failed = parse_record(bad.stdout_lines[0]);
  EXPECT_EQ(failed.at("status").text, "failed");
  ASSERT_EQ(bad.stderr_lines.size(), 1u);
  EXPECT_EQ("feature_lines: " + failed.at("error").text, bad.stderr_lines[0]) << "the record has the error message";
}

// ---- batch mode -------------------------------------------------------------------------------------

TEST(Batch, DirectoryGivesOneRecordPerMeshFileMalformedFailedAndOutputsOfTheOthers)
{
  const fs::path d = fresh_folder(), in = d / "in", out = d / "out";
  fs::create_directories(in);
  const std::map<std::string, std::size_t> good = {
      {"cube.off", 8}, {"octahedron.obj", 6}, {"tetrahedron.ply", 4}, {"box \"of\" quads\\.off", 8}};
  write_file(in / "cube.off", cube_off);
  write_file(in / "octahedron.obj", octahedron_obj);
  write_file(in / "tetrahedron.ply", tetrahedron_ply);
  write_file(in / "box \"of\" quads\\.off", box_of_quads_off);
  const std::vector<std::pair<std::string, std::string> > malformed = {
      {"empty.off", ""},
      {"truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1"},
      {"prose.obj", "This is not a mesh.\n"},
      {"index_out_of_range.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                 "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 70000\n"},
      {"no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"}};
  for(const auto& [name, content] : malformed) write_file(in / name, content);
  write_file(in / "notes.txt", "not a mesh file name: no record\n");

  const Tool_run r = run_tool("--batch " + quoted(in) + " --out-dir " + quoted(out) + " --jobs 2 " + fast_run, d);
  EXPECT_EQ(r.exit_code, 3) << "some failed";
  EXPECT_TRUE(r.stderr_lines.empty()) << "no progress when stderr is not a terminal: " << r.stderr_lines.front();
  EXPECT_EQ(r.stdout_lines.size(), good.size() + malformed.size());
  const auto records = records_by_input(r.stdout_lines);
  std::set<std::string> outputs;
  for(const auto& [name, vertices] : good) {
    const std::string input = (in / name).string();
    ASSERT_TRUE(records.count(input)) << input;
    const Record& rec = records.at(input);
    EXPECT_EQ(rec.at("status").text, "ok") << name << ": " << rec.at("error").text;
    EXPECT_EQ(rec.at("error").text, "") << name;
    EXPECT_EQ(rec.at("vertices").number(), double(vertices)) << name;
    EXPECT_EQ(rec.at("regime").text, "clean coarse") << name; // plain polyhedra
    EXPECT_GT(rec.at("peak_mb").number(), 0.) << name;
    EXPECT_GE(rec.at("seconds").number(), 0.) << name;
    const std::string output = fs::path(name).stem().string() + ".polylines.txt";
    std::vector<std::vector<Point> > lines;
    ASSERT_TRUE(CGAL::Feature_lines::IO::read_polylines((out / output).string(), lines)) << output;
    EXPECT_GE(lines.size(), 1u) << name << ": a polyhedron has creases";
    EXPECT_EQ(rec.at("lines").number(), double(lines.size())) << name;
    EXPECT_NEAR(rec.at("total_length").number(), total_length(lines), 1e-6 * total_length(lines)) << name;
    outputs.insert(output);
  }
  for(const auto& [name, content] : malformed) {
    const std::string input = (in / name).string();
    ASSERT_TRUE(records.count(input)) << input;
    const Record& rec = records.at(input);
    EXPECT_EQ(rec.at("status").text, "failed") << name;
    EXPECT_NE(rec.at("error").text, "") << name;
    EXPECT_TRUE(rec.at("lines").is_null && rec.at("total_length").is_null) << name;
  }
  EXPECT_EQ(file_names_in(out), outputs) << "the outputs of the good inputs, nothing else (no temporary)";
}

TEST(Batch, ListGivesItsPathsAsWrittenAndAllOkExitsZero)
{
  const fs::path d = fresh_folder();
  write_file(d / "cube.off", cube_off);
  write_file(d / "octahedron.obj", octahedron_obj);
  const std::string cube = (d / "cube.off").string(), octahedron = (d / "octahedron.obj").string();
  write_file(d / "list.txt", cube + "\n\n" + octahedron + "\r\n");
  const Tool_run r = run_tool("--batch " + quoted(d / "list.txt") + " --out-dir " + quoted(d / "out") + " " + fast_run, d);
  EXPECT_EQ(r.exit_code, 0);
  const auto records = records_by_input(r.stdout_lines);
  EXPECT_EQ(r.stdout_lines.size(), 2u);
  ASSERT_TRUE(records.count(cube) && records.count(octahedron));
  EXPECT_EQ(records.at(cube).at("status").text, "ok");
  EXPECT_EQ(records.at(octahedron).at("status").text, "ok");
  EXPECT_EQ(file_names_in(d / "out"), (std::set<std::string>{"cube.polylines.txt", "octahedron.polylines.txt"}));
}

TEST(Batch, ProgressOnATerminalNamesEachFinishedInput)
{
  if(std::system("script -qec true /dev/null > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "no script(1) (util-linux) or no pseudo-terminal to give the tool a terminal";
  const fs::path d = fresh_folder();
  fs::create_directories(d / "in");
  write_file(d / "in" / "cube.off", cube_off);
  write_file(d / "in" / "octahedron.obj", octahedron_obj);
  const std::string batch = std::string(FEATURE_LINES_TOOL) + " --batch " + quoted(d / "in") + " --out-dir " + quoted(d / "out") + " " + fast_run;
  ASSERT_EQ(std::system(("script -qec \"" + batch + "\" /dev/null > " + quoted(d / "terminal.txt")).c_str()), 0);
  std::ifstream is(d / "terminal.txt");
  const std::string terminal((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  EXPECT_NE(terminal.find("[1/2] cube.off"), std::string::npos) << terminal;
  EXPECT_NE(terminal.find("[2/2] octahedron.obj"), std::string::npos) << terminal;
}

TEST(Batch, InputsOfTheSameStemGetDistinctOutputsUntilTheFileNameIsTakenToo)
{
  const fs::path d = fresh_folder();
  const std::vector<std::pair<fs::path, std::string> > inputs = {
      {d / "a" / "shape.off", cube_off}, {d / "a" / "shape.ply", tetrahedron_ply},
      {d / "b" / "shape.off", cube_off}, {d / "c" / "shape.off", cube_off}};
  std::string list;
  for(const auto& [path, content] : inputs) {
    fs::create_directories(path.parent_path());
    write_file(path, content);
    list += path.string() + "\n";
  }
  write_file(d / "list.txt", list);
  const Tool_run r = run_tool("--batch " + quoted(d / "list.txt") + " --out-dir " + quoted(d / "out") + " " + fast_run, d);
  EXPECT_EQ(r.exit_code, 3);
  const auto records = records_by_input(r.stdout_lines);
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(records.at(inputs[0].first.string()).at("status").text, "ok");
  EXPECT_EQ(records.at(inputs[1].first.string()).at("vertices").number(), 4);
  EXPECT_EQ(records.at(inputs[2].first.string()).at("status").text, "ok");
  const Record& clash = records.at(inputs[3].first.string());
  EXPECT_EQ(clash.at("status").text, "failed");
  EXPECT_NE(clash.at("error").text.find("same file name"), std::string::npos) << clash.at("error").text;
  EXPECT_EQ(file_names_in(d / "out"),
            (std::set<std::string>{"shape.polylines.txt", "shape.ply.polylines.txt", "shape.off.polylines.txt"}));
}

TEST(Batch, RunOverTheTimeLimitIsKilledRecordedAndLeavesNoOutput)
{
  const fs::path d = fresh_folder(), out = d / "out";
  fs::create_directories(out);
  write_file(out / "grid.polylines.txt", "the output of an earlier batch\n");
  const double limit_s = 0.5; // the run needs seconds: --loop 4 makes 819200 faces
  const Record rec = batch_over_a_grid(d, "--loop 4 --time-limit " + std::to_string(limit_s));
  EXPECT_EQ(rec.at("status").text, "failed");
  EXPECT_NE(rec.at("error").text.find("time limit"), std::string::npos) << rec.at("error").text;
  EXPECT_LT(rec.at("seconds").number(), limit_s + 2.) << "killed soon after the limit";
  EXPECT_TRUE(file_names_in(out).empty()) << "neither a partial nor an old output";
}

TEST(Batch, RunOverTheMemoryLimitFailsOutOfMemory)
{
  if(!batch::address_space_limit_possible) GTEST_SKIP() << "AddressSanitizer needs more address space than any limit";
  const fs::path d = fresh_folder();
  const int limit_mb = 200; // --loop 4 makes 819200 faces: more than 200 MiB
  const Record rec = batch_over_a_grid(d, "--loop 4 --max-memory-mb " + std::to_string(limit_mb));
  EXPECT_EQ(rec.at("status").text, "failed");
  EXPECT_NE(rec.at("error").text.find("out of memory"), std::string::npos) << rec.at("error").text;
  EXPECT_LT(rec.at("peak_mb").number(), limit_mb);
  EXPECT_TRUE(file_names_in(d / "out").empty());
}

TEST(Batch, UsageErrorsExitTwoAndFatalErrorsOneBeforeAnyRun)
{
  const fs::path d = fresh_folder(), out = d / "out";
  write_file(d / "cube.off", cube_off);
  const std::string batch = "--batch " + quoted(d) + " ";
  for(const std::string usage_error : {"", "--out-dir", "-o x.polylines.txt", "--svg x.svg", "--alpha abc", "second.off",
                                       "--format stl", "--jobs 0", "--jobs 1.5", "--max-memory-mb -1", "--time-limit nan"}) {
    const std::string arguments = batch + (usage_error == "" ? "" : "--out-dir " + quoted(out) + " " + usage_error);
    const Tool_run r = run_tool(usage_error == "--out-dir" ? batch + "--out-dir" : arguments, d);
    EXPECT_EQ(r.exit_code, 2) << usage_error;
    EXPECT_TRUE(r.stdout_lines.empty()) << usage_error;
    ASSERT_FALSE(r.stderr_lines.empty()) << usage_error;
    EXPECT_EQ(r.stderr_lines[0].rfind("feature_lines: ", 0), 0u) << usage_error << ": " << r.stderr_lines[0];
    EXPECT_FALSE(fs::exists(out)) << usage_error;
  }
  const Tool_run missing = run_tool("--batch " + quoted(d / "missing") + " --out-dir " + quoted(out), d);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.stderr_lines.size(), 1u);
  write_file(d / "a_file", "");
  const Tool_run not_a_folder = run_tool(batch + "--out-dir " + quoted(d / "a_file"), d);
  EXPECT_EQ(not_a_folder.exit_code, 1);
  EXPECT_EQ(not_a_folder.stderr_lines.size(), 1u);
}
