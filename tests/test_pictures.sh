#!/usr/bin/env bash
# `gbdvib pictures` end to end on the snapshot fixture: a failure picture per event, a frame per
# snapshot (or every K-th), the animation when ffmpeg is on PATH, exit 1 with a message and the
# PNGs written when it is not, and a clear error for a folder without snapshots.h5; --out
# leaving the run's own pictures alone, each --colour-by mode and --cracks-only drawing another
# picture, an unknown mode, a mode with --cracks-only and a missing run folder refused by name.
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

# --out: the pictures there, the run's own failure picture untouched
before=$(md5sum <"$out/failure_end_000003000.png")
"$exe" pictures "$out" --out "$work/elsewhere" --colour-by damage --no-animation >p6.txt 2>&1
rc=$?
[ $rc = 0 ] && png "$work/elsewhere/failure_end_000003000.png" && png "$work/elsewhere/frames/frame_00002.png" &&
  [ "$(md5sum <"$out/failure_end_000003000.png")" = "$before" ] &&
  ! cmp -s "$out/failure_end_000003000.png" "$work/elsewhere/failure_end_000003000.png" &&
  ok "--out DIR: the pictures there (by damage, not the run's), the run's own left alone" ||
  { bad "--out (rc $rc)"; cat p6.txt; ls "$work/elsewhere"; }
sums=$before
for mode in displacement velocity fragment cracks; do
  if [ $mode = cracks ]; then opt=(--cracks-only); else opt=(--colour-by $mode); fi
  "$exe" pictures "$out" --out "$work/$mode" "${opt[@]}" --no-animation >p7.txt 2>&1
  s=$(md5sum <"$work/$mode/failure_end_000003000.png" 2>/dev/null)
  [ -n "$s" ] && ! grep -qF "$s" <<<"$sums" && ok "${opt[*]}: a picture of its own" || { bad "${opt[*]}"; cat p7.txt; }
  sums="$sums
$s"
done

"$exe" pictures "$out" --colour-by heat --no-animation >p8.txt 2>&1
rc=$?
[ $rc = 1 ] && grep -q "colour-by heat: unknown colour mode; one of mineral, damage, displacement, velocity, fragment" p8.txt &&
  ok "--colour-by heat: exit 1 naming it and the modes" || { bad "--colour-by heat (rc $rc)"; cat p8.txt; }
"$exe" pictures "$out" --cracks-only --colour-by damage --no-animation >p9.txt 2>&1
rc=$?
[ $rc = 1 ] && grep -q "cracks-only colours no cells, so it takes no --colour-by (damage)" p9.txt &&
  ok "--cracks-only with --colour-by: refused" || { bad "--cracks-only --colour-by (rc $rc)"; cat p9.txt; }
"$exe" pictures "$work/no_such_run" >p10.txt 2>&1
rc=$?
[ $rc = 1 ] && grep -q "no_such_run: no such run folder" p10.txt && ok "a missing run folder: exit 1 naming it" ||
  { bad "missing run folder (rc $rc)"; cat p10.txt; }

echo "$pass passed, $fail failed"
[ $fail = 0 ]
