#!/usr/bin/env bash
# ParaView end to end on the snapshot fixture, with Debian's pvpython on a virtual X server: its readers
# and filters on the series (check_paraview.py), then scripts/paraview_open.py: a picture per
# snapshot, none blank, the crack classes in their colours, the legends' names taken from the
# file (a renamed mineral shows up renamed), clear errors for a missing run and an unknown field.
# Exit 77 (CTest's SKIP_RETURN_CODE) with a message where pvpython or Xvfb is not installed.
#
# One Xvfb serves every pvpython call, and Xvfb picks a free display number itself (-displayfd):
# `xvfb-run -a` per call raced (CI, stop 17): it chooses the number from the lock files in /tmp
# before its server runs, so a server still going down, or another job's, left pvpython with
# "bad X server connection. DISPLAY=:99" in two of nine checks. -noreset: an X server resets when
# its last client leaves, and a pvpython that connects during the reset is refused the same way
# (CI, stop 19: "bad X server connection. DISPLAY=:0" in the fourth check, after three had passed;
# measured on the dev VM: xdpyinfo right after a GLX client, 9 of 500 refused without it, 0 of 500 with).
set -u
fixture=$(cd "$1" && pwd)   # a folder holding snapshots.h5, snapshots.xdmf, snapshots_reference.xdmf
root=$(cd "$2" && pwd)
for p in pvpython Xvfb; do
  command -v "$p" >/dev/null || {
    echo "skipped: $p is not installed (Debian: apt-get install paraview python3-paraview xvfb)"
    exit 77
  }
done
source "$(dirname "${BASH_SOURCE[0]}")/cli_common.sh"
Xvfb -displayfd 3 -noreset -screen 0 1280x1024x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null; rm -rf "$work"' EXIT
# -displayfd writes the number once the server accepts connections
for _ in $(seq 200); do
  grep -q '^[0-9][0-9]*$' "$work/display" 2>/dev/null && break
  kill -0 $xvfb 2>/dev/null || break
  sleep 0.05
done
grep -q '^[0-9][0-9]*$' "$work/display" 2>/dev/null ||
  { echo "FAILED: Xvfb did not start (10 s):"; cat "$work/xvfb.log"; exit 1; }
export DISPLAY=":$(cat "$work/display")"
pv() { pvpython "$@"; }
check_png=(/usr/bin/python3 "$root/tests/check_paraview_pictures.py")

pv "$root/tests/check_paraview.py" "$fixture" >c.txt 2>&1 && ok "ParaView's readers and filters on the series" ||
  { bad "check_paraview.py"; cat c.txt; }

cp "$fixture"/snapshots.h5 "$fixture"/snapshots.xdmf "$fixture"/snapshots_reference.xdmf "$work/"
run=$work
n=$(/usr/bin/python3 -c 'import h5py, sys; print(len(h5py.File(sys.argv[1], "r")["snapshots"]))' "$run/snapshots.h5")

pv "$root/scripts/paraview_open.py" "$run" --field crack_class --width 500 --out "$work/cc" >p1.txt 2>&1
rc=$?
[ $rc = 0 ] && [ "$(ls "$work/cc" | grep -c '^crack_class_[0-9]*\.png$')" = "$n" ] &&
  ok "crack_class: $n pictures, one per snapshot" || { bad "crack_class pictures (rc $rc)"; cat p1.txt; ls "$work/cc"; }
"${check_png[@]}" "$run/snapshots.h5" "$work/cc" crack_class >k1.txt 2>&1 &&
  ok "crack_class pictures not blank, each class of the last snapshot in its colour" || { bad "crack_class pictures"; cat k1.txt; }

pv "$root/scripts/paraview_open.py" "$run" --field displacement_m --width 500 --out "$work/u" >p2.txt 2>&1 &&
  "${check_png[@]}" "$run/snapshots.h5" "$work/u" displacement_m >k2.txt 2>&1 &&
  ok "displacement_m: pictures not blank" || { bad "displacement_m pictures"; cat p2.txt k2.txt 2>/dev/null; }

# the legends come from the file: rename a mineral in the XDMF's legend, and --list and the
# mineral_index caption follow
first=$(/usr/bin/python3 -c 'import h5py, sys; n = h5py.File(sys.argv[1], "r")["mesh/mineral_names"][0]; print(n.decode() if isinstance(n, bytes) else n)' "$run/snapshots.h5")
pv "$root/scripts/paraview_open.py" "$run" --list >l1.txt 2>&1
grep -q "^mineral_index: .*'$first'" l1.txt && grep -q "^crack_class: .*'intra-granular shear'" l1.txt &&
  ok "--list: the legends of mineral_index ($first, …) and crack_class from the file" || { bad "--list"; cat l1.txt; }
sed -i "s/=$first;/=Testite;/; s/=$first\"/=Testite\"/" "$run/snapshots_reference.xdmf"
pv "$root/scripts/paraview_open.py" "$run" --list >l2.txt 2>&1
grep -q "^mineral_index: .*'Testite'" l2.txt && ! grep -q "^mineral_index: .*'$first'" l2.txt &&
  ok "a mineral renamed in the file is renamed in the legend" || { bad "renamed legend"; cat l2.txt; }
pv "$root/scripts/paraview_open.py" "$run" --field mineral_index --width 500 --out "$work/min" >p3.txt 2>&1 &&
  "${check_png[@]}" "$run/snapshots.h5" "$work/min" mineral_index >k3.txt 2>&1 &&
  ok "mineral_index: pictures not blank" || { bad "mineral_index pictures"; cat p3.txt k3.txt 2>/dev/null; }

pv "$root/scripts/paraview_open.py" "$run" --field no_such_field --out "$work/x" >e1.txt 2>&1
rc=$?
[ $rc = 2 ] && grep -q "no field no_such_field; there are .*crack_class" e1.txt &&
  ok "an unknown field: exit 2 naming it and the fields there are" || { bad "unknown field (rc $rc)"; cat e1.txt; }
pv "$root/scripts/paraview_open.py" "$work/nowhere" >e2.txt 2>&1
rc=$?
[ $rc = 1 ] && grep -q "nowhere/snapshots_reference.xdmf: no such file" e2.txt &&
  ok "a missing run: exit 1 naming the file" || { bad "missing run (rc $rc)"; cat e2.txt; }

echo "$pass passed, $fail failed"
[ $fail = 0 ]
