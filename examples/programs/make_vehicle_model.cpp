// Writes the two 12-state example models of lyapunov_vehicle.hpp and prints their exact
// exponents eig(A_lti):
//   make_vehicle_model OUT_FOLDER   (writes vehicle-12-state.yaml, vehicle-12-state-rotating.yaml)
#include <filesystem>
#include <iostream>

#include "floquet/errors.hpp"
#include "floquet/linalg/eigen.hpp"
#include "floquet/model_file.hpp"
#include "lyapunov_vehicle.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_vehicle_model OUT_FOLDER\n";
    return 2;
  }
  const std::filesystem::path folder = argv[1];
  floquet::Model model;
  model.period = floquet::examples::vehicle_period;
  model.states = {"u", "v", "w", "p", "q", "r", "X", "Y", "Z", "phi", "theta", "psi"};
  try {
    model.name =
        "vehicle-12-state (shear Lyapunov transform of an LTI model; exponents = eig(A_lti))";
    model.A = floquet::examples::vehicle_periodic_matrix();
    model.B = floquet::examples::vehicle_input_matrix();
    model.inputs = {"X_force", "Y_force", "Z_force", "K_moment", "M_moment", "N_moment"};
    floquet::save_model(model, folder / "vehicle-12-state.yaml");
    model.B.reset();
    model.inputs.clear();
    model.name =
        "vehicle-12-state-rotating (rotating-frame Lyapunov transform; exponents = eig(A_lti))";
    model.A = floquet::examples::rotating_vehicle_periodic_matrix();
    floquet::save_model(model, folder / "vehicle-12-state-rotating.yaml");
  } catch (const floquet::InputError& e) {
    std::cerr << "make_vehicle_model: " << e.what() << "\n";
    return 2;
  }
  std::cout.precision(17);
  std::cout << "exact exponents (eig of A_lti):\n"
            << floquet::linalg::eigenvalues(floquet::examples::vehicle_lti_matrix()) << "\n";
  return 0;
}
