#include "floquet/format.hpp"

#include <cmath>
#include <cstdio>

namespace floquet {

std::string format_number(double x, int significant) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, x);
  return buffer;
}

std::string format_complex(std::complex<double> z, int significant) {
  // Built with append(): GCC 12 reports a false -Wrestrict on chained operator+ here.
  std::string text = format_number(z.real(), significant);
  if (z.imag() != 0.0)
    text.append(z.imag() < 0.0 ? "-" : "+")
        .append(format_number(std::abs(z.imag()), significant))
        .append("i");
  return text;
}

}  // namespace floquet
