// OpenMP's thread binding when the user has not chosen one. Kokkos warns on every run without
// OMP_PROC_BIND; libgomp reads its environment when the program is loaded, before main, so the
// defaults are set and the program starts itself again (the same process: execv) to take them.
#pragma once

namespace gbdvib {

// When OMP_PROC_BIND is unset: OMP_PROC_BIND=spread and OMP_PLACES=threads (unless set), what
// Kokkos advises and scripts/env.sh sets; but OMP_PROC_BIND=false with OMP_NUM_THREADS=1, where
// binding would put every one-thread process (a calibration's runs, a job array) on the first
// core. Then execv of /proc/self/exe with argv; on failure the run goes on unbound. A user's
// own OMP_PROC_BIND is left as it is.
void apply_openmp_defaults(char** argv);

}  // namespace gbdvib
