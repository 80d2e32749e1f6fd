// The one definition of π for the whole project (every layer uses floquet::pi).
#pragma once

#include <numbers>

namespace floquet {

inline constexpr double pi = std::numbers::pi;

}  // namespace floquet
