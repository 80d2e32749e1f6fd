#include "distributed_chart.hpp"

#include <cstdlib>
#include <exception>
#include <vector>

#include "floquet/errors.hpp"

#ifdef FLOQUET_WITH_MPI
#include <dlfcn.h>

#include "floquet/linalg/plugin_symbol.hpp"
#include "mpi_api.hpp"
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
std::vector<double> gather(const FloquetMpiApi& mpi, const std::vector<double>& mine, int rank,
                           int size) {
  const int count = static_cast<int>(mine.size());
  std::vector<int> counts(size), offsets(size);
  mpi.gather_counts(count, counts.data());
  std::vector<double> all;
  if (rank == 0) {
    int total = 0;
    for (int r = 0; r < size; ++r)
      offsets[r] = total, total += counts[r];
    all.resize(static_cast<std::size_t>(total));
  }
  mpi.gather_doubles(mine.data(), count, all.data(), counts.data(), offsets.data());
  return all;
}

// The plugin next to the program (FLOQUET_MPI_PLUGIN_FROM_BIN, e.g. ../lib/floquet/…), loaded
// RTLD_GLOBAL because Open MPI's own components expect libmpi's symbols to be global.
const FloquetMpiApi& load_mpi_plugin() {
  const linalg::PluginSymbol found = linalg::open_plugin_symbol(
      FLOQUET_MPI_PLUGIN_FROM_BIN, "floquet_mpi_api", RTLD_NOW | RTLD_GLOBAL);
  if (!found.opened)
    throw InputError(found.file, "mpirun", "cannot load the MPI plugin: " + found.error);
  if (found.address == nullptr) throw InputError(found.file, "mpirun", "not a floquet MPI plugin");
  using Entry = const FloquetMpiApi* (*)();
  return *reinterpret_cast<Entry>(found.address)();
}

}  // namespace

std::optional<Chart> distributed_chart(const ModelAtParameters& model_at,
                                       const std::vector<ChartAxis>& axes, ChartOptions options,
                                       bool& failed) {
  const FloquetMpiApi& mpi = load_mpi_plugin();
  int rank = 0, size = 1;
  mpi.start(&rank, &size);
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
  if (mpi.any(failure ? 1 : 0)) {
    mpi.finish();
    failed = true;
    if (failure) std::rethrow_exception(failure);
    return std::nullopt;
  }
  const std::vector<double> all = gather(mpi, pack(part), rank, size);
  mpi.finish();
  if (rank != 0) return std::nullopt;
  unpack(all, part);
  return merge_chart_parts({part});
}

#endif

}  // namespace floquet::cli
