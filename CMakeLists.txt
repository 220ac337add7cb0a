# gbdvib: grain-based discretized virtual internal bond (GB-DVIB) simulator of rock fracture.
cmake_minimum_required(VERSION 3.20)
project(gbdvib VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GBDVIB_TESTS "Build the tests" ON)
option(GBDVIB_BENCH "Build the benchmarks" ON)
# The program is built where it runs (scripts/setup): tune for this processor. The cell kernel
# is arithmetic-bound; FMA and AVX2 give it about a quarter more throughput on the dev machines.
option(GBDVIB_NATIVE "Compile for the building machine's processor (-march=native)" ON)

option(GBDVIB_KERNELS_ONLY "Build only the kernels library and the kernel tests (no host dependencies)" OFF)

find_package(Kokkos 3.4 REQUIRED)
kokkos_check(DEVICES OpenMP RETURN_VALUE gbdvib_kokkos_has_openmp)
kokkos_check(DEVICES Cuda RETURN_VALUE gbdvib_kokkos_has_cuda)
# A Serial-only Kokkos (Debian's own) would build a silently slow program: refuse it.
if(NOT gbdvib_kokkos_has_openmp AND NOT GBDVIB_KERNELS_ONLY)
  message(FATAL_ERROR "The Kokkos found at ${Kokkos_DIR} has no OpenMP backend. "
    "Run scripts/setup to build Kokkos with Serial + OpenMP, or point Kokkos_ROOT at one.")
endif()

# No contraction of a*b+c into FMAs: each template instance of a kernel would otherwise round
# differently, and a run with a skip on must give the same bits as with it off. The same for
# device code (--fmad=false), so that a kernel rounds alike on every backend; the FMAs the
# laws want are written out (km::fma) and fused on every backend alike.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(GBDVIB_NATIVE)
  add_compile_options(-march=native)
endif()

# The kernels: the only target compiled against Kokkos (under a CUDA Kokkos, the only one that
# goes through nvcc: Kokkos' launcher sends the compile lines that carry Kokkos' flags to it).
# Its interface, kernels/engine.hpp and common/, is plain C++.
# gbdvib_kernel_target(<target>): the kernels' sources, include path, Kokkos and flags on a
# library target (gbdvib_kernels, and the test-only build of tests/CMakeLists.txt).
set(gbdvib_kernel_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/solver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/kernel_scope.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/step_tiles.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/nonlocal_plan.cpp
)
function(gbdvib_kernel_target target)
  target_sources(${target} PRIVATE ${gbdvib_kernel_sources})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_link_libraries(${target} PRIVATE Kokkos::kokkos)
  if(gbdvib_kokkos_has_cuda)
    target_compile_options(${target} PRIVATE --fmad=false)
  else()
    # sqrt without errno: the same correctly rounded instruction, and the call GCC would keep
    # beside it for errno no longer stops the cells' SIMD loop (kernels/cell_pack.hpp)
    target_compile_options(${target} PRIVATE -fno-math-errno)
  endif()
endfunction()
add_library(gbdvib_kernels)
gbdvib_kernel_target(gbdvib_kernels)

if(GBDVIB_KERNELS_ONLY)
  if(GBDVIB_TESTS)
    enable_testing()
    add_subdirectory(tests/kernels)
  endif()
  return()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CGAL REQUIRED)
# NLopt's derivative-free optimisers for gbdvib calibrate. Debian's libnlopt-cxx-dev gives the C++
# header nlopt.hpp (a wrapper over the C API) and pulls libnlopt-dev, whose cmake/nlopt/NLoptConfig.cmake
# gives the target NLopt::nlopt.
find_package(NLopt 2.7 REQUIRED)
find_path(NLOPT_HPP_DIR nlopt.hpp HINTS ${NLOPT_INCLUDE_DIRS})
if(NOT NLOPT_HPP_DIR)
  message(FATAL_ERROR "nlopt.hpp not found: install libnlopt-cxx-dev (scripts/setup does)")
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)

# No contraction of a*b+c into FMAs: each template instance of a kernel would otherwise round
# differently, and a run with a skip on must give the same bits as with it off.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(GBDVIB_NATIVE)
  add_compile_options(-march=native)
endif()
# The fuzz tree (scripts/fuzz): every object instrumented for libFuzzer's coverage and checked by
# AddressSanitizer (leaks too) and UndefinedBehaviorSanitizer; only tests/fuzz's targets are built.
option(GBDVIB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; a build tree of its own)" OFF)
if(GBDVIB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GBDVIB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
      "-DCMAKE_C_COMPILER=clang, as scripts/fuzz does")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# The version and source commit of the build (host/version.hpp). Written at configure time so the
# file exists, then checked on every build: a commit or an edit since the configure changes it.
set(gbdvib_version_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
set(gbdvib_version_cmd ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
  -DOUT=${gbdvib_version_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/source_commit.cmake)
execute_process(COMMAND ${gbdvib_version_cmd})
add_custom_target(gbdvib_source_commit COMMAND ${gbdvib_version_cmd} BYPRODUCTS ${gbdvib_version_cpp} VERBATIM)
add_library(gbdvib_version STATIC ${gbdvib_version_cpp})
target_include_directories(gbdvib_version PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(gbdvib_version gbdvib_source_commit)

# The host: everything that runs once or rarely, one static library per layer (host/CMakeLists.txt),
# each linking only the layers below it. It reaches the kernels through kernels/engine.hpp only
# and is compiled by the host compiler. Every host object is compiled with the same flags (those
# of the external libraries below, CGAL's -frounding-math among them): gbdvib_host_externals.
add_library(gbdvib_host_externals INTERFACE)
target_include_directories(gbdvib_host_externals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${GMSH_INCLUDE_DIR}
  ${HDF5_INCLUDE_DIRS})
target_link_libraries(gbdvib_host_externals INTERFACE gbdvib_kernels Eigen3::Eigen tomlplusplus::tomlplusplus CGAL::CGAL
  PkgConfig::CAIRO NLopt::nlopt ${GMSH_LIBRARY} ${HDF5_C_LIBRARIES} gbdvib_version)
target_compile_definitions(gbdvib_host_externals INTERFACE GBDVIB_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_subdirectory(host)

# All of the host, for the tests and the benchmarks.
add_library(gbdvib_core INTERFACE)
target_link_libraries(gbdvib_core INTERFACE gbdvib_cli)

add_executable(gbdvib host/cli/main.cpp)
target_link_libraries(gbdvib PRIVATE gbdvib_cli CLI11::CLI11)

if(GBDVIB_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/kernels)
endif()
if(GBDVIB_BENCH)
  add_subdirectory(bench)
endif()
