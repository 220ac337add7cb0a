// A study's plan: the study file read and checked (host/study/study_file.cpp), then expanded into runs,
// parameter values × seeds over a base case, every run's case validated before any starts
// (host/study/study_plan.cpp).
#pragma once
#include <string>
#include <vector>

#include "host/case/case_spec.hpp"

namespace gbdvib {

// One [[study.parameter]]: a case key as --set takes it and the values it goes through.
struct StudyParameter {
  std::string key;                  // "geometry.height_mm"
  std::vector<std::string> values;  // TOML text of each value as --set takes it: 20.0, "quad"
  std::vector<std::string> cells;   // the same for tables: strings without their quotes
  std::vector<double> numbers;      // the value as a number (NaN for a string or boolean)
  std::vector<std::string> labels;  // one per value: given, or "<key>=<value>"
};

enum class StudyMode { grid, zip };

// Where an SFUT run's reference UCS comes from (its face is released at sfut.release_fraction of
// it): the case's own sfut.reference_ucs_MPa or reference_summary ("case"), or, as the paper's
// "when the axial stress reaches about 80 % of the UCS of the specimen" reads (section 4), the
// peak of a uniaxial run of the same specimen: the run's case with loading.test = "uniaxial_compression", run
// first ("own_ucs"), so that specimens of different strength are released at the same fraction
// of their own strength.
enum class SfutReference { case_file, own_ucs };

// One run of the plan: a combination of parameter values, and a seed.
struct StudyRun {
  std::string label;              // unique; the run's folder DIR/runs/<label>
  std::size_t combination = 0;    // index into StudyPlan::combination_labels
  std::vector<std::size_t> value; // per parameter: the index of its value
  std::string seed;               // grains.seed as text; "" for a homogeneous case
  std::vector<std::string> sets;  // the run's overrides: the study's set, parameters, seed
  CaseSpec cs;                    // the base case with `sets` applied, validated
  std::string digest;             // case_digest(cs); with an own UCS, of cs and ucs_digest together
  // sfut_reference = "own_ucs": the run's own UCS run (`sets`, loading.test = "uniaxial_compression",
  // the study's reference_set) in DIR/reference_runs/<label>; cs then holds a stand-in reference
  // (own_ucs_case gives the real one).
  std::vector<std::string> ucs_sets;
  CaseSpec ucs_cs;
  std::string ucs_digest;
};

struct StudyPlan {
  std::string file;  // the study file as given
  std::string name;
  std::string base;  // the base case's path (from the study file's folder)
  StudyMode mode = StudyMode::grid;
  std::vector<StudyParameter> parameters;
  std::vector<long long> seeds;  // empty: the base's own seed
  std::vector<std::string> sets;
  SfutReference sfut_reference = SfutReference::case_file;
  // study.reference_set: overrides of the own UCS runs only, after the run's (e.g. an earlier stop
  // past the peak, which is all the reference reads)
  std::vector<std::string> reference_sets;
  std::vector<std::string> combination_labels;  // one per combination of parameter values
  std::vector<StudyRun> runs;  // combination by combination, seeds inner
};

// Reads and validates a study file: its keys, then every run's case (load_case of the base with
// the run's overrides). Throws CaseError with one line per problem, each naming the study file,
// the key, the value and what is allowed, before any run.
StudyPlan load_study(const std::string& path);
// The same from text: `source_name` is what errors name (and whose stem is the default name),
// `dir` the folder the base path is taken from.
StudyPlan parse_study(const std::string& text, const std::string& source_name, const std::string& dir);

// Default labels, the runs of the plan (combination by combination, seeds inner) and each run's
// case loaded with its overrides; throws CaseError with every problem. parse_study calls it.
void expand_study(StudyPlan& plan);

// FNV-1a (64 bit, hex) of the resolved case text: a run is finished only for the same case.
std::string case_digest(const CaseSpec& cs);

// An own-UCS run's SFUT case: the run's overrides with sfut.reference_ucs_MPa its own UCS run's
// peak. Throws CaseError (e.g. an approach stress that the own UCS puts above the release stress).
CaseSpec own_ucs_case(const StudyPlan& plan, const StudyRun& run, double own_ucs_MPa);

}  // namespace gbdvib
