// libFuzzer target: the case-file reader (parse_case) on any text. A bad case is a CaseError
// (or, for a file it names that cannot be used, another std::exception): anything else, a
// crash, a hang or a leak is a finding.
#include "host/case/case_file.hpp"
#include "tests/fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    gbdvib::parse_case(gbdvib::fuzz::text_of(data, size), "fuzz.toml", {}, gbdvib::fuzz::work_dir());
  } catch (const std::exception&) {
  }
  return 0;
}
