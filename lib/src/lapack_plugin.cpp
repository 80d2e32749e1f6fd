// The plugin floquet_lapack.so: LAPACKE, SLICOT and OpenBLAS behind one exported table, opened by
// the command-line programs on first use (lapack_on_demand.cpp).
#include "lapack_api.hpp"

extern "C" __attribute__((visibility("default"))) const floquet::linalg::detail::LapackApi*
floquet_lapack_api_v1() {
  // OpenBLAS's thread count is the process's (OPENBLAS_NUM_THREADS, read when this plugin is
  // loaded; the programs set it to 1, tools/common/run_commands.cpp).
  static const floquet::linalg::detail::LapackApi routines =
      floquet::linalg::detail::linked_lapack_routines();
  return &routines;
}
