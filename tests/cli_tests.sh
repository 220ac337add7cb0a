#!/usr/bin/env bash
# End-to-end checks of the command line: help, check, bad input (exit 2, nothing written),
# bitwise determinism across thread counts, the blow-up guard (exit 3, last good state), and
# gbdvib calibrate (a bad file, a dry run, interrupted and continued).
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

# Every file the project ships in cases/ is valid as what it is: a calibration (calibrate --dry-run),
# a study (study --dry-run) or a case (check), and none of them writes anything. A renamed key or a
# moved include fails here, not in a user's first run.
shipped_fails=0
while IFS= read -r f; do
  if grep -q '^\[calibration\]' "$f"; then "$exe" calibrate "$f" --dry-run --out shipped_out >/dev/null 2>shipped.err
  elif grep -q '^\[study\]' "$f"; then "$exe" study "$f" --dry-run --out shipped_out >/dev/null 2>shipped.err
  else "$exe" check "$f" >/dev/null 2>shipped.err; fi ||
    { shipped_fails=$((shipped_fails + 1)); echo "  ${f#$src/}: $(head -c 300 shipped.err)"; }
done < <(find "$src/cases" -name '*.toml' | sort)
[ $shipped_fails = 0 ] && [ ! -e shipped_out ] && ok "every file in cases/ is a valid case, study or calibration" ||
  bad "shipped files in cases/: $shipped_fails invalid"

"$exe" run "$src/cases/ucs_homogeneous.toml" --set material.mu=0.7 --out bad_out >bad.txt 2>&1
rc=$?
[ $rc = 2 ] && grep -q "material.mu = 0.7" bad.txt && grep -q "(-1, 0.5)" bad.txt && [ ! -e bad_out ] &&
  ok "bad input: exit 2, names key, value and range, writes nothing" || { bad "bad input (rc $rc)"; cat bad.txt; }

"$exe" run "$src/cases/nonexistent.toml" >missing.txt 2>&1
[ $? = 2 ] && grep -q "nonexistent.toml" missing.txt && ok "missing case file: exit 2 naming it" || bad "missing case file"

# The command line itself: every misuse is bad input, exit 2.
"$exe" frobnicate x >unknown.txt 2>&1
rc=$?
[ $rc = 2 ] && grep -qF "error: unknown subcommand 'frobnicate'; the subcommands are run, check, grains, study, calibrate, pictures" unknown.txt &&
  ok "an unknown subcommand: exit 2, named, the valid ones listed" || { bad "unknown subcommand (rc $rc)"; cat unknown.txt; }
syntax_ok=1
for args in "" "run" "run --bogus x" "pictures"; do
  # shellcheck disable=SC2086
  "$exe" $args >syntax.txt 2>&1
  rc=$?
  [ $rc = 2 ] && [ -s syntax.txt ] || { syntax_ok=0; bad "'gbdvib $args': exit $rc, not 2"; cat syntax.txt; }
done
[ $syntax_ok = 1 ] && ok "no subcommand, a missing argument, an unknown option: exit 2 with CLI11's message"

# An empty case file (or comments only) is refused, naming it, before anything is written.
printf '# nothing yet\n\n' >empty.toml
"$exe" run empty.toml --out empty_out >empty.txt 2>&1
rc=$?
[ $rc = 2 ] && grep -qF "error: empty.toml: the case file sets no keys" empty.txt && [ ! -e empty_out ] &&
  ok "an empty case file: exit 2 naming it, nothing written" || { bad "empty case file (rc $rc)"; cat empty.txt; }

# OpenMP's binding: unset, it is set (no Kokkos warning on every run): spread over threads, or
# off for one thread; a user's own value is kept.
bind_of() { sed -n "s/^  OMP_PROC_BIND = '\(.*\)'/\1/p" "$1" | tail -1; }
env -u OMP_PROC_BIND -u OMP_PLACES OMP_NUM_THREADS=2 OMP_DISPLAY_ENV=true "$exe" run "$src/cases/ucs_homogeneous.toml" \
  "${small[@]}" --set stop.steps=5 --out omp2 >omp2.txt 2>&1
rc2=$?
env -u OMP_PROC_BIND -u OMP_PLACES OMP_NUM_THREADS=1 OMP_DISPLAY_ENV=true "$exe" run "$src/cases/ucs_homogeneous.toml" \
  "${small[@]}" --set stop.steps=5 --out omp1 >omp1.txt 2>&1
rc1=$?
OMP_PROC_BIND=close OMP_NUM_THREADS=2 OMP_DISPLAY_ENV=true "$exe" run "$src/cases/ucs_homogeneous.toml" \
  "${small[@]}" --set stop.steps=5 --out ompc >ompc.txt 2>&1
rcc=$?
if [ "$rc2$rc1$rcc" = 000 ] && ! grep -q "WARNING: OMP_PROC_BIND" omp2.txt omp1.txt && [ "$(bind_of omp2.txt)" = SPREAD ] &&
  grep -q "^  OMP_PLACES = '{" omp2.txt && [ "$(bind_of omp1.txt)" = FALSE ] && [ "$(bind_of ompc.txt)" = CLOSE ]; then
  ok "OMP_PROC_BIND unset: no Kokkos warning, spread (2 threads) or false (1 thread); the user's close kept"
