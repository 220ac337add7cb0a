#!/usr/bin/env bash
# End-to-end checks of the command line: help, check, bad input (exit 2, nothing written),
# bitwise determinism across thread counts, and the blow-up guard (exit 3, last good state).
set -u
exe=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/cli_common.sh"
export OMP_PROC_BIND=spread OMP_PLACES=threads
small=(--set geometry.height_mm=20 --set geometry.thickness_mm=10 --set mesh.size_mm=1
  --set stop.strain=0.004 --set output.progress=false)

"$exe" --help >help.txt 2>&1 && grep -q "run" help.txt && grep -q "check" help.txt && ok "--help lists run and check" || bad "--help"

"$exe" check "$src/cases/ucs_homogeneous.toml" >check.txt 2>&1 && grep -q "size_mm = 2" check.txt &&
  ok "check prints the resolved case" || bad "check"

"$exe" run "$src/cases/ucs_homogeneous.toml" --set material.mu=0.7 --out bad_out >bad.txt 2>&1
rc=$?
[ $rc = 2 ] && grep -q "material.mu = 0.7" bad.txt && grep -q "(-1, 0.5)" bad.txt && [ ! -e bad_out ] &&
  ok "bad input: exit 2, names key, value and range, writes nothing" || { bad "bad input (rc $rc)"; cat bad.txt; }

"$exe" run "$src/cases/nonexistent.toml" >missing.txt 2>&1
[ $? = 2 ] && grep -q "nonexistent.toml" missing.txt && ok "missing case file: exit 2 naming it" || bad "missing case file"

OMP_NUM_THREADS=1 "$exe" run "$src/cases/ucs_homogeneous.toml" "${small[@]}" --out t1 >t1.txt 2>&1 || bad "run with 1 thread"
OMP_NUM_THREADS=2 "$exe" run "$src/cases/ucs_homogeneous.toml" "${small[@]}" --out t2 >t2.txt 2>&1 || bad "run with 2 threads"
d1=$(grep state_digest t1/summary.json) d2=$(grep state_digest t2/summary.json)
if [ -n "$d1" ] && [ "$d1" = "$d2" ] && cmp -s t1/timeseries.csv t2/timeseries.csv &&
  grep -q '"threads": 1' t1/summary.json && grep -q '"threads": 2' t2/summary.json; then
  ok "1 and 2 threads: identical state digest and time series"
else
  bad "determinism across thread counts: $d1 vs $d2"
fi
[ -s t1/final_state.h5 ] && grep -q '"status": "completed"' t1/summary.json && ok "outputs of a run" || bad "outputs"

"$exe" run "$src/cases/ucs_homogeneous.toml" "${small[@]}" --set solver.safety_factor=1.5 --out blow >blow.txt 2>&1
rc=$?
[ $rc = 3 ] && grep -q "numerical blow-up at step" blow.txt && grep -q "safety_factor" blow.txt &&
  [ -s blow/last_good_state.h5 ] && grep -q '"status": "blow-up"' blow/summary.json &&
  ok "safety factor 1.5: blow-up guard, exit 3, last good state written" || { bad "blow-up guard (rc $rc)"; cat blow.txt; }

echo "cli: $pass passed, $fail failed"
[ $fail = 0 ]
