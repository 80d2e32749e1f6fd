// Prints the Poincaré exponents of a model file, one per line as "real imaginary" (1/s), then the
// one-line report of the computation. Exit 2 on bad input, 1 on a numerical failure, as the
// floquet program does.
#include <cstdio>
#include <exception>

#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"
#include "floquet/model_file.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: model_exponents MODEL.yaml\n");
    return 2;
  }
  try {
    const floquet::Model model = floquet::load_model(argv[1]);
    const floquet::ExponentResult result = floquet::poincare_exponents(model.A);
    for (const std::complex<double>& exponent : result.exponents)
      std::printf("%.15g %.15g\n", exponent.real(), exponent.imag());
    std::printf("%s\n", result.brief_report().c_str());
    return result.converged() ? 0 : 1;
  } catch (const floquet::InputError& e) {
    std::fprintf(stderr, "model_exponents: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "model_exponents: numerical failure: %s\n", e.what());
    return 1;
  }
}
