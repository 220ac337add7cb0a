find_package(GTest REQUIRED)
include(GoogleTest)

# One main for all test programs: Kokkos is initialised once per process. CTest runs two test
# processes at once on the 2-core machines, so each gets one OpenMP thread: two 2-thread
# processes on 2 cores would stall each other at every kernel's barrier.
add_library(gbdvib_test_main STATIC support/kokkos_test_main.cpp)
target_link_libraries(gbdvib_test_main PUBLIC gbdvib_core GTest::gtest)

# gbdvib_test(<folder>/<name>): the program <name> (build/tests/<name>) from <folder>/<name>.cpp.
# The folders are host/'s layers (docs/architecture.md, "Layers"): a test is in the folder of the
# layer whose code it mainly tests; the helpers the programs share are in support/.
function(gbdvib_test path)
  get_filename_component(name ${path} NAME)
  add_executable(${name} ${path}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE gbdvib_test_main)
  # One thread per test process, not bound: with OMP_PROC_BIND=spread a one-thread process is
  # bound to the first place, and ctest -j2's processes all shared core 0 (measured:
  # Cpus_allowed_list 0). One variable a property: gtest_discover_tests splits every list in
  # PROPERTIES, so ENVIRONMENT "A=1;B=2" set only A (measured: /proc/<pid>/environ of a running
  # test had no OMP_NUM_THREADS, and the tests ran two threads each).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" ENVIRONMENT_MODIFICATION "OMP_PROC_BIND=set:false")
endfunction()

# The GoogleTest programs, layer by layer from the bottom up.
gbdvib_test(mesh/test_mesh)
gbdvib_test(grains/test_grains)
gbdvib_test(case/test_case_file)
gbdvib_test(case/test_case_grains)
gbdvib_test(case/test_case_warnings)
gbdvib_test(case/test_shipped_files)
# The model and its physics through the engine (forces, elasticity, rupture, time integration,
# crack faces, cell energies); the laws and the cell kernel alone are in kernels/.
gbdvib_test(model/test_grain_model)
gbdvib_test(model/test_forces)
gbdvib_test(model/test_elasticity)
gbdvib_test(model/test_rupture)
gbdvib_test(model/test_dynamics)
gbdvib_test(model/test_contact)
gbdvib_test(model/test_cell_energy)
gbdvib_test(model/test_nonlocal)
gbdvib_test(analysis/test_fragments)
gbdvib_test(analysis/test_fragment_energy)
gbdvib_test(analysis/test_failure_band)
gbdvib_test(analysis/test_hoek_brown)
gbdvib_test(analysis/test_modulus)
gbdvib_test(io/test_state_file)
gbdvib_test(io/test_grains_output)
# Snapshots and pictures, what a user opens after a run: the HDF5 file and its XDMF, the failure
# picture, and `gbdvib pictures`, the last two checks on a fixture file written by
# make_snapshot_fixture (no run needed; below).
gbdvib_test(io/test_snapshots)
gbdvib_test(pictures/test_failure_picture)
gbdvib_test(pictures/test_picture_modes)
gbdvib_test(pictures/test_grains_picture)
gbdvib_test(run/test_energy_guard)
gbdvib_test(run/test_lab_tests)
gbdvib_test(run/test_granite)
gbdvib_test(run/test_run_figures)
gbdvib_test(run/test_protocols)
gbdvib_test(run/test_restart)
gbdvib_test(run/test_run_end)
gbdvib_test(run/test_run_folder)
# The skips only save work: every skip on equals every skip off, bitwise. The defaults are chosen
# for speed: their UCS error stays within what docs/performance.md claims.
gbdvib_test(run/test_skips_bitwise)
gbdvib_test(run/test_defaults_accuracy)
# The cell arrays' layout is only a layout: test_cell_layout runs the kernels with LayoutLeft (CUDA's
# order) on this host backend against gbdvib's natural LayoutRight. A second build of the kernels
# with GBDVIB_CELL_LAYOUT_LEFT (kernels/device_state.hpp) rather than a layout parameter of the
# engine: no test-only instance of every kernel in the program. Its objects come before every
# library on the test's link line and define every symbol of the kernels, so the linker takes no
# member of the static gbdvib_kernels that gbdvib_core brings (an archive gives only what is still
# undefined; the test checks kernel_cell_order() of what it runs).
add_library(gbdvib_kernels_layout_left OBJECT)
gbdvib_kernel_target(gbdvib_kernels_layout_left)
target_compile_definitions(gbdvib_kernels_layout_left PRIVATE GBDVIB_CELL_LAYOUT_LEFT)
gbdvib_test(run/test_cell_layout $<TARGET_OBJECTS:gbdvib_kernels_layout_left>)
target_compile_definitions(test_cell_layout PRIVATE GBDVIB_EXE="$<TARGET_FILE:gbdvib>")
add_dependencies(test_cell_layout gbdvib)
gbdvib_test(study/test_study)
gbdvib_test(study/test_study_own_ucs)
# gbdvib calibrate: its runs are child processes of the gbdvib binary.
gbdvib_test(calibrate/test_linear_step)
gbdvib_test(calibrate/test_calibrate)
target_compile_definitions(test_calibrate PRIVATE GBDVIB_EXE="$<TARGET_FILE:gbdvib>")
add_dependencies(test_calibrate gbdvib)

