#include "host/cli/openmp_env.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace gbdvib {

void apply_openmp_defaults(char** argv) {
  if (std::getenv("OMP_PROC_BIND")) return;  // the user's choice, or this function's, already taken
  const char* threads = std::getenv("OMP_NUM_THREADS");
  if (threads && std::strcmp(threads, "1") == 0) {
    setenv("OMP_PROC_BIND", "false", 1);
  } else {
    setenv("OMP_PROC_BIND", "spread", 1);
    setenv("OMP_PLACES", "threads", 0);
  }
  execv("/proc/self/exe", argv);  // returns only when it fails
}

}  // namespace gbdvib
