// Copyright (c) 2026 CGAL Feature Lines contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A check of a PLY or OFF file before CGAL 5.5's readers see it: every count in the file must fit
// in the bytes that follow it, so that a forged count fails at once instead of making the reader
// allocate gigabytes (or loop for ever), and the PLY vertex indices that Surface_mesh's reader uses
// unchecked must be in range. The header and the ASCII values must be ones that CGAL reads as the check
// does, so that what the check walks is what CGAL reads.

#ifndef CGAL_FEATURE_LINES_IO_MESH_FILE_CHECK_H
#define CGAL_FEATURE_LINES_IO_MESH_FILE_CHECK_H

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_lines {
namespace IO {
namespace internal {

// The number of decimal digits of the largest count read from a header (more is an error).
constexpr std::size_t max_count_digits = 18;

inline bool parse_header_count(const std::string& word, unsigned long long& n)
{
  if(word.empty() || word.size() > max_count_digits || word.find_first_not_of("0123456789") != std::string::npos)
    return false;
  n = std::stoull(word);
  return true;
}

struct PLY_property_layout
{
  std::string name;
  bool list = false;
  int count_bytes = 0; // of a list's length
  bool count_signed = false;
  int bytes = 0;       // of a scalar, or of each list item
  bool item_signed = false, item_integer = false;
};

// Whether Surface_mesh's PLY reader takes the values of `p` in element `element` as vertex indices.
inline bool is_vertex_index(const std::string& element, const PLY_property_layout& p)
{
  if(element == "face" || element == "faces") return p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
  if(element == "edge") return !p.list && (p.name == "vertex1" || p.name == "vertex2");
  if(element == "halfedge") return !p.list && (p.name == "source" || p.name == "target");
  return false;
}

struct PLY_element_layout
{
  std::string name;
  unsigned long long count = 0;
  std::vector<PLY_property_layout> properties;
};

// The size in bytes of a PLY scalar type, 0 if unknown; `is_signed` and `is_integer` say which kind.
inline int PLY_type_bytes(const std::string& type, bool& is_signed, bool& is_integer)
{
  static const std::map<std::string, int> sizes = {
      {"char", -1}, {"int8", -1}, {"uchar", 1}, {"uint8", 1}, {"short", -2}, {"int16", -2}, {"ushort", 2},
      {"uint16", 2}, {"int", -4}, {"int32", -4}, {"uint", 4}, {"uint32", 4}, {"float", 0}, {"float32", 0},
      {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  if(it == sizes.end()) return 0;
  is_integer = type.find("float") == std::string::npos && type != "double";
  is_signed = it->second < 0;
  return it->second == 0 ? 4 : std::abs(it->second);
}

// Reads one unsigned or signed integer of `bytes` bytes; false at the end of the file.
inline bool read_binary_count(std::istream& is, int bytes, bool is_signed, bool big_endian, long long& value)
{
  unsigned char b[8];
  if(!is.read(reinterpret_cast<char*>(b), bytes)) return false;
  unsigned long long u = 0;
  for(int i = 0; i < bytes; ++i) u |= static_cast<unsigned long long>(b[big_endian ? bytes - 1 - i : i]) << (8 * i);
  if(is_signed && (u >> (8 * bytes - 1)) != 0) u |= ~0ull << (8 * bytes); // sign extension
  value = static_cast<long long>(u);
  return true;
}

// The bytes left from the stream's position to the end of a file of `file_size` bytes.
inline unsigned long long bytes_left(std::istream& is, unsigned long long file_size)
{
  const auto at = static_cast<unsigned long long>(is.tellg());
  return at <= file_size ? file_size - at : 0;
}

// The next whitespace-separated token, read from the stream's buffer (fast on large files).
inline bool next_ascii_token(std::istream& is, std::string& token)
{
  token.clear();
  std::streambuf& buffer = *is.rdbuf();
  int c = buffer.sgetc();
  while(c != std::char_traits<char>::eof() && std::isspace(c)) c = buffer.snextc();
  while(c != std::char_traits<char>::eof() && !std::isspace(c)) {
    token.push_back(char(c));
    c = buffer.snextc();
  }
  return !token.empty();
}

// The line as an error message shows it: at most 40 characters, each unprintable one as '?'.
inline std::string printable(const std::string& line)
{
  std::string shown = line.substr(0, 40);
  for(char& c : shown)
    if(!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return line.size() > 40 ? shown + "..." : shown;
}

// Whether `token` is a number that CGAL 5.5's ASCII reader (`operator>>`) consumes whole: an optional
// sign and digits for an integer type; for a floating-point type, digits with an optional decimal
// point and an optional exponent.
inline bool is_ascii_number(const std::string& token, bool integer)
{
  const auto digits = [&](std::size_t& i) {
    const std::size_t first = i;
    while(i < token.size() && std::isdigit(static_cast<unsigned char>(token[i]))) ++i;
    return i - first;
  };
  std::size_t i = !token.empty() && (token[0] == '-' || token[0] == '+') ? 1 : 0;
  std::size_t mantissa = digits(i);
  if(!integer && i < token.size() && token[i] == '.') mantissa += digits(++i);
  if(mantissa == 0) return false;
  if(!integer && i < token.size() && (token[i] == 'e' || token[i] == 'E')) {
    if(++i < token.size() && (token[i] == '-' || token[i] == '+')) ++i;
    if(digits(i) == 0) return false;
  }
  return i == token.size();
}

// The largest list length that a count of `p`'s type holds.
inline unsigned long long max_list_length(const PLY_property_layout& p)
{
  return (1ull << (8 * p.count_bytes - (p.count_signed ? 1 : 0))) - 1;
}

// The types of the properties that CGAL 5.5's Surface_mesh reader takes by name, each through a cast
// to the type it expects (a null pointer where the file's type differs), must be those types:
// - of vertices, x y z nx ny nz are of a floating-point type, all float if one of x y z is (the reader
//   then takes all six as float, as double otherwise); red green blue, of vertices and faces, are uchar;
// - of faces, `vertex_indices` and `vertex_index` are lists of 32-bit integers;
// - of edges and halfedges, vertex1 vertex2 and source target are integers of the type of the last
//   such face list before them, which sets the flag that the reader reads them through.
// An element with items needs what the reader reads of it: a face element one such list, an edge or
// halfedge element both its vertices and a face list before it. The reader sets its flags from the
// header of every element, with items or not.
inline bool PLY_Surface_mesh_types(const std::vector<PLY_element_layout>& elements, std::string& error)
{
  const auto named = [](const std::string& name, std::initializer_list<const char*> names) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  bool float_points = false;
  for(const PLY_element_layout& e : elements)
    if(e.name == "vertex" || e.name == "vertices")
      for(const PLY_property_layout& p : e.properties)
        float_points = float_points || (named(p.name, {"x", "y", "z"}) && !p.list && !p.item_integer && p.bytes == 4);
  const PLY_property_layout* face_index = nullptr; // the last face list of vertex indices so far
  for(const PLY_element_layout& e : elements) {
    const bool vertex = e.name == "vertex" || e.name == "vertices", face = e.name == "face" || e.name == "faces";
    const bool edge = e.name == "edge", halfedge = e.name == "halfedge";
    int vertices_of_edge = 0;
    bool face_list = false;
    for(const PLY_property_layout& p : e.properties) {
      const auto refuse = [&](const std::string& what) {
        error = "PLY property '" + p.name + "' of element '" + e.name + "' is not " + what;
        return false;
      };
      if(vertex && named(p.name, {"x", "y", "z", "nx", "ny", "nz"}) &&
         (p.list || p.item_integer || (float_points && p.bytes != 4)))
        return refuse(float_points ? "a float, as one of x y z is" : "a float or a double");
      if((vertex || face) && named(p.name, {"red", "green", "blue"}) && (p.list || p.bytes != 1 || p.item_signed))
        return refuse("a uchar");
      if(face && named(p.name, {"vertex_indices", "vertex_index"})) {
        if(!p.list || p.bytes != 4 || !p.item_integer) return refuse("a list of 32-bit integers");
        face_index = &p;
        face_list = true;
      }
      if((edge && named(p.name, {"vertex1", "vertex2"})) || (halfedge && named(p.name, {"source", "target"}))) {
        if(!face_index) return refuse("after a face element with a list 'vertex_indices'");
        if(p.list || p.bytes != 4 || !p.item_integer || p.item_signed != face_index->item_signed)
          return refuse(std::string(face_index->item_signed ? "an int" : "a uint") + ", the type of the face list before it");
        ++vertices_of_edge;
      }
    }
    if(e.count == 0) continue;
    if(face && !face_list) {
      error = "PLY element '" + e.name + "' has no list 'vertex_indices' of 32-bit integers";
      return false;
    }
    if((edge || halfedge) && (!face_index || vertices_of_edge != 2)) {
      error = "PLY element '" + e.name + "' needs " + (edge ? "vertex1 and vertex2" : "source and target") +
              " and a face element with a list 'vertex_indices' before it";
      return false;
    }
  }
  return true;
}

// The header as CGAL 5.5's PLY_reader::init() reads it. Every line that CGAL would read otherwise, or
// skip, is refused: line 1 is `ply`, line 2 `format <format> <version>`, and the others are
// `comment ...`, `obj_info ...`, `element <name> <count>`, `property <type> <name>`,
// `property list <count type> <type> <name>` and `end_header`, each of known types.
inline bool PLY_header(std::istream& is, unsigned long long file_size, std::string& format,
                       std::vector<PLY_element_layout>& elements, std::string& error)
{
  std::string line, word;
  for(std::size_t number = 1; std::getline(is, line); ++number) {
    std::istringstream stream(line);
    std::vector<std::string> words;
    while(stream >> word) words.push_back(word);
    const std::string keyword = words.empty() ? std::string() : words[0];
    const auto refuse = [&](const std::string& why) {
      error = "PLY header line " + std::to_string(number) + " '" + printable(line) + "' not understood" +
              (why.empty() ? std::string() : ": " + why);
      return false;
    };
    if(number == 1) {
      if(words.size() != 1 || keyword != "ply") return refuse("not 'ply'");
      continue;
    }
    if(number == 2) {
      if(words.size() != 3 || keyword != "format") return refuse("not 'format <format> <version>'");
      format = words[1];
      if(format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        return refuse("unknown format");
      continue;
    }
    if(keyword == "comment" || keyword == "obj_info") continue;
    if(keyword == "end_header" && words.size() == 1) return PLY_Surface_mesh_types(elements, error);
    if(keyword == "element" && words.size() == 3) {
      elements.push_back({words[1], 0, {}});
      if(!parse_header_count(words[2], elements.back().count) || elements.back().count > file_size) {
        error = "PLY element '" + words[1] + "' has an invalid count '" + words[2] + "' for a file of " +
                std::to_string(file_size) + " bytes";
        return false;
      }
      continue;
    }
    const bool list = words.size() == 5 && words[1] == "list";
    if(keyword != "property" || (words.size() != 3 && !list)) return refuse("");
    if(elements.empty()) return refuse("a property before any element");
    PLY_property_layout p;
    p.list = list;
    p.name = words.back();
    const std::string& type = words[list ? 3 : 1];
    if(list) {
      bool is_integer = false;
      p.count_bytes = PLY_type_bytes(words[2], p.count_signed, is_integer);
      if(p.count_bytes == 0 || !is_integer) return refuse("a list count of type '" + words[2] + "'");
    }
    p.bytes = PLY_type_bytes(type, p.item_signed, p.item_integer);
    if(p.bytes == 0) return refuse("unknown type '" + type + "'");
    for(const PLY_property_layout& q : elements.back().properties)
      if(q.name == p.name) return refuse("a second property '" + p.name + "'");
    elements.back().properties.push_back(p);
  }
  error = "PLY header without end_header";
  return false;
}

// One scalar of `p`, skipped or, for a vertex index, read and checked against the vertices so far.
inline bool PLY_scalar(std::istream& is, bool binary, bool big_endian, const PLY_property_layout& p,
                       bool index, unsigned long long vertices, std::string& token, std::string& error)
{
  long long value = 0;
  if(binary) {
    if(!index) return bool(is.ignore(p.bytes)) && is.gcount() == p.bytes;
    if(!read_binary_count(is, p.bytes, p.item_signed, big_endian, value)) return false;
  } else {
    if(!next_ascii_token(is, token)) return false;
    if(!is_ascii_number(token, p.item_integer) || (index && token.size() > max_count_digits)) {
      error = "PLY " + std::string(index ? "vertex index" : "value") + " '" + printable(token) + "' of property '" +
              p.name + "' is not " + (p.item_integer ? "an integer" : "a number") + " of its type";
      return false;
    }
    if(!index) return true;
    value = std::stoll(token);
  }
  if(value < 0 || static_cast<unsigned long long>(value) >= vertices) {
    error = "PLY vertex index " + std::to_string(value) + " is out of range (" + std::to_string(vertices) + " vertices)";
    return false;
  }
  return true;
}

// Walks the body: every element count and every list length must fit in the bytes left, and every
// vertex index must name one of the vertices before it.
inline bool PLY_body(std::istream& is, unsigned long long file_size, bool binary, bool big_endian,
                     const std::vector<PLY_element_layout>& elements, std::string& error)
{
  std::string token;
  unsigned long long vertices = 0; // read so far
  for(const PLY_element_layout& e : elements) {
    unsigned long long least_bytes = 0; // of one element: a scalar per byte, or one token and a blank in ASCII
    for(const PLY_property_layout& p : e.properties) least_bytes += binary ? (p.list ? p.count_bytes : p.bytes) : 2;
    if(e.count > 0 && e.properties.empty()) { error = "PLY element '" + e.name + "' has a count but no property"; return false; }
    if(least_bytes > 0 && e.count > (bytes_left(is, file_size) + 1) / least_bytes) {
      error = "PLY element '" + e.name + "' count " + std::to_string(e.count) + " exceeds the file size";
      return false;
    }
    for(unsigned long long i = 0; i < e.count; ++i) {
      for(const PLY_property_layout& p : e.properties) {
        long long n = 1; // the scalars to skip
        if(p.list) {
          bool ok = false;
          if(binary) ok = read_binary_count(is, p.count_bytes, p.count_signed, big_endian, n);
          else ok = next_ascii_token(is, token) && token.find_first_not_of("0123456789") == std::string::npos &&
                    token.size() <= max_count_digits && (n = std::stoll(token), true);
          // CGAL reads an ASCII length into a short for a char type, and casts it to the length's type.
          if(!ok || n < 0 || static_cast<unsigned long long>(n) > max_list_length(p)) {
            error = "PLY element '" + e.name + "' has a list length that is missing, negative or beyond its type";
            return false;
          }
          // Checked against the whole file here (cheap); skipping the items below finds a file that ends early.
          const unsigned long long need = binary ? static_cast<unsigned long long>(n) * p.bytes : 2 * static_cast<unsigned long long>(n);
          if(need > file_size + 1) {
            error = "PLY element '" + e.name + "' has a list of " + std::to_string(n) + " items, more than the file holds";
            return false;
          }
        }
        const bool index = is_vertex_index(e.name, p);
        if(binary && !index) {
          if(!is.ignore(static_cast<std::streamsize>(n * p.bytes)) || is.gcount() != n * p.bytes) {
            error = "PLY file is shorter than its header says";
            return false;
          }
        } else {
          for(long long k = 0; k < n; ++k)
            if(!PLY_scalar(is, binary, big_endian, p, index, vertices, token, error)) {
              if(error.empty()) error = "PLY file is shorter than its header says";
              return false;
            }
        }
      }
    }
    if(e.name == "vertex" || e.name == "vertices") vertices += e.count;
  }
  return true;
}

// Opens `fname` for reading from its start, and gives its size in bytes.
inline bool open_and_measure(const std::string& fname, std::ifstream& is, unsigned long long& file_size, std::string& error)
{
  is.open(fname, std::ios::binary | std::ios::ate);
  if(!is) { error = "cannot open '" + fname + "'"; return false; }
  file_size = static_cast<unsigned long long>(is.tellg());
  is.seekg(0);
  return true;
}

// As CGAL 5.5's OFF scanner: skips blanks and comments (`#` to the end of the line).
inline void skip_OFF_comments(std::istream& is)
{
  for(int c = is.peek(); c != std::char_traits<char>::eof(); c = is.peek()) {
    if(c == '#') {
      std::string comment;
      std::getline(is, comment);
    } else if(std::isspace(c)) {
      is.get();
    } else {
      return;
    }
  }
}

// As CGAL 5.5's OFF scanner reads a vertex or a face: blanks and comments skipped, then one line,
// without its trailing comment.
inline bool next_OFF_line(std::istream& is, std::string& line)
{
  skip_OFF_comments(is);
  if(!std::getline(is, line)) return false;
  line = line.substr(0, line.find('#'));
  return true;
}

// The keyword of an OFF header as CGAL 5.5's reader reads it: its first character and the alphanumeric
// ones after it (at most 41 in all), the character that ends it consumed; true if it is
// `[ST][C][N][4][n]OFF`, with these prefixes as flags.
struct OFF_keyword
{
  std::string word;
  bool textures = false, colours = false, normals = false, homogeneous = false, dimension = false;
};

inline bool read_OFF_keyword(std::istream& is, OFF_keyword& k)
{
  char c;
  if(!is.get(c)) return false;
  k.word = c;
  while(k.word.size() < 41 && is.get(c) && std::isalnum(static_cast<unsigned char>(c))) k.word += c;
  std::size_t j = 0;
  const auto prefix = [&](const std::string& p) { return k.word.compare(j, p.size(), p) == 0 && (j += p.size(), true); };
  k.textures = prefix("ST");
  k.colours = prefix("C");
  k.normals = prefix("N");
  k.homogeneous = prefix("4");
  k.dimension = prefix("n");
  return k.word.compare(j, std::string::npos, "OFF") == 0;
}

// The numbers of an OFF line as CGAL 5.5's scanner reads them: up to the first word that is not one.
inline std::vector<double> OFF_numbers(const std::string& line)
{
  std::istringstream words(line);
  std::vector<double> numbers;
  for(double d; words >> d;) numbers.push_back(d);
  return numbers;
}

// Whether the `count` numbers of `numbers` from `first` are a colour that CGAL 5.5's scanner reads in
// bounds: an index into its colour table (one non-negative number) or at least three numbers.
inline bool is_OFF_colour(const std::vector<double>& numbers, std::size_t first, long long count)
{
  if(count == 1) return numbers[first] >= 0 && numbers[first] <= std::numeric_limits<int>::max();
  return count >= 3;
}

} // namespace internal

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief checks a PLY file before \cgal 5.5's PLY readers read it.
 *
 * \cgal's readers trust the counts of a file: a forged element count or list length makes them
 * allocate as much memory as the count says (gigabytes for a file of a hundred bytes) or loop for
 * ever, and the `Surface_mesh` reader uses face indices unchecked. This function reads the header and
 * walks the body without storing it, in time linear in the file size and constant memory, and fails if
 * - a header line is not one that \cgal's reader reads as this function does: line 1 `ply`, line 2
 *   `format <format> <version>`, then only `comment`, `obj_info`, `element <name> <count>`,
 *   `property <type> <name>`, `property list <count type> <type> <name>` and `end_header` lines, with
 *   known types, integer list counts, no property before any element and no property named twice in
 *   one element (the error names the line);
 * - an element count is not a non-negative integer or is larger than the file;
 * - a property that the `Surface_mesh` reader takes by name is not of the type it reads it as (x y z nx
 *   ny nz of one floating-point type, colours uchar, face lists of 32-bit integers, edge and halfedge
 *   vertices of the type of the last face list), or an element lacks what the reader reads of it;
 * - an element count times the least size of one element (its scalars and list lengths in a binary file,
 *   one token per property in an ASCII one) exceeds the bytes left;
 * - a list length is negative or beyond its type, or more than the bytes left can hold (`n` items of
 *   their type's size in a binary file, `n` tokens in an ASCII one), or the file ends early;
 * - in an ASCII file, a value is not a number that \cgal's reader reads whole (an optional sign and
 *   digits, and for a floating-point type a decimal point and an exponent), so that the reader takes
 *   every value from the token this function checked;
 * - a vertex index that the `Surface_mesh` reader uses unchecked (`vertex_indices` or `vertex_index` of
 *   a face, `vertex1` and `vertex2` of an edge, `source` and `target` of a halfedge) is not an integer,
 *   or is negative or not less than the number of vertices before it in the file.
 *
 * \param fname the name of the PLY file
 * \param error on failure, one line that says why
 * \return `true` if \cgal's readers can read the file with memory bounded by a multiple of its size
 */
inline bool check_PLY_file(const std::string& fname, std::string& error)
{
  std::ifstream is;
  unsigned long long file_size = 0;
  if(!internal::open_and_measure(fname, is, file_size, error)) return false;
  std::string format;
  std::vector<internal::PLY_element_layout> elements;
  if(!internal::PLY_header(is, file_size, format, elements, error)) return false;
  const bool binary = format != "ascii";
  return internal::PLY_body(is, file_size, binary, format == "binary_big_endian", elements, error);
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief checks an OFF file before \cgal 5.5's OFF reader reads it.
 *
 * \cgal's OFF reader allocates the vertex and face counts of the header, and each face's vertex
 * count, before reading them. This function fails if
 * - the header's counts are missing, or its vertex or face count is negative or beyond `int` (its edge
 *   count beyond half of it), or the
 *   numbers they announce (three per vertex and one per face, each at least two bytes in an ASCII file,
 *   four in a binary one) do not fit in the bytes left;
 * - in an ASCII file, a face announces more vertex indices than its line holds, or the file has vertex
 *   textures (`ST`), or colours (`C`) on some lines and not on a later one, or a colour of two numbers
 *   or a negative colour index, or colours and fewer lines of numbers than the header announces
 *   (\cgal's reader reads all of these out of bounds);
 * - in a binary file, a face announces more indices than the bytes left hold.
 * A header that is not an OFF header is left to \cgal's reader, which rejects it.
 *
 * \param fname the name of the OFF file
 * \param error on failure, one line that says why
 * \return `true` if \cgal's reader can read the file with memory bounded by a multiple of its size
 */
inline bool check_OFF_file(const std::string& fname, std::string& error)
{
  std::ifstream is;
  unsigned long long file_size = 0;
  if(!internal::open_and_measure(fname, is, file_size, error)) return false;
  std::string word, line;
  internal::skip_OFF_comments(is);
  internal::OFF_keyword keyword;
  if(!internal::read_OFF_keyword(is, keyword)) return true;
  const bool dimension = keyword.dimension;
  internal::skip_OFF_comments(is);
  if(!std::isdigit(is.peek()) && !dimension) {
    if(!(is >> word) || word != "BINARY") { error = "OFF header without valid vertex, face and edge counts"; return false; }
    if(keyword.word != "OFF") { error = "binary " + keyword.word + " files are not supported"; return false; }
    std::getline(is, line);
    long long counts[3];
    for(long long& c : counts)
      if(!internal::read_binary_count(is, 4, true, true, c) || c < 0) { error = "OFF header with a missing or negative count"; return false; }
    if(counts[2] > std::numeric_limits<int>::max() / 2) { error = "OFF header edge count beyond half of int"; return false; } // doubled by CGAL
    const unsigned long long need = 4 * (3 * static_cast<unsigned long long>(counts[0]) + static_cast<unsigned long long>(counts[1]));
    if(need > internal::bytes_left(is, file_size)) { error = "OFF header counts exceed the file size"; return false; }
    is.ignore(static_cast<std::streamsize>(12 * counts[0]));
    for(long long f = 0; f < counts[1]; ++f) {
      long long n = 0, colours = 0;
      if(!internal::read_binary_count(is, 4, true, true, n) || n < 0 ||
         static_cast<unsigned long long>(n) * 4 > internal::bytes_left(is, file_size)) {
        error = "OFF face " + std::to_string(f) + " has a missing, negative or too large vertex count";
        return false;
      }
      is.ignore(static_cast<std::streamsize>(4 * n));
      if(!internal::read_binary_count(is, 4, true, true, colours) || colours < 0 || colours > 4) return true; // CGAL's error
      is.ignore(static_cast<std::streamsize>(4 * colours));
    }
    return true;
  }
  if(keyword.textures) {
    error = "ASCII " + keyword.word + " files are not supported (CGAL 5.5 reads their vertex textures out of bounds)";
    return false;
  }
  // [dimension] vertices faces edges, read as CGAL's header reads them (edges only for OFF, not SKEL).
  long long counts[4] = {0, 0, 0, 0};
  for(int i = 0; i < 3 + dimension; ++i) is >> counts[i];
  // CGAL reads the counts as ints and doubles the edge count.
  const long long vertices = counts[dimension], faces = counts[dimension + 1], edges = counts[dimension + 2];
  if(!is || vertices < 0 || faces < 0 || edges < 0 || vertices > std::numeric_limits<int>::max() ||
     faces > std::numeric_limits<int>::max() || edges > std::numeric_limits<int>::max() / 2) {
    error = "OFF header without valid vertex, face and edge counts";
    return false;
  }
  const unsigned long long left = internal::bytes_left(is, file_size) + 1;
  if(static_cast<unsigned long long>(3 * vertices + faces) > left / 2) {
    error = "OFF header counts (" + std::to_string(vertices) + " vertices, " + std::to_string(faces) +
            " faces) exceed the file size";
    return false;
  }
  // With colours (COFF), CGAL reads a colour on every line from the first line that has one on, also
  // on a line that it failed to read (at the end of the file, from an empty list of numbers).
  bool vertex_colours = false, face_colours = false;
  const auto short_file = [&]() {
    if(!keyword.colours) return true; // CGAL's error
    error = "COFF file without the lines of numbers that its header announces";
    return false;
  };
  const long long coordinates = (keyword.homogeneous ? 4 : 3) * (keyword.normals ? 2 : 1);
  for(long long v = 0; v < vertices; ++v) {
    if(!internal::next_OFF_line(is, line)) return short_file();
    if(!keyword.colours) continue;
    const std::vector<double> numbers = internal::OFF_numbers(line);
    const long long colour = static_cast<long long>(numbers.size()) - coordinates;
    vertex_colours = vertex_colours || colour != 0;
    if(vertex_colours && !internal::is_OFF_colour(numbers, coordinates, colour)) {
      error = "COFF vertex " + std::to_string(v) + " has no colour (one index or at least three numbers)";
      return false;
    }
  }
  for(long long f = 0; f < faces; ++f) {
    if(!internal::next_OFF_line(is, line)) return short_file();
    const std::vector<double> numbers = internal::OFF_numbers(line);
    if(numbers.empty()) return short_file();
    const double n = numbers[0];
    if(!(n >= 0 && n < double(numbers.size()))) {
      std::ostringstream announced;
      announced << n;
      error = "OFF face " + std::to_string(f) + " announces " + announced.str() + " vertices on a line of " +
              std::to_string(numbers.size() - 1) + " numbers";
      return false;
    }
    if(!keyword.colours) continue;
    const std::size_t first = static_cast<std::size_t>(n) + 1;
    const long long colour = static_cast<long long>(numbers.size() - first);
    face_colours = face_colours || colour != 0;
    if(face_colours && !internal::is_OFF_colour(numbers, first, colour)) {
      error = "COFF face " + std::to_string(f) + " has no colour (one index or at least three numbers)";
      return false;
    }
  }
  return true;
}

/*!
 * \ingroup PkgFeatureLinesIO
 * \brief checks a mesh file before \cgal 5.5's readers read it: `check_PLY_file()` for a `.ply` file,
 *        `check_OFF_file()` for an `.off` file (extensions in any case), nothing for other formats.
 *
 * \param fname the name of the mesh file
 * \param error on failure, one line that says why
 * \return `true` if the file passes the check of its format, or has another format
 */
inline bool check_mesh_file(const std::string& fname, std::string& error)
{
  std::string ext = fname.substr(fname.find_last_of('.') == std::string::npos ? fname.size() : fname.find_last_of('.'));
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if(ext == ".ply") return check_PLY_file(fname, error);
  if(ext == ".off") return check_OFF_file(fname, error);
  return true;
}

} // namespace IO
} // namespace Feature_lines
} // namespace CGAL

#endif // CGAL_FEATURE_LINES_IO_MESH_FILE_CHECK_H
