// Batch mode of feature_lines: `feature_lines --batch LIST|DIR --out-dir D [...]` runs the tool once
// per input, each run in a child process of its own (the tool itself, with --record) under an
// address-space limit and an optional time limit, so that a crash, a hang or an exhausted memory
// on one input is recorded and skipped. Each input gets its output file in D (outputs_of()) and one
// JSON line on stdout (run_record.h), in the order the runs finish.
#ifndef FEATURE_LINES_EXAMPLES_BATCH_H
#define FEATURE_LINES_EXAMPLES_BATCH_H

#include "run_record.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace batch {

const char* const usage =
    "       feature_lines --batch LIST|DIR --out-dir D [--format polylines|obj|ply|vtk] [--jobs N]\n"
    "                     [--max-memory-mb M] [--time-limit S] [OPTIONS of a single run]\n"
    "  --batch: every input of LIST (one path a line) or every mesh file of DIR (off, obj, ply, stl, ts, vtp; sorted),\n"
    "    each run in a child process with OPTIONS; its lines go to D/STEM.polylines.txt (or .obj, .ply, .vtk)\n"
    "    and one JSON line per input to stdout; exit status 0: all ok, 3: some failed, 2: usage, 1: fatal\n"
    "  --jobs: runs at once (default 1); --max-memory-mb: address-space limit of a run (default 8192, 0: none);\n"
    "  --time-limit: wall-clock seconds of a run (default 0: none)\n";

enum Exit_status : int { ALL_OK = 0, FATAL = 1, USAGE_ERROR = 2, SOME_FAILED = 3 };

const std::size_t default_max_memory_mb = 8192; // MiB of address space per run
const unsigned max_jobs = 256;
const int poll_interval_ms = 100;                 // how often the time limits are checked
const std::size_t max_record_bytes = 1 << 16;     // of a child's stdout kept; a record is a few hundred bytes
const int exec_failed_status = 127;               // the shell's "command not found"

// Options of a single run that name one output file: with --batch each input has its own.
const char* const per_run_outputs[] = {"-o", "--output", "--svg", "--canyon-out", "--record"};

// AddressSanitizer reserves terabytes of address space: an RLIMIT_AS would stop it from starting.
#if defined(__SANITIZE_ADDRESS__)
const bool address_space_limit_possible = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
const bool address_space_limit_possible = false;
#else
const bool address_space_limit_possible = true;
#endif
#else
const bool address_space_limit_possible = true;
#endif

struct Usage_error : std::runtime_error { using std::runtime_error::runtime_error; };

struct Options
{
  std::string source, out_dir, extension = ".polylines.txt";
  unsigned jobs = 1;
  std::size_t max_memory_mb = default_max_memory_mb; // 0: no limit
  double time_limit_s = 0.;                          // 0: no limit
  std::vector<std::string> tool_arguments;           // passed to each run
};

inline bool is_batch_run(int argc, char** argv)
{
  return std::any_of(argv + 1, argv + argc, [](const char* a) { return std::string(a) == "--batch"; });
}

inline double parse_limit(const std::string& option, const std::string& text, double max)
{
  std::size_t used = 0;
  double x = -1.;
  try { x = std::stod(text, &used); } catch(const std::exception&) { used = 0; }
  if(text.empty() || used != text.size() || !(x >= 0. && x <= max))
    throw Usage_error("option " + option + " expects a number from 0 to " + std::to_string(std::size_t(max)) + ", got '" + text + "'");
  return x;
}

inline std::size_t parse_whole_number(const std::string& option, const std::string& text, double max)
{
  const double x = parse_limit(option, text, max);
  if(x != std::floor(x)) throw Usage_error("option " + option + " expects a whole number, got '" + text + "'");
  return std::size_t(x);
}

