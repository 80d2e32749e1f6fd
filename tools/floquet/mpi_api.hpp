// The MPI calls of the distributed chart, behind a plain C table so that the `floquet` program
// does not link Open MPI: the table lives in the plugin floquet_mpi.so (mpi_plugin.cpp, the one
// object that links libmpi), which distributed_chart.cpp loads with dlopen only when the program
// was started by mpirun. Every other run of `floquet` is spared loading and relocating libmpi and
// its seven dependencies (about 4 ms of CPU time per start, docs/packaging.md).
#pragma once

extern "C" {

struct FloquetMpiApi {
  // MPI_Init unless already initialized, then this process's rank and the world size.
  void (*start)(int* rank, int* size);
  // MPI_Allreduce(MPI_MAX) of one int: nonzero when any rank passed nonzero.
  int (*any)(int mine);
  // Rank 0 gets every rank's count (counts has `size` entries there) …
  void (*gather_counts)(int count, int* counts);
  // … and then their doubles, placed at offsets[r] (both used on rank 0 only).
  void (*gather_doubles)(const double* mine, int count, double* all, const int* counts,
                         const int* offsets);
  void (*finish)();  // MPI_Finalize
};

// The plugin's one exported symbol.
const FloquetMpiApi* floquet_mpi_api();
}
