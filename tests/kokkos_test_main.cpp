// GoogleTest main that initialises Kokkos once for the whole test program. Listing the tests
// (CTest's discovery at build time) needs no Kokkos, whose start-up warnings would otherwise
// be read as test names.
#include <Kokkos_Core.hpp>
#include <gtest/gtest.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  Kokkos::ScopeGuard kokkos(argc, argv);
  return RUN_ALL_TESTS();
}
