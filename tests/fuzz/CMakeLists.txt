# The fuzz targets (tests/fuzz/fuzz_*.cpp). With GBDVIB_FUZZ (clang, a tree of its own:
# scripts/fuzz) each is a libFuzzer program; in the normal build each is a replay program that
# the test suite runs on the inputs kept in tests/fuzz/<target>/ (what the fuzzer found, fixed).
foreach(target case_file study msh)
  if(GBDVIB_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE gbdvib_core)
  else()
    add_executable(fuzz_${target}_replay fuzz_${target}.cpp replay_main.cpp)
    target_link_libraries(fuzz_${target}_replay PRIVATE gbdvib_core)
    add_test(NAME fuzz.${target}.regressions COMMAND fuzz_${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/${target})
    # The fuzzer's -timeout: an input slower than this is a hang (a huge study plan was one).
    set_tests_properties(fuzz.${target}.regressions PROPERTIES TIMEOUT 30 ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false")
  endif()
endforeach()