else
  bad "OpenMP defaults (rc $rc2 $rc1 $rcc): $(bind_of omp2.txt) $(bind_of omp1.txt) $(bind_of ompc.txt)"; cat omp2.txt
fi

# Ctrl-C (or SIGTERM) while the mesh is made: the process ends at once, 130 / 143 like an
# interrupted run, saying so; nothing is written (the output folder is not even made).
for sig in INT TERM; do
  want=$([ $sig = INT ] && echo 130 || echo 143)
  OMP_NUM_THREADS=1 "$exe" run "$src/cases/ucs_homogeneous.toml" --set mesh.size_mm=0.1 --out "mesh$sig" >"mesh$sig.txt" 2>&1 &
  pid=$!
  sleep 1
  kill -$sig $pid
  wait $pid
  rc=$?
  [ $rc = "$want" ] && grep -q "interrupted by SIG$sig while setting up the run" "mesh$sig.txt" && [ ! -e "mesh$sig" ] &&
    ok "SIG$sig while meshing: exit $want at once, nothing written" || { bad "SIG$sig while meshing (rc $rc)"; cat "mesh$sig.txt"; }
done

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

# --out holding a run: refused (exit 2) naming the folder and --overwrite, nothing touched; with
# --overwrite the old run's files go (a stale picture too) and foreign files stay.
cp t1/summary.json t1_summary.json
"$exe" run "$src/cases/ucs_homogeneous.toml" "${small[@]}" --out t1 >again.txt 2>&1
rc=$?
[ $rc = 2 ] && grep -q "^error: --out t1: holds another run (" again.txt && grep -q -- "give --overwrite" again.txt &&
  cmp -s t1/summary.json t1_summary.json && ok "--out holding a run: exit 2, names the folder and --overwrite" ||
  { bad "--out holding a run (rc $rc)"; cat again.txt; }
echo mine >t1/notes.txt
echo old >t1/failure_old_000000007.png
OMP_NUM_THREADS=1 "$exe" run "$src/cases/ucs_homogeneous.toml" "${small[@]}" --out t1 --overwrite >over.txt 2>&1
rc=$?
[ $rc = 0 ] && [ -f t1/notes.txt ] && [ ! -e t1/failure_old_000000007.png ] && [ -s t1/summary.json ] &&
  [ "$(grep state_digest t1/summary.json)" = "$d1" ] &&
  ok "--overwrite: the old run's files removed, foreign ones kept, the run redone" || { bad "--overwrite (rc $rc)"; cat over.txt; }
rm t1/notes.txt

# Provenance: --version and summary.json name the same build, a commit of this source tree (with
# -dirty when its tracked files had changes), or "unknown" outside git. The binary is as old as
# its last build, so the commit may be HEAD's parent after a commit without a rebuild; that the
# commit is HEAD's exactly when built is tests/source_commit_test.sh's check.
"$exe" --version >version.txt 2>&1
rc=$?
built=$(sed -n 's/^gbdvib [0-9]*\.[0-9]*\.[0-9]* (source \(.*\))$/\1/p' version.txt)
if git -C "$src" rev-parse HEAD >/dev/null 2>&1; then
  git -C "$src" cat-file -e "${built%-dirty}^{commit}" 2>/dev/null && known=1 || known=0
else
  [ "$built" = unknown ] && known=1 || known=0
fi
[ $rc = 0 ] && [ $known = 1 ] && grep -q "\"source_commit\": \"$built\"" t1/summary.json &&
  grep -q '"gbdvib_version": "[0-9]' t1/summary.json &&
  ok "--version and summary.json: source $built" || { bad "--version (rc $rc): '$built'"; cat version.txt; }

"$exe" run "$src/cases/ucs_homogeneous.toml" "${small[@]}" --set solver.safety_factor=1.5 --out blow >blow.txt 2>&1
rc=$?
[ $rc = 3 ] && grep -q "numerical blow-up at step" blow.txt && grep -q "safety_factor" blow.txt &&
  [ -s blow/last_good_state.h5 ] && grep -q '"status": "blow-up"' blow/summary.json &&
  ok "safety factor 1.5: blow-up guard, exit 3, last good state written" || { bad "blow-up guard (rc $rc)"; cat blow.txt; }

# gbdvib study --shard: a bad K/N stops with exit 2 before anything, naming what is allowed.
"$exe" study "$src/cases/paper/studies/lab_tests.toml" --shard 3/2 --out shard_bad >shard_bad.txt 2>&1
[ $? = 2 ] && grep -q "must be K/N" shard_bad.txt && [ ! -e shard_bad ] && ok "study --shard 3/2: exit 2, nothing written" ||
  { bad "study --shard 3/2"; cat shard_bad.txt; }

