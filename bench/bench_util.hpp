// Helpers shared by the benchmarks: wall clocks, the machine's load average and processor,
// one child process per thread count (Kokkos fixes its thread count at start), and small CSV
// files for bench/results/.
#pragma once
#include <sched.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace gbdvib::bench {

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The 1-, 5- and 15-minute load averages from /proc/loadavg ("1.23 0.98 0.80").
inline std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  if (!(in >> a >> b >> c)) return "unknown";
  return a + " " + b + " " + c;
}
// The 1-minute load average (-1 when unknown).
inline double load1() {
  std::ifstream in("/proc/loadavg");
  double a = -1;
  in >> a;
  return a;
}

// The processor's model name (from /proc/cpuinfo).
inline std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto p = line.find(':');
      return p == std::string::npos ? line : line.substr(p + 2);
    }
  return "unknown";
}

// The local date and time, "2026-01-31 14:05 UTC".
inline std::string now_string() {
  const std::time_t t = std::time(nullptr);
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M %Z", std::localtime(&t));
  return b;
}

// The command line as one string (argv[0] reduced to its file name).
inline std::string command_line(int argc, char** argv) {
  std::string s = argv[0];
  if (s.find('/') != std::string::npos) s = s.substr(s.rfind('/') + 1);
  for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
  return s;
}

// <bench>_meta.json beside a bench's tables: what ran, when, where, under what load.
inline void write_meta(const std::string& path, const std::string& command, const std::string& threads,
                       const std::string& load_start,
                       const std::string& load_end) {
  std::ofstream f(path);
  f << "{\n  \"command\": \"" << command << "\",\n  \"date\": \"" << now_string() << "\",\n  \"threads\": \""
    << threads << "\",\n  \"cpu\": \"" << cpu_model() << "\",\n  \"load_average_start\": \"" << load_start
    << "\",\n  \"load_average_end\": \"" << load_end << "\"\n}\n";
  if (!f) std::fprintf(stderr, "cannot write %s\n", path.c_str());
}

// "1,2" → {1, 2} (entries ≤ 0 dropped).
inline std::vector<int> int_list(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  for (std::string tok; std::getline(ss, tok, ',');)
    if (std::atoi(tok.c_str()) > 0) out.push_back(std::atoi(tok.c_str()));
  return out;
}

// Lets children run on every online CPU again. With OMP_PROC_BIND set, the OpenMP runtime
// binds this process's initial thread to the first place when it loads, and children inherit
// that mask: a 2-thread child would then put both threads on one CPU.
inline void unbind_for_children() {
  cpu_set_t all;
  CPU_ZERO(&all);
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  for (long c = 0; c < n && c < CPU_SETSIZE; ++c) CPU_SET(int(c), &all);
  if (sched_setaffinity(0, sizeof all, &all) != 0) std::perror("sched_setaffinity");
}

// Runs `self --child <child_args>` once per thread count with OMP_NUM_THREADS set (threads
// bound as the tests bind them) and hands every stdout line that starts with "RESULT " to
// `on_line` (with the thread count). Returns false if a child failed.
inline bool run_children(const std::string& self, const std::vector<int>& threads, const std::string& child_args,
                         const std::function<void(int, const std::string&)>& on_line) {
  unbind_for_children();
  for (int n : threads) {
    const std::string cmd = "OMP_NUM_THREADS=" + std::to_string(n) + " OMP_PROC_BIND=spread OMP_PLACES=threads '" +
                            self + "' --child " + child_args;
    std::FILE* p = popen(cmd.c_str(), "r");
    if (!p) {
      std::perror("popen");
      return false;
    }
    char line[1024];
    while (std::fgets(line, sizeof line, p))
      if (std::string(line).rfind("RESULT ", 0) == 0) on_line(n, line);
    if (pclose(p) != 0) {
      std::fprintf(stderr, "the %d-thread child failed: %s\n", n, cmd.c_str());
      return false;
    }
  }
  return true;
}

// A small CSV table: a header line, then rows of cells (strings, or numbers at full
// precision). Written on close() or destruction; an empty path writes nothing.
class Csv {
 public:
  Csv(std::string path, std::vector<std::string> header) : path_(std::move(path)), header_(std::move(header)) {}
  ~Csv() { close(); }
  Csv& add(const std::string& s) {
    std::string q = s;
    if (q.find_first_of(",\"") != std::string::npos) {
      std::string e = "\"";
      for (char c : q) e += c == '"' ? std::string("\"\"") : std::string(1, c);
      q = e + "\"";
    }
    cur_.push_back(q);
    return *this;
  }
  Csv& add(const char* s) { return add(std::string(s)); }
  Csv& add(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.9g", v);
    cur_.push_back(b);
    return *this;
  }
  Csv& add(long long v) { return add(std::to_string(v)); }
  Csv& add(int v) { return add(std::to_string(v)); }
  Csv& add(std::size_t v) { return add(std::to_string(v)); }
  void end_row() {
    rows_.push_back(cur_);
    cur_.clear();
  }
  void close() {
    if (path_.empty() || closed_) return;
    closed_ = true;
    std::ofstream out(path_);
    auto line = [&](const std::vector<std::string>& r) {
      for (std::size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << r[i];
      out << "\n";
    };
    line(header_);
    for (const auto& r : rows_) line(r);
    if (!out) std::fprintf(stderr, "cannot write %s\n", path_.c_str());
  }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<std::string> cur_;
  bool closed_ = false;
};

}  // namespace gbdvib::bench
