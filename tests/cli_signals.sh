#!/usr/bin/env bash
# Interruption end to end: Ctrl-C (SIGINT) and SIGTERM end a run with exit 130 / 143, a final
# checkpoint, a flushed time series and a message; `--restart` from it ends in the same bits as
# a run never stopped; SIGKILL in the middle of checkpoint writes never leaves a checkpoint
# that cannot be read.
set -u
exe=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/cli_common.sh"
export OMP_PROC_BIND=spread OMP_PLACES=threads OMP_NUM_THREADS=1
case_file=$src/cases/ucs_granite.toml
small=(--set geometry.height_mm=30 --set geometry.thickness_mm=15 --set mesh.size_mm=1
  --set loading.platen_velocity_m_s=0.2 --set stop.strain=0.012 --set output.progress=false
  --set output.pictures=false --set output.snapshot_events=false)

"$exe" run "$case_file" "${small[@]}" --out ref >ref.txt 2>&1 || { bad "reference run"; cat ref.txt; }

# Waits until the run in out dir $1 (process $3) has written $2 rows of its time series; fails
# when the run ends first. The deadline is generous (300 s while the run lives): on a machine busy
# with other work the rows come late, not never.
wait_rows() {
  local i=0
  while kill -0 "$3" 2>/dev/null && [ $i -lt 6000 ]; do
    [ -f "$1/timeseries.csv" ] && [ "$(wc -l <"$1/timeseries.csv")" -gt "$2" ] && return 0
    sleep 0.05
    i=$((i + 1))
  done
  # The rows may have come between the last look and the run's end.
  [ -f "$1/timeseries.csv" ] && [ "$(wc -l <"$1/timeseries.csv")" -gt "$2" ]
}

# The interrupted runs carry --set words a shell must have quoted (a space, double quotes): the
# command the message prints is run as it is printed.
quoted=(--set "stop.strain = 0.012" --set 'case.name="signals"')
for sig in INT TERM; do
  want=$([ $sig = INT ] && echo 130 || echo 143)
  "$exe" run "$case_file" "${small[@]}" "${quoted[@]}" --out "s$sig" >"s$sig.txt" 2>&1 &
  pid=$!
  wait_rows "s$sig" 15 $pid || bad "SIG$sig: the run ended before its 15th row"
  kill -$sig $pid
  wait $pid
  rc=$?
  if [ $rc = "$want" ] && grep -q "interrupted by SIG$sig" "s$sig.txt" && [ -s "s$sig/checkpoint.h5" ] &&
    grep -q '"status": "interrupted"' "s$sig/summary.json" && grep -q -- "--restart" "s$sig.txt"; then
    ok "SIG$sig: exit $want, checkpoint, summary says interrupted, the message says how to continue"
  else
    bad "SIG$sig (rc $rc)"
    cat "s$sig.txt"
  fi
  # The step and time it names are the checkpoint's (not the last sampled row's), and the
  # summary's; the checkpoint names the build.
  said=$(sed -n 's/.* at step \([0-9]*\) (t = \([^ ]*\) s);.*/\1 \2/p' "s$sig.txt")
  if /usr/bin/python3 - "s$sig/checkpoint.h5" "s$sig/summary.json" "$said" "$("$exe" --version)" <<'PY'
import json, sys, h5py
f = h5py.File(sys.argv[1], "r")
s = json.load(open(sys.argv[2]))
step, t = sys.argv[3].split()
loop = f["loop"][()]
attr = lambda k: f.attrs[k].decode() if isinstance(f.attrs[k], bytes) else f.attrs[k]
assert int(step) == int(loop[0]) == s["steps"], (step, loop[0], s["steps"])
assert abs(float(t) - loop[1]) <= 1e-8 * loop[1] and abs(s["simulated_time_s"] - loop[1]) <= 1e-8 * loop[1], (t, loop[1])
assert sys.argv[4] == "gbdvib %s (source %s)" % (attr("gbdvib_version"), attr("source_commit")), sys.argv[4]
PY
  then ok "SIG$sig: the message's step and time are the checkpoint's and the summary's; the checkpoint names the build"
  else bad "SIG$sig: step and time '$said'"; fi
  command=$(sed -n '/continue with$/{n;s/^  //p}' "s$sig.txt")
  case $command in "$exe run "*) ;; *) bad "SIG$sig: no restart command: $command" ;; esac
  eval "$command" >"r$sig.txt" 2>&1 || { bad "restart after SIG$sig with the printed command"; cat "r$sig.txt"; }
  d0=$(grep state_digest ref/summary.json) d1=$(grep state_digest "s$sig/summary.json")
  if [ -n "$d0" ] && [ "$d0" = "$d1" ] && cmp -s ref/timeseries.csv "s$sig/timeseries.csv" &&
    grep -q '"restarted_from"' "s$sig/summary.json"; then
    ok "restart after SIG$sig with the printed command: same state digest and time series bytes as the uninterrupted run"
  else
    bad "restart after SIG$sig: $d0 vs $d1"
  fi
done

"$exe" run "$case_file" --restart nothing.h5 >norestart.txt 2>&1
[ $? = 2 ] && grep -q "nothing.h5" norestart.txt && ok "--restart of a missing file: exit 2 naming it" || bad "--restart missing"

# SIGKILL at random moments of a run that checkpoints every 50 steps (about every 30 ms):
# the checkpoint left behind must always read back whole.
readable=0 tries=6 midwrite=0
for i in $(seq 1 $tries); do
  rm -rf kill
  "$exe" run "$case_file" "${small[@]}" --set output.checkpoint_every_steps=50 --out kill >kill.txt 2>&1 &
  pid=$!
  wait_rows kill 10 $pid || true
  sleep "0.$((RANDOM % 10))$((RANDOM % 10))"
  kill -KILL $pid
  wait $pid 2>/dev/null
  [ -e kill/checkpoint.h5.tmp ] && midwrite=$((midwrite + 1))  # the kill landed in a write
  if /usr/bin/python3 - kill/checkpoint.h5 <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    assert f.attrs["format"].decode() if isinstance(f.attrs["format"], bytes) else f.attrs["format"]
    for name in f:
        f[name][()]
    assert f["x"].shape == f["vx"].shape and f["loop"].shape == (28,)
    assert len(f.attrs["source_commit"]) >= 7 and f.attrs["gbdvib_version"]
PY
  then readable=$((readable + 1)); fi
done
[ $readable = $tries ] && ok "SIGKILL during checkpointing: $tries of $tries checkpoints left behind read back whole ($midwrite kills landed inside a write)" ||
  bad "SIGKILL: only $readable of $tries checkpoints readable"

echo "cli signals: $pass passed, $fail failed"
[ $fail = 0 ]
