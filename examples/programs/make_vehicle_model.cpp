// Writes examples/models/vehicle-12-state.yaml: the 12-state Lyapunov-transformed vehicle-like
// model of lyapunov_vehicle.hpp, and prints its exact exponents eig(A_lti).
//   make_vehicle_model OUT.yaml
#include <iostream>

#include "floquet/errors.hpp"
#include "floquet/linalg/eigen.hpp"
#include "floquet/model_file.hpp"
#include "lyapunov_vehicle.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_vehicle_model OUT.yaml\n";
    return 2;
  }
  floquet::Model model;
  model.name = "vehicle-12-state (Lyapunov-transformed LTI; exact exponents = eig(A_lti))";
  model.period = floquet::examples::vehicle_period;
  model.states = {"u", "v", "w", "p", "q", "r", "X", "Y", "Z", "phi", "theta", "psi"};
  model.A = floquet::examples::vehicle_periodic_matrix();
  try {
    floquet::save_model(model, argv[1]);
  } catch (const floquet::InputError& e) {
    std::cerr << "make_vehicle_model: " << e.what() << "\n";
    return 2;
  }
  std::cout.precision(17);
  std::cout << "exact exponents (eig of A_lti):\n"
            << floquet::linalg::eigenvalues(floquet::examples::vehicle_lti_matrix()) << "\n";
  return 0;
}
