# Sourced by scripts/run and scripts/test: set-up, then a configured and built Release tree.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
"$root/scripts/setup"
kokkos_root=${Kokkos_ROOT:-${KOKKOS_ROOT:-$root/.deps/kokkos}}
if [ ! -f "$root/build/build.ninja" ]; then
  mkdir -p "$root/.deps"  # the configure log's folder, also with a Kokkos of one's own (Kokkos_ROOT)
  cmake --preset release -S "$root" -DKokkos_ROOT="$kokkos_root" >"$root/.deps/configure.log" 2>&1 ||
    { cat "$root/.deps/configure.log"; exit 1; }
fi
cmake --build "$root/build" -j"$(nproc)" | grep -vE '^\[[0-9]+/[0-9]+\] ' || true
[ "${PIPESTATUS[0]}" = 0 ] || { echo "build failed" >&2; exit 1; }
