find_package(GTest REQUIRED)
include(GoogleTest)

# One main for all test programs: Kokkos is initialised once per process. CTest runs two test
# processes at once on the 2-core machines, so each gets one OpenMP thread: two 2-thread
# processes on 2 cores would stall each other at every kernel's barrier.
add_library(gbdvib_test_main STATIC kokkos_test_main.cpp)
target_link_libraries(gbdvib_test_main PUBLIC gbdvib_core GTest::gtest)

function(gbdvib_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE gbdvib_test_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "OMP_PROC_BIND=spread;OMP_PLACES=threads;OMP_NUM_THREADS=1")
endfunction()

gbdvib_test(test_case_file)
gbdvib_test(test_case_grains)
gbdvib_test(test_mesh)
gbdvib_test(test_forces)
gbdvib_test(test_rupture)
gbdvib_test(test_dynamics)
gbdvib_test(test_lab_tests)
gbdvib_test(test_contact)
gbdvib_test(test_grains)
gbdvib_test(test_grain_model)
gbdvib_test(test_granite)
gbdvib_test(test_grains_output)
gbdvib_test(test_state_file)

# The command line end to end: exit codes and messages (tests/cli_tests.sh).
add_test(NAME cli.end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.sh $<TARGET_FILE:gbdvib>
  ${CMAKE_SOURCE_DIR})
