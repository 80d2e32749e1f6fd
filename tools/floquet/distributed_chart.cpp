#include "distributed_chart.hpp"

#include <cstdlib>
#include <exception>
#include <vector>

#include "floquet/errors.hpp"

#ifdef FLOQUET_WITH_MPI
// The C API only (OpenMPI and MPICH otherwise pull in their deprecated C++ bindings).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace floquet::cli {

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr;
}

#ifndef FLOQUET_WITH_MPI

std::optional<Chart> distributed_chart(const ModelAtParameters&, const std::vector<ChartAxis>&,
                                       ChartOptions, bool&) {
  throw InputError("", "mpirun",
                   "this floquet was built without MPI (install libopenmpi-dev and rebuild)");
}

#else

namespace {

constexpr int fields = 7;  // index, max_real_exponent, spectral_radius, stability, steps,
                           // error_estimate, status

std::vector<double> pack(const Chart& part) {
  std::vector<double> data;
  for (std::size_t i = 0; i < part.points.size(); ++i) {
    const ChartPoint& p = part.points[i];
    if (!p.computed) continue;
    data.insert(data.end(), {static_cast<double>(i), p.max_real_exponent, p.spectral_radius,
                             static_cast<double>(p.stability), static_cast<double>(p.steps),
                             p.error_estimate, static_cast<double>(p.status)});
  }
  return data;
}

void unpack(const std::vector<double>& data, Chart& part) {
  for (std::size_t k = 0; k + fields <= data.size(); k += fields) {
    ChartPoint& p = part.points[static_cast<std::size_t>(data[k])];
    p.computed = true;
    p.max_real_exponent = data[k + 1];
    p.spectral_radius = data[k + 2];
    p.stability = static_cast<Stability>(static_cast<int>(data[k + 3]));
    p.steps = static_cast<int>(data[k + 4]);
    p.error_estimate = data[k + 5];
    p.status = static_cast<Status>(static_cast<int>(data[k + 6]));
  }
}

// Rank 0 receives every rank's packed points.
std::vector<double> gather(const std::vector<double>& mine, int rank, int size) {
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(size), offsets(size);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<double> all;
  if (rank == 0) {
    int total = 0;
    for (int r = 0; r < size; ++r)
      offsets[r] = total, total += counts[r];
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
              0, MPI_COMM_WORLD);
  return all;
}

}  // namespace

std::optional<Chart> distributed_chart(const ModelAtParameters& model_at,
                                       const std::vector<ChartAxis>& axes, ChartOptions options,
                                       bool& failed) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  options.part = rank;
  options.part_count = size;
  if (rank != 0) options.progress = nullptr;
  Chart part;
  std::exception_ptr failure;
  try {
    part = compute_chart(model_at, axes, options);
  } catch (...) {
    failure = std::current_exception();
  }
  int mine = failure ? 1 : 0, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (any) {
    MPI_Finalize();
    failed = true;
    if (failure) std::rethrow_exception(failure);
    return std::nullopt;
  }
  const std::vector<double> all = gather(pack(part), rank, size);
  MPI_Finalize();
  if (rank != 0) return std::nullopt;
  unpack(all, part);
  return merge_chart_parts({part});
}

#endif

}  // namespace floquet::cli
