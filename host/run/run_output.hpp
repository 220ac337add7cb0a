// The files of a run: timeseries.csv (one row per sample, flushed as it goes) and summary.json.
#pragma once
#include <cstdio>
#include <string>

#include "host/case/case_spec.hpp"
#include "host/analysis/fragments.hpp"
#include "host/run/run.hpp"

namespace gbdvib {

class SeriesWriter {
 public:
  explicit SeriesWriter(const std::string& path);  // empty path: writes nothing
  ~SeriesWriter();
  SeriesWriter(const SeriesWriter&) = delete;
  SeriesWriter& operator=(const SeriesWriter&) = delete;
  void row(const SeriesRow& r);
  void flush();

 private:
  std::FILE* f_ = nullptr;
};

// Written atomically (temporary file, then rename). wall_time_s there is up to the summary.
void write_summary(const std::string& path, const CaseSpec& cs, const RunResult& r, const FragmentStats& burst,
                   std::size_t num_tri, std::size_t num_quad, int threads);

}  // namespace gbdvib
