// libFuzzer target: the study-file reader (parse_study, which expands the plan and reads every
// run's case) on any text, its folder holding base.toml (a small valid case).
#include "host/study/study.hpp"
#include "tests/fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    gbdvib::parse_study(gbdvib::fuzz::text_of(data, size), "fuzz.toml", gbdvib::fuzz::work_dir());
  } catch (const std::exception&) {
  }
  return 0;
}
