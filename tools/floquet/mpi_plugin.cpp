// The plugin floquet_mpi.so: the FloquetMpiApi table over Open MPI's C API (see mpi_api.hpp).
// The C API only (OpenMPI and MPICH otherwise pull in their deprecated C++ bindings).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include "mpi_api.hpp"

namespace {

void start(int* rank, int* size) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
}

int any(int mine) {
  int result = 0;
  MPI_Allreduce(&mine, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return result;
}

void gather_counts(int count, int* counts) {
  MPI_Gather(&count, 1, MPI_INT, counts, 1, MPI_INT, 0, MPI_COMM_WORLD);
}

void gather_doubles(const double* mine, int count, double* all, const int* counts,
                    const int* offsets) {
  MPI_Gatherv(mine, count, MPI_DOUBLE, all, counts, offsets, MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

void finish() {
  MPI_Finalize();
}

constexpr FloquetMpiApi api{start, any, gather_counts, gather_doubles, finish};

}  // namespace

extern "C" __attribute__((visibility("default"))) const FloquetMpiApi* floquet_mpi_api() {
  return &api;
}
