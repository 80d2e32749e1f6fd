// Writes a large sparse periodic model with exactly known exponents (tests/support/
// rotated_sparse_model.hpp: x = R(t) z, z' = A₀ z with a block-diagonal rotation R) as
// OUT_FOLDER/model.yaml with A0.mtx, C1.mtx, S1.mtx beside it, and its leading exact exponents
// as OUT_FOLDER/exact.json:
//   make_sparse_model N OUT_FOLDER [COUPLINGS [BULK_DEPTH]]
//     (N even; COUPLINGS off-diagonal 2×2 blocks per block row on average, default 2; the bulk's
//     real parts in [−BULK_DEPTH, −1] 1/s, default 8: 1e6 makes a stiff model)
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "rotated_sparse_model.hpp"

namespace {

constexpr const char* usage =
    "usage: make_sparse_model N OUT_FOLDER [COUPLINGS [BULK_DEPTH]]\n"
    "  writes OUT_FOLDER/model.yaml (A as Matrix Market files A0.mtx, C1.mtx, S1.mtx) and\n"
    "  OUT_FOLDER/exact.json (the 20 leading exact exponents); N even, 4 <= N <= 10000000;\n"
    "  COUPLINGS (default 2) off-diagonal blocks per block row; BULK_DEPTH (default 8, at\n"
    "  least 1.1): the bulk's real parts in [-BULK_DEPTH, -1] 1/s (1e6: a stiff model)\n"
    "  --help     print this and exit\n"
    "  --version  print the version and exit\n";

}  // namespace

int main(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "";
  if (argc == 2 && (first == "--help" || first == "-h")) return std::cout << usage, 0;
  if (argc == 2 && first == "--version") return std::cout << FLOQUET_VERSION "\n", 0;
  if (argc < 3 || argc > 5) return std::cerr << usage, 2;
  char* end = nullptr;
  const long n = std::strtol(argv[1], &end, 10);
  if (*end || n < 4 || n > 10000000 || n % 2)
    return std::cerr << "make_sparse_model: error: N: must be an even number in [4, 1e7], got '"
                     << argv[1] << "'\n",
           2;
  const long couplings = argc == 4 ? std::strtol(argv[3], &end, 10) : 2;
  if (argc >= 4 && (*end || couplings < 0 || couplings > 100))
    return std::cerr << "make_sparse_model: error: COUPLINGS: must be in [0, 100]\n", 2;
  const double bulk_depth = argc == 5 ? std::strtod(argv[4], &end) : 8.0;
  if (argc == 5 && (*end || !(bulk_depth >= 1.1 && bulk_depth <= 1e12)))
    return std::cerr << "make_sparse_model: error: BULK_DEPTH: must be a number in [1.1, 1e12]\n",
           2;
  const std::filesystem::path folder = argv[2];
  if (!std::filesystem::is_directory(folder))
    return std::cerr << "make_sparse_model: error: " << folder.string() << ": not a folder\n", 2;
  const auto model =
      floquet::testing::rotated_sparse_model(n, static_cast<int>(couplings), 6, bulk_depth);
  floquet::testing::save_rotated_sparse_model(model, folder);
  std::FILE* out = std::fopen((folder / "exact.json").c_str(), "w");
  std::fprintf(out, "{\"n\": %ld, \"nonzeros\": %ld, \"exponents\": [", n,
               static_cast<long>(model.A().nonzeros()));
  for (Eigen::Index i = 0; i < std::min<Eigen::Index>(20, model.exponents.size()); ++i)
    std::fprintf(out, "%s[%.17g, %.17g]", i ? ", " : "", model.exponents[i].real(),
                 model.exponents[i].imag());
  std::fprintf(out, "]}\n");
  std::fclose(out);
  return 0;
}
