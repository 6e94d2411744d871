// The record of one run of feature_lines: one JSON line (JSON Lines) with the fields
//
//   input         the input path as given
//   vertices      vertices of the input mesh as read (null when it could not be read)
//   regime        the regime of the input (the manual's "Architecture"); null where it was not read
//   lines         number of feature lines (null for a failed run)
//   total_length  sum of the lines' lengths, in the mesh's units (null for a failed run)
//   seconds       wall-clock time of the run
//   peak_mb       peak resident memory of the process (ru_maxrss), in MiB
//   status        "ok" or "failed"
//   error         the error message ("" when ok)
//
// printed by `feature_lines INPUT --record` and collected by `feature_lines --batch` (batch.h).
#ifndef FEATURE_LINES_EXAMPLES_RUN_RECORD_H
#define FEATURE_LINES_EXAMPLES_RUN_RECORD_H

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

struct Run_record
{
  std::string input;
  std::optional<std::size_t> vertices;
  std::optional<std::string> regime;
  std::optional<std::size_t> lines;
  std::optional<double> total_length;
  double seconds = 0.;
  double peak_mb = 0.;
  bool ok = false;
  std::string error;
};

// ru_maxrss is in KiB on Linux.
inline double peak_mb(const rusage& usage) { return double(usage.ru_maxrss) / 1024.; }

inline double own_peak_mb()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return peak_mb(usage);
}

// Length of a valid UTF-8 sequence starting at s[i], 0 if there is none.
inline std::size_t utf8_sequence_length(const std::string& s, std::size_t i)
{
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
  if(n == 0 || i + n > s.size()) return 0;
  for(std::size_t k = 1; k < n; ++k)
    if((byte(i + k) >> 6) != 0x2) return 0;
  return n;
}

// A JSON string literal: quotes, backslashes and control characters escaped; a byte that is not
// part of valid UTF-8 (file names may hold any bytes) is written as the code point of its value.
inline std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for(std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const std::size_t n = utf8_sequence_length(s, i);
    if(c == '"' || c == '\\') out += std::string("\\") + char(c);
    else if(c == '\n') out += "\\n";
    else if(c == '\t') out += "\\t";
    else if(c == '\r') out += "\\r";
    else if(c < 0x20 || n == 0) {
      char code[8];
      std::snprintf(code, sizeof code, "\\u%04x", unsigned(c));
      out += code;
    }
    else out += s.substr(i, n);
    i += n == 0 ? 1 : n;
  }
  return out + "\"";
}

// JSON has no NaN or infinity: they are written as null.
inline std::string json_number(double x, int precision)
{
  if(!std::isfinite(x)) return "null";
  std::ostringstream os;
  os.precision(precision);
  os << x;
  return os.str();
}

template <class T, class F>
std::string json_or_null(const std::optional<T>& x, F to_json)
{
  return x ? to_json(*x) : std::string("null");
}

inline std::string to_json_line(const Run_record& r)
{
  const auto count = [](std::size_t n) { return std::to_string(n); };
  const auto length = [](double x) { return json_number(x, 10); };
  return "{\"input\": " + json_string(r.input) + ", \"vertices\": " + json_or_null(r.vertices, count) +
         ", \"regime\": " + json_or_null(r.regime, json_string) + ", \"lines\": " + json_or_null(r.lines, count) +
         ", \"total_length\": " + json_or_null(r.total_length, length) + ", \"seconds\": " + json_number(r.seconds, 4) +
         ", \"peak_mb\": " + json_number(r.peak_mb, 6) + ", \"status\": " + json_string(r.ok ? "ok" : "failed") +
         ", \"error\": " + json_string(r.error) + "}";
}

// Completes r with the time since `start` and the peak memory, prints it as one line on stdout if
// `print`, and returns `exit_status`.
inline int report(Run_record& r, bool print, std::chrono::steady_clock::time_point start, int exit_status)
{
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.peak_mb = own_peak_mb();
  if(print) std::cout << to_json_line(r) << "\n" << std::flush;
  return exit_status;
}

// The message of a std::bad_alloc, with the address-space limit if there is one (--batch sets it).
inline std::string out_of_memory_message()
{
  rlimit limit{};
  const bool limited = getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY;
  return "out of memory" + (limited ? " (address-space limit " + std::to_string(limit.rlim_cur >> 20) + " MiB)" : std::string());
}

#endif // FEATURE_LINES_EXAMPLES_RUN_RECORD_H