# summary.json: a tiny uniaxial run and a tiny SFUT write every key docs/architecture.md lists, and
# only those (tests/check_summary_keys.py).
add_test(NAME summary.keys COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_summary_keys.py
  $<TARGET_FILE:gbdvib> ${CMAKE_SOURCE_DIR})

# The host's layers: every #include of host/ points to its own layer or one below it, and every
# test program is in the folder of a layer (tests/check_layers.py, on the table
# host/CMakeLists.txt writes).
add_test(NAME build.layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
  ${CMAKE_BINARY_DIR}/host_layers.txt ${CMAKE_SOURCE_DIR})

# The command line end to end: exit codes and messages (tests/cli_tests.sh).
add_test(NAME cli.end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.sh $<TARGET_FILE:gbdvib>
  ${CMAKE_SOURCE_DIR})
# The source commit a build records (cmake/source_commit.cmake), on made-up git trees.
add_test(NAME build.source_commit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/source_commit_test.sh
  ${CMAKE_SOURCE_DIR}/cmake/source_commit.cmake)
# Interruption and restart end to end (tests/cli_signals.sh).
add_test(NAME cli.signals COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_signals.sh $<TARGET_FILE:gbdvib>
  ${CMAKE_SOURCE_DIR})
# The snapshot fixture (tests/support/snapshot_fixture.hpp) as a file, for the XDMF check,
# `gbdvib pictures` (tests/test_pictures.sh) and ParaView.
add_executable(make_snapshot_fixture support/make_snapshot_fixture.cpp)
target_link_libraries(make_snapshot_fixture PRIVATE gbdvib_core)
set(gbdvib_snapshot_fixture ${CMAKE_CURRENT_BINARY_DIR}/snapshot_fixture)
add_test(NAME snapshots.fixture COMMAND make_snapshot_fixture ${gbdvib_snapshot_fixture})
set_tests_properties(snapshots.fixture PROPERTIES FIXTURES_SETUP snapshot_file)
add_test(NAME snapshots.check_xdmf COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf.py
  ${gbdvib_snapshot_fixture}/snapshots.xdmf)
set_tests_properties(snapshots.check_xdmf PROPERTIES FIXTURES_REQUIRED snapshot_file)
add_test(NAME cli.pictures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_pictures.sh $<TARGET_FILE:gbdvib>
  $<TARGET_FILE:make_snapshot_fixture>)
# The plot scripts (scripts/plot_curves.py, plot_study.py) on made-up tables.
add_test(NAME scripts.plots COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plots.py ${CMAKE_SOURCE_DIR})
# The trend verdict of scripts/paper_comparison.py (difference of means against its standard error).
add_test(NAME scripts.paper_comparison COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_paper_comparison.py
  ${CMAKE_SOURCE_DIR})
# ParaView (pvpython on its own Xvfb) on the snapshot fixture: its readers and filters, and
# scripts/paraview_open.py's pictures; skipped (exit 77) where ParaView or Xvfb is missing.
add_test(NAME scripts.paraview COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_paraview.sh ${gbdvib_snapshot_fixture}
  ${CMAKE_SOURCE_DIR})
set_tests_properties(scripts.paraview PROPERTIES FIXTURES_REQUIRED snapshot_file SKIP_RETURN_CODE 77)
# The fuzz targets: libFuzzer programs in the fuzz tree, replays of their kept inputs here.
add_subdirectory(fuzz)
