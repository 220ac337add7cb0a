add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE gbdvib_core)
add_executable(bench_skips bench_skips.cpp)
target_link_libraries(bench_skips PRIVATE gbdvib_core)
