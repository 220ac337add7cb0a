#!/usr/bin/env bash
# The LAMMPS baseline of bench_step on this machine: LAMMPS (Debian's `lammps`, `lmp`) on the
# triangular lattice of make_lattice.py, 1 and 2 MPI ranks, cell-steps/s = triangles × steps / loop
# time. Run it beside bench_step on a quiet machine: the ratio is what the issue asks for.
#   bench/lammps/run.sh [size_mm=0.25] [steps=400]      (apt-get install lammps, once)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
size=${1:-0.25} steps=${2:-400}
command -v lmp >/dev/null || { echo "bench/lammps/run.sh: lmp not found: apt-get install lammps" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$here/make_lattice.py" --size-mm "$size" --steps "$steps" --out "$work"
tris=$(sed -n 's/.*: \([0-9]*\) triangles.*/\1/p' "$work/in.lattice" | head -1)
echo "LAMMPS $(lmp -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)$/\1/p' | head -1), $(date -u +%FT%H:%MZ), load $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-6s %12s %14s %10s\n' ranks "loop s" cell-steps/s ns/cell
for np in 1 2; do
  (cd "$work" && OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np "$np" lmp -in in.lattice -log "log.$np" >/dev/null)
  loop=$(grep "^Loop time of" "$work/log.$np" | tail -1 | awk '{print $4}')
  awk -v np="$np" -v t="$loop" -v c="$tris" -v s="$steps" \
    'BEGIN { printf "%-6d %12.4f %14.4g %10.2f\n", np, t, c * s / t, 1e9 * t / (c * s) }'
done
