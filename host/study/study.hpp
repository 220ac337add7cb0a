// Parameter studies (`gbdvib study`): a study file's plan (parameter values × seeds over a base
// case, every run validated before any starts), the runner that skips finished runs, and the
// tables (study.csv, study_summary.csv, hoek_brown.json). Each part has its own header; this one
// gathers them for the commands and the tests.
#pragma once
#include "host/study/study_hoek_brown.hpp"  // IWYU pragma: export
#include "host/study/study_plan.hpp"        // IWYU pragma: export
#include "host/study/study_row.hpp"         // IWYU pragma: export
#include "host/study/study_runner.hpp"      // IWYU pragma: export
#include "host/study/study_tables.hpp"      // IWYU pragma: export
