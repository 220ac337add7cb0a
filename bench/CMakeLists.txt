add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE gbdvib_core Kokkos::kokkos)
add_executable(bench_skips bench_skips.cpp)
target_link_libraries(bench_skips PRIVATE gbdvib_core Kokkos::kokkos)
# The benchmarks time the kernels (Kokkos::fence) and bench_kernels runs its own: they are
# compiled against Kokkos too. Run time against error, stability, kernel throughput against the bandwidth bound.
foreach(b bench_accuracy bench_ensemble bench_stability bench_kernels)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE gbdvib_core Kokkos::kokkos)
endforeach()
# The cost of the peak taken at every step on the device.
add_executable(bench_peak bench_peak.cpp)
target_link_libraries(bench_peak PRIVATE gbdvib_core Kokkos::kokkos)
