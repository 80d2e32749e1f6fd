// A stability chart split across the processes of an MPI job (`mpirun -np K floquet chart …`):
// rank r computes the segments s with s % K == r, rank 0 gathers them and alone writes output.
// The result is identical to the threaded run (each segment is computed the same way wherever it
// runs).
#pragma once

#include <optional>

#include "floquet/chart.hpp"

namespace floquet::cli {

// True when the process was started by an MPI launcher (OpenMPI's OMPI_COMM_WORLD_SIZE or a PMI
// environment), so that the chart must be distributed.
bool launched_by_mpi();

// The chart over all ranks: rank 0 gets the whole chart, the other ranks std::nullopt. A failure
// on any rank ends every rank: the failing rank rethrows its exception, the others return
// std::nullopt after setting `failed`. Throws InputError when this program was built without MPI.
std::optional<Chart> distributed_chart(const ModelAtParameters& model_at,
                                       const std::vector<ChartAxis>& axes, ChartOptions options,
                                       bool& failed);

}  // namespace floquet::cli
