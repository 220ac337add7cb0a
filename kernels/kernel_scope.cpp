// KernelScope and kernel_concurrency (kernels/engine.hpp): Kokkos' start and end behind the
// engine's plain interface, so that no host file includes a Kokkos header.
#include <Kokkos_Core.hpp>

#include "engine.hpp"

namespace gbdvib {

KernelScope::KernelScope() {
  if (Kokkos::is_initialized()) return;
  Kokkos::initialize();
  owner_ = true;
}

KernelScope::KernelScope(int& argc, char* argv[]) {
  if (Kokkos::is_initialized()) return;
  Kokkos::initialize(argc, argv);
  owner_ = true;
}

KernelScope::~KernelScope() {
  if (owner_ && Kokkos::is_initialized()) Kokkos::finalize();
}

int kernel_concurrency() { return Kokkos::DefaultExecutionSpace().concurrency(); }

}  // namespace gbdvib
