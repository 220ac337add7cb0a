// The runs of the accuracy benches (bench_accuracy, bench_ensemble), kept in one TSV keyed by a
// digest of the resolved case: a later invocation reuses what it finds there, so an
// interrupted sweep resumes and the two benches share the runs they have in common.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/case/case_spec.hpp"
#include "host/case/digest.hpp"  // text_digest: the runs' keys
#include "host/run/run.hpp"

namespace gbdvib::bench {

inline std::vector<std::string> split(const std::string& s, char sep = ',') {
  std::vector<std::string> v;
  std::string cur;
  for (char c : s + sep) {
    if (c == sep) {
      v.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  return v;
}
inline bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }
inline std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// What one run gave: its cost and the figures the quantities read.
struct Measured {
  double wall_s = 0, load = 0;
  long long cells = 0, steps = 0;
  bool blew_up = false;
  std::string stop_reason;
  double peak_MPa = NAN, E_GPa = NAN, ejected_ke = NAN;  // MPa, GPa, J per m
};

// accuracy_runs.tsv: key, test, overrides, wall s, load, cells, steps, blew up, stop reason,
// peak (MPa), E (GPa), ejected kinetic energy (J per m).
class RunStore {
 public:
  explicit RunStore(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_);
    for (std::string line; std::getline(in, line);) {
      const auto f = split(line, '\t');
      if (f.size() != 12 || f[0] == "key") continue;
      Measured m;
      m.wall_s = std::atof(f[3].c_str());
      m.load = std::atof(f[4].c_str());
      m.cells = std::atoll(f[5].c_str());
      m.steps = std::atoll(f[6].c_str());
      m.blew_up = f[7] == "1";
      m.stop_reason = f[8];
      m.peak_MPa = std::strtod(f[9].c_str(), nullptr);
      m.E_GPa = std::strtod(f[10].c_str(), nullptr);
      m.ejected_ke = std::strtod(f[11].c_str(), nullptr);
      runs_[f[0]] = m;
    }
  }
  const Measured* find(const std::string& key) const {
    const auto it = runs_.find(key);
    return it == runs_.end() ? nullptr : &it->second;
  }
  const Measured& add(const std::string& key, const std::string& test, const std::string& sets, const Measured& m) {
    const bool fresh = !std::ifstream(path_).good();
    std::ostringstream line;
    if (fresh)
      line << "key\ttest\toverrides\twall_time_s\tload_1min\tcells\tsteps\tblew_up\tstop_reason\tpeak_stress_MPa\t"
              "youngs_modulus_GPa\tejected_kinetic_energy_J_per_m\n";
    char nums[160];
    std::snprintf(nums, sizeof nums, "%.9g\t%.9g\t%.9g", m.peak_MPa, m.E_GPa, m.ejected_ke);
    line << key << "\t" << test << "\t" << sets << "\t" << m.wall_s << "\t" << m.load << "\t" << m.cells << "\t"
         << m.steps << "\t" << (m.blew_up ? 1 : 0) << "\t" << m.stop_reason << "\t" << nums << "\n";
    // One append of the whole line (O_APPEND), so that two bench processes sharing the file
    // (bench_ensemble --shard) never interleave their lines.
    const std::string s = line.str();
    std::FILE* f = std::fopen(path_.c_str(), "a");
    if (!f || std::fwrite(s.data(), 1, s.size(), f) != s.size() || std::fclose(f) != 0)
      throw std::runtime_error(path_ + ": cannot append a run");
    return runs_[key] = m;
  }

 private:
  std::string path_;
  std::map<std::string, Measured> runs_;
};


inline double figure(const RunResult& r, const char* name) {
  for (const HeadlineFigure& f : r.figures)
    if (f.name == name) return f.value;
  return NAN;
}

// What one run of a case gave, measured for the run store.
inline Measured measure_run(const CaseSpec& cs, double (*load1)()) {
  Measured m;
  m.load = load1();
  const RunResult r = run_case(cs, RunOptions{});
  m.load = std::max(m.load, load1());
  m.wall_s = r.wall_s;
  m.cells = (long long)r.cells;
  m.steps = r.steps;
  m.blew_up = r.blew_up;
  m.stop_reason = r.blew_up ? "blow-up" : r.stop_reason;
  m.peak_MPa = r.peak_stress * 1e-6;
  m.E_GPa = r.youngs_modulus * 1e-9;
  m.ejected_ke = figure(r, "ejected_kinetic_energy_J_per_m");
  return m;
}

// The value after option argv[i] (advancing i), or exit 2 naming the program and the option.
inline std::string option_value(const char* prog, int argc, char** argv, int& i) {
  if (i + 1 >= argc) {
    std::fprintf(stderr, "%s: %s needs a value\n", prog, argv[i]);
    std::exit(2);
  }
  return argv[++i];
}

}  // namespace gbdvib::bench