inline Options parse_options(int argc, char** argv)
{
  const std::map<std::string, std::string> extensions = {
      {"polylines", ".polylines.txt"}, {"obj", ".obj"}, {"ply", ".ply"}, {"vtk", ".vtk"}};
  Options o;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) throw Usage_error("option " + a + " expects a value");
      return argv[++i];
    };
    if(a == "--batch") o.source = value();
    else if(a == "--out-dir") o.out_dir = value();
    else if(a == "--format") {
      const std::string format = value();
      if(!extensions.count(format)) throw Usage_error("--format expects polylines, obj, ply or vtk, got '" + format + "'");
      o.extension = extensions.at(format);
    }
    else if(a == "--jobs") {
      o.jobs = unsigned(parse_whole_number(a, value(), max_jobs));
      if(o.jobs == 0) throw Usage_error("--jobs expects at least 1");
    }
    else if(a == "--max-memory-mb") o.max_memory_mb = parse_whole_number(a, value(), 1 << 30);
    else if(a == "--time-limit") o.time_limit_s = parse_limit(a, value(), 1e7);
    else if(std::find(std::begin(per_run_outputs), std::end(per_run_outputs), a) != std::end(per_run_outputs))
      throw Usage_error("option " + a + " is not available with --batch (each input has its output in --out-dir)");
    else o.tool_arguments.push_back(a);
  }
  if(o.out_dir.empty()) throw Usage_error("--batch needs --out-dir");
  return o;
}

inline bool is_mesh_file_name(const std::filesystem::path& p)
{
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".ts" || ext == ".vtp";
}

// The mesh files of a directory, sorted, or the non-empty lines of a list file.
inline std::vector<std::string> inputs_of(const std::string& source)
{
  namespace fs = std::filesystem;
  std::vector<std::string> inputs;
  std::error_code error;
  if(fs::is_directory(source, error)) {
    for(const fs::directory_entry& entry : fs::directory_iterator(source))
      if(entry.is_regular_file(error) && is_mesh_file_name(entry.path())) inputs.push_back(entry.path().string());
    std::sort(inputs.begin(), inputs.end());
    return inputs;
  }
  std::ifstream list(source);
  if(!list) throw std::runtime_error("cannot read the list or directory '" + source + "'");
  for(std::string line; std::getline(list, line);) {
    if(!line.empty() && line.back() == '\r') line.pop_back();
    if(!line.empty()) inputs.push_back(line);
  }
  if(list.bad()) throw std::runtime_error("cannot read the list '" + source + "'");
  return inputs;
}

inline std::string own_executable(const char* argv0)
{
  std::vector<char> path(4096);
  const ssize_t n = readlink("/proc/self/exe", path.data(), path.size() - 1);
  return n > 0 ? std::string(path.data(), std::size_t(n)) : std::string(argv0);
}

struct Child
{
  std::size_t index = 0;
  pid_t pid = -1;
  int stdout_fd = -1; // -1 once at its end
  std::string out;    // what the child wrote to stdout
  std::string output; // its output file
  std::chrono::steady_clock::time_point start;
  bool timed_out = false; // killed at the time limit (unless it had just exited)
};

