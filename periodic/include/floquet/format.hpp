// Numbers in messages and reports: one formatting rule for every layer, so that a warning reads
// the same wherever it comes from.
//
//   floquet::format_number(2.61e-11)        == "2.61e-11"   (3 significant digits, like %.3g)
//   floquet::format_number(0.5, 6)          == "0.5"
//   floquet::format_complex({-1.0, 2.0}, 6) == "-1+2i"
#pragma once

#include <complex>
#include <string>

namespace floquet {

// x with `significant` significant digits in the shortest of fixed and scientific notation (%g).
std::string format_number(double x, int significant = 3);

// "re", or "re+imi" / "re-imi", each part as format_number(part, significant).
std::string format_complex(std::complex<double> z, int significant = 6);

}  // namespace floquet
