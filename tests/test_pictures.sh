#!/usr/bin/env bash
# `gbdvib pictures` end to end on the snapshot fixture: a failure picture per event, a frame per
# snapshot (or every K-th), the animation when ffmpeg is on PATH, exit 1 with a message and the
# PNGs written when it is not, and a clear error for a folder without snapshots.h5.
set -u
exe=$1
fixture=$2
source "$(dirname "${BASH_SOURCE[0]}")/cli_common.sh"
png() { [ -s "$1" ] && [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }

"$fixture" "$work/run" >/dev/null || { echo "FAILED: the fixture"; exit 1; }
out=$work/run

"$exe" pictures "$out" --no-animation >p1.txt 2>&1
rc=$?
[ $rc = 0 ] || { bad "pictures --no-animation: exit $rc"; cat p1.txt; }
png "$out/failure_peak_000001500.png" && png "$out/failure_end_000003000.png" &&
  [ "$(ls "$out" | grep -c '^failure_')" = 2 ] && ok "a failure picture per event snapshot (not the interval one)" ||
  { bad "failure pictures"; ls "$out"; }
png "$out/frames/frame_00000.png" && png "$out/frames/frame_00002.png" && [ "$(ls "$out/frames" | wc -l)" = 3 ] &&
  ok "a frame per snapshot" || { bad "frames"; ls "$out/frames"; }
grep -q "MPa" p1.txt && grep -q " ms" p1.txt && [ ! -e "$out/animation.mp4" ] &&
  ok "progress with units, no animation with --no-animation" || { bad "progress output"; cat p1.txt; }

"$exe" pictures "$out" --every 2 --no-animation >p2.txt 2>&1 && [ "$(ls "$out/frames" | wc -l)" = 2 ] &&
  ok "--every 2: frames of snapshots 0 and 2, the old frames removed" || { bad "--every 2"; ls "$out/frames"; }

PATH=/nonexistent "$exe" pictures "$out" >p3.txt 2>&1
rc=$?
[ $rc = 1 ] && grep -q "ffmpeg" p3.txt && png "$out/frames/frame_00002.png" && [ ! -e "$out/animation.mp4" ] &&
  ok "no ffmpeg on PATH: exit 1 with a message, the PNGs written" || { bad "no ffmpeg (rc $rc)"; cat p3.txt; }

if command -v ffmpeg >/dev/null; then
  "$exe" pictures "$out" >p4.txt 2>&1
  rc=$?
  [ $rc = 0 ] && [ -s "$out/animation.mp4" ] && [ ! -e "$out/animation.mp4.tmp" ] &&
    ok "animation.mp4 with ffmpeg" || { bad "animation (rc $rc)"; cat p4.txt; }
else
  echo "skipped: animation.mp4 (ffmpeg not installed)"
fi

mkdir -p "$work/empty"
"$exe" pictures "$work/empty" >p5.txt 2>&1
rc=$?
[ $rc = 1 ] && grep -q "snapshots.h5" p5.txt && ok "no snapshots.h5: exit 1 naming it" || { bad "no snapshots.h5 (rc $rc)"; cat p5.txt; }

echo "$pass passed, $fail failed"
[ $fail = 0 ]
