// Writes the two synthetic 12-state example models of tests/support/synthetic_lyapunov_models.hpp
// (an LTI model through a periodic Lyapunov transformation, so that the exponents are known) and
// prints their exact exponents eig(A_lti):
//   make_synthetic_models OUT_FOLDER
//     (writes synthetic-12-state.yaml and synthetic-12-state-rotating.yaml; the shipped copies in
//     examples/models/ are its output)
#include <filesystem>
#include <iostream>
#include <string>

#include "floquet/errors.hpp"
#include "floquet/linalg/eigen.hpp"
#include "floquet/model_file.hpp"
#include "synthetic_lyapunov_models.hpp"

namespace {

constexpr const char* usage =
    "usage: make_synthetic_models OUT_FOLDER\n"
    "  writes synthetic-12-state.yaml and synthetic-12-state-rotating.yaml into OUT_FOLDER\n"
    "  (an existing folder) and prints their exact exponents eig(A_lti)\n"
    "  --help     print this and exit\n"
    "  --version  print the version and exit\n";

}  // namespace

int main(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "";
  // Options first: "--help" is never taken for a folder.
  if (argc == 2 && (first == "--help" || first == "-h")) {
    std::cout << usage;
    return 0;
  }
  if (argc == 2 && first == "--version") {
    std::cout << "make_synthetic_models " << FLOQUET_VERSION << "\n";
    return 0;
  }
  if (argc != 2 || first.rfind("-", 0) == 0) {
    std::cerr << "make_synthetic_models: error: "
              << (argc != 2 ? "give one OUT_FOLDER" : "unknown option " + first) << "\n"
              << usage;
    return 2;
  }
  const std::filesystem::path folder = argv[1];
  floquet::Model model;
  model.period = floquet::testing::synthetic_period;
  model.states = {"u", "v", "w", "p", "q", "r", "X", "Y", "Z", "phi", "theta", "psi"};
  try {
    model.name =
        "synthetic-12-state (shear Lyapunov transform of an LTI model; exponents = eig(A_lti))";
    model.A = floquet::testing::synthetic_periodic_matrix();
    model.B = floquet::testing::synthetic_input_matrix();
    model.inputs = {"X_force", "Y_force", "Z_force", "K_moment", "M_moment", "N_moment"};
    floquet::save_model(model, folder / "synthetic-12-state.yaml");
    model.B.reset();
    model.inputs.clear();
    model.name =
        "synthetic-12-state-rotating (rotating-frame Lyapunov transform; exponents = eig(A_lti))";
    model.A = floquet::testing::rotating_synthetic_periodic_matrix();
    floquet::save_model(model, folder / "synthetic-12-state-rotating.yaml");
  } catch (const floquet::InputError& e) {
    std::cerr << "make_synthetic_models: " << e.what() << "\n";
    return 2;
  }
  std::cout.precision(17);
  std::cout << "exact exponents (eig of A_lti):\n"
            << floquet::linalg::eigenvalues(floquet::testing::synthetic_lti_matrix()) << "\n";
  return 0;
}