# gbdvib study --tables: runs nothing (no run folder, no Kokkos) and writes the tables of what has
# finished so far, here none; with --dry-run or --shard it is refused (exit 2).
"$exe" study "$src/cases/paper/studies/lab_tests.toml" --tables --out tables_only >tables_only.txt 2>&1
rc=$?
[ $rc = 0 ] && [ "$(wc -l <tables_only/study.csv)" = 1 ] && [ -z "$(ls tables_only/runs)" ] &&
  grep -q "tables only (nothing ran): of its 6 runs, 0 are finished, 0 failed and 6 not yet" tables_only.txt &&
  ok "study --tables: exit 0, the tables' header only, nothing run" || { bad "study --tables (rc $rc)"; cat tables_only.txt; }
"$exe" study "$src/cases/paper/studies/lab_tests.toml" --tables --shard 1/2 --out tables_bad >tables_bad.txt 2>&1
[ $? = 2 ] && [ ! -e tables_bad ] && ok "study --tables --shard: exit 2, nothing written" ||
  { bad "study --tables --shard"; cat tables_bad.txt; }

# gbdvib calibrate (docs/calibration.md): a bad file stops with exit 2 before any run, naming the
# file, key, value and what is allowed; the paper's file dry-runs; SIGTERM stops a calibration,
# its run leaves a checkpoint, and the same command continues it to the bits of a calibration
# never stopped.
mkdir -p cal
printf '[material]\nE_GPa = 5.0\neps_r = 2.8e-3\n' >cal/mat.toml
printf '%s\n' 'include = "mat.toml"' '[geometry]' 'height_mm = 4.0' 'thickness_mm = 2.0' '[mesh]' 'size_mm = 0.5' \
  '[loading]' 'test = "direct_tension"' 'platen_velocity_m_s = 0.002' '[stop]' 'post_peak_fraction = 0.3' \
  'strain = 0.02' '[output]' 'progress = false' 'pictures = false' 'snapshot_events = false' 'sample_every = 1' \
  >cal/tension.toml
printf '%s\n' '[calibration]' 'name = "tiny"' 'material = "mat.toml"' '[tests.tension]' 'case = "tension.toml"' \
  '[[targets]]' 'name = "E"' 'test = "tension"' 'figure = "youngs_modulus_GPa"' 'value = 15.5' \
  '[[parameters]]' 'name = "modulus"' 'keys = ["material.E_GPa"]' 'scale = true' 'lower = 0.5' 'upper = 4.0' \
  '[[stages]]' 'name = "elastic"' 'targets = ["E"]' 'parameters = ["modulus"]' 'method = "linear"' \
  'max_evaluations = 1' >cal/cal.toml
sed -e 's/^upper = 4.0/upper = 0.4/' cal/cal.toml >cal/bad.toml
"$exe" calibrate cal/bad.toml --out cal_bad >cal_bad.txt 2>&1
rc=$?
[ $rc = 2 ] && grep -qF "error: cal/bad.toml: parameters[1].lower = 0.5: must be below upper = 0.4" cal_bad.txt &&
  [ ! -e cal_bad ] && ok "calibrate: a bad file exits 2 before any run, naming file, key and value" ||
  { bad "calibrate bad file (rc $rc)"; cat cal_bad.txt; }
"$exe" calibrate "$src/cases/paper/calibrate_granite.toml" --out cal_dry --dry-run >cal_dry.txt 2>&1 &&
  grep -q "calibration granite: valid; at most" cal_dry.txt && [ ! -e cal_dry ] &&
  ok "calibrate --dry-run of the paper's file: valid, nothing written" || { bad "calibrate --dry-run"; cat cal_dry.txt; }
"$exe" calibrate cal/cal.toml --out cal_ref >cal_ref.txt 2>&1 || { bad "calibrate"; cat cal_ref.txt; }
"$exe" calibrate cal/cal.toml --out cal_int >cal_int.txt 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  f=$(ls cal_int/runs/*/timeseries.csv 2>/dev/null | head -1)
  [ -n "$f" ] && [ "$(wc -l <"$f")" -gt 2000 ] && break
  sleep 0.05
done
kill -TERM $pid
wait $pid
rc=$?
[ $rc = 143 ] && grep -q "interrupted (signal 15)" cal_int.txt && ls cal_int/runs/*/checkpoint.h5 >/dev/null 2>&1 &&
  ok "calibrate: SIGTERM, exit 143, the run left its checkpoint" || { bad "calibrate SIGTERM (rc $rc)"; cat cal_int.txt; }
"$exe" calibrate cal/cal.toml --out cal_int >cal_int2.txt 2>&1 || { bad "calibrate continued"; cat cal_int2.txt; }
cut -d, -f1-8 cal_ref/calibration.csv >ref_cols.csv
cut -d, -f1-8 cal_int/calibration.csv >int_cols.csv
if grep -q '"restarted_from"' cal_int/runs/*/summary.json && cmp -s ref_cols.csv int_cols.csv &&
  [ "$(grep -h state_digest cal_ref/runs/*/summary.json)" = "$(grep -h state_digest cal_int/runs/*/summary.json)" ]; then
  ok "calibrate continued: the run restarted from its checkpoint, the same figures and state as never stopped"
else
  bad "calibrate continued"; cat cal_int2.txt int_cols.csv ref_cols.csv
fi

echo "cli: $pass passed, $fail failed"
[ $fail = 0 ]
