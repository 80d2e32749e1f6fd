// Prints the dry mass (kg) of the default Aqua parameters, or of an `aqua-vehicle/1` file given as
// the argument: a use of floquet::vehicle from outside the source tree.
#include <cstdio>
#include <exception>

#include "aqua/params.hpp"

int main(int argc, char** argv) {
  try {
    const aqua::VehicleParameters parameters =
        argc > 1 ? aqua::load_parameters(argv[1]) : aqua::default_parameters();
    std::printf("%.15g\n", parameters.body.mass);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vehicle_mass: error: %s\n", e.what());
    return 2;
  }
}