// Starts `arguments` with stdin and stderr on /dev/null and stdout on a pipe, under an address-space limit.
inline Child spawn(const std::string& executable, const std::vector<std::string>& arguments, std::size_t max_memory_mb)
{
  std::vector<char*> argv;
  for(const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int pipe_fds[2];
  if(pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "cannot create a pipe");
  const int dev_null = open("/dev/null", O_RDWR | O_CLOEXEC);
  const pid_t pid = dev_null < 0 ? -1 : fork();
  if(pid == 0) { // only async-signal-safe calls until execv
    if(max_memory_mb > 0 && address_space_limit_possible) {
      const rlimit limit = {rlim_t(max_memory_mb) << 20, rlim_t(max_memory_mb) << 20};
      setrlimit(RLIMIT_AS, &limit);
    }
    dup2(dev_null, STDIN_FILENO);
    dup2(pipe_fds[1], STDOUT_FILENO);
    dup2(dev_null, STDERR_FILENO);
    execv(executable.c_str(), argv.data());
    _exit(exec_failed_status);
  }
  const int error = errno;
  close(pipe_fds[1]);
  if(dev_null >= 0) close(dev_null);
  if(pid < 0) {
    close(pipe_fds[0]);
    throw std::system_error(error, std::generic_category(), "cannot start a process");
  }
  Child c;
  c.pid = pid;
  c.stdout_fd = pipe_fds[0];
  c.start = std::chrono::steady_clock::now();
  return c;
}

// One read (it waits if the pipe is open and empty); closes the pipe at its end.
inline void read_stdout(Child& c)
{
  char buffer[4096];
  const ssize_t n = read(c.stdout_fd, buffer, sizeof buffer);
  if(n < 0 && errno == EINTR) return;
  if(n <= 0) {
    close(c.stdout_fd);
    c.stdout_fd = -1;
    return;
  }
  if(c.out.size() < max_record_bytes) c.out.append(buffer, std::size_t(n));
}

// The child's own record: its stdout if that is one JSON object on one line, otherwise "".
inline std::string record_line_of(const std::string& out)
{
  std::string line = out;
  if(!line.empty() && line.back() == '\n') line.pop_back();
  const bool one_object = line.size() >= 2 && line.front() == '{' && line.back() == '}' && line.find('\n') == std::string::npos;
  return one_object ? line : std::string();
}

inline std::string failure_of(const Child& c, int status, const std::string& executable, const Options& o)
{
  if(c.timed_out && WIFSIGNALED(status)) return "time limit of " + json_number(o.time_limit_s, 6) + " s exceeded";
  if(WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    return "killed by signal " + std::to_string(s) + " (" + strsignal(s) + ")" +
           (s == SIGKILL ? ", perhaps by the system's out-of-memory killer" : "");
  }
  if(WEXITSTATUS(status) == exec_failed_status) return "cannot run '" + executable + "'";
  return "the run exited with status " + std::to_string(WEXITSTATUS(status)) + " and no record";
}

// A failed input has no output file, neither a new partial one nor one of an earlier batch.
inline void remove_output(const std::string& output)
{
  std::remove((output + ".tmp").c_str());
  std::remove(output.c_str());
}

// D/STEM.EXT, or D/NAME.EXT (the input's file name with its extension) when an earlier input has
// the same stem (sphere.off, sphere.ply); "" when that is taken too (the third of a/x.off, b/x.off, c/x.off).
inline std::vector<std::string> outputs_of(const Options& o, const std::vector<std::string>& inputs)
{
  namespace fs = std::filesystem;
  std::vector<std::string> outputs;
  std::set<std::string> taken;
  for(const std::string& input : inputs) {
    const fs::path path(input);
    std::string output = (fs::path(o.out_dir) / path.stem()).string() + o.extension;
    if(taken.count(output)) output = (fs::path(o.out_dir) / path.filename()).string() + o.extension;
    outputs.push_back(taken.insert(output).second ? output : std::string());
  }
  return outputs;
}

// The command line of the run of one input (an input that starts with '-' is not taken for an option).
inline std::vector<std::string> run_arguments(const Options& o, const std::string& executable, const std::string& input,
                                              const std::string& output)
{
  std::vector<std::string> a = {executable, input.rfind('-', 0) == 0 ? "./" + input : input};
  a.insert(a.end(), o.tool_arguments.begin(), o.tool_arguments.end());
  a.insert(a.end(), {"-o", output, "--quiet", "--record"});
  return a;
}

class Runner
{
public:
  Runner(const Options& o, std::vector<std::string> inputs, std::string executable)
      : m_options(o), m_inputs(std::move(inputs)), m_outputs(outputs_of(o, m_inputs)), m_executable(std::move(executable)),
        m_progress(isatty(STDERR_FILENO))
  {}

  int run()
  {
    std::size_t next = 0;
    while(next < m_inputs.size() || !m_running.empty()) {
      for(; next < m_inputs.size() && m_running.size() < m_options.jobs; ++next) {
        if(m_outputs[next].empty()) failed_without_run(next, "its output names are taken: earlier inputs have the same file name");
        else start(next);
      }
      wait_for_children();
    }
    if(m_progress && !m_inputs.empty()) std::cerr << "\n";
    return m_failed == 0 ? ALL_OK : SOME_FAILED;
  }

private:
  void start(std::size_t i)
  {
    try {
      Child c = spawn(m_executable, run_arguments(m_options, m_executable, m_inputs[i], m_outputs[i]), m_options.max_memory_mb);
      c.index = i;
      c.output = m_outputs[i];
      m_running.push_back(std::move(c));
    } catch(const std::exception& e) {
      failed_without_run(i, e.what());
    }
  }

  void wait_for_children()
  {
    if(m_running.empty()) return;
    std::vector<pollfd> fds;
    for(const Child& c : m_running)
      if(c.stdout_fd >= 0) fds.push_back({c.stdout_fd, POLLIN, 0});
    poll(fds.data(), fds.size(), poll_interval_ms);
    for(Child& c : m_running) {
      const auto f = std::find_if(fds.begin(), fds.end(), [&](const pollfd& p) { return p.fd == c.stdout_fd; });
      if(c.stdout_fd >= 0 && f != fds.end() && f->revents != 0) read_stdout(c);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
      if(m_options.time_limit_s > 0 && seconds > m_options.time_limit_s && !c.timed_out) {
        kill(c.pid, SIGKILL);
        c.timed_out = true;
      }
    }
    for(auto c = m_running.begin(); c != m_running.end();) {
      int status = 0;
      rusage usage{};
      if(wait4(c->pid, &status, WNOHANG, &usage) == c->pid) {
        while(c->stdout_fd >= 0) read_stdout(*c); // the child is gone: the pipe ends after what it wrote
        finished(*c, status, usage);
        c = m_running.erase(c);
      }
      else ++c;
    }
  }

  void finished(const Child& c, int status, const rusage& usage)
  {
    std::string line = record_line_of(c.out);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && !line.empty();
    if(!ok) remove_output(c.output);
    if(line.empty() || WIFSIGNALED(status)) {
      Run_record r;
      r.input = m_inputs[c.index];
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
      r.peak_mb = peak_mb(usage);
      r.ok = false;
      r.error = failure_of(c, status, m_executable, m_options);
      line = to_json_line(r);
    }
    emit(c.index, line, ok);
  }

  void failed_without_run(std::size_t i, const std::string& error)
  {
    Run_record r;
    r.input = m_inputs[i];
    r.error = error;
    emit(i, to_json_line(r), false);
  }

  void emit(std::size_t i, const std::string& line, bool ok)
  {
    std::cout << line << "\n" << std::flush;
    m_failed += !ok;
    ++m_done;
    if(m_progress)
      std::cerr << "\r\033[K[" << m_done << "/" << m_inputs.size() << "] "
                << std::filesystem::path(m_inputs[i]).filename().string() << (ok ? "" : " failed") << std::flush;
  }

  const Options m_options;
  const std::vector<std::string> m_inputs;
  const std::vector<std::string> m_outputs; // "" for an input whose output name is taken
  const std::string m_executable;
  const bool m_progress;
  std::vector<Child> m_running;
  std::size_t m_done = 0, m_failed = 0;
};

// `validate` throws on arguments that a single run would reject.
inline int run_batch(int argc, char** argv, const std::string& tool_usage,
                     const std::function<void(const std::vector<std::string>&)>& validate)
{
  try {
    const Options o = parse_options(argc, argv);
    const std::string executable = own_executable(argv[0]);
    try {
      validate(run_arguments(o, executable, "input.off", outputs_of(o, {"input.off"}).front()));
    } catch(const std::exception& e) {
      throw Usage_error(e.what());
    }
    std::vector<std::string> inputs = inputs_of(o.source);
    std::filesystem::create_directories(o.out_dir);
    return Runner(o, std::move(inputs), executable).run();
  } catch(const Usage_error& e) {
    std::cerr << "feature_lines: " << e.what() << "\n" << tool_usage << usage;
    return USAGE_ERROR;
  } catch(const std::exception& e) {
    std::cerr << "feature_lines: " << e.what() << "\n";
    return FATAL;
  }
}

} // namespace batch

#endif // FEATURE_LINES_EXAMPLES_BATCH_H
