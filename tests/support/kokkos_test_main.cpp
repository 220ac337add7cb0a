// GoogleTest main that starts the kernels (Kokkos) once for the whole test program. Listing the tests
// (CTest's discovery at build time) needs no Kokkos, whose start-up warnings would otherwise
// be read as test names.
#include <gtest/gtest.h>

#include "kernels/engine.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  gbdvib::KernelScope kernels(argc, argv);
  return RUN_ALL_TESTS();
}
