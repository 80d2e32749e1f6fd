// Small maneuvers for the controller tests (the named ones are in aqua/maneuvers.hpp).
#pragma once

#include "aqua/maneuvers.hpp"
#include "aqua/vehicle_state.hpp"

namespace aqua::testing {

// A surge step for the closed loop: u from `from` to `to` at t = 0, x_d = to·t, the rest zero.
inline Maneuver surge_step(double from, double to, double duration) {
  Maneuver m;
  m.name = "test-surge-step";
  m.duration = duration;
  m.initial.nu[0] = from;
  m.reference = [to](double t) {
    Reference r;
    r.velocity[0] = to;
    r.position[0] = to * t;
    return r;
  };
  m.tracked = state_index::u;
  m.step_from = from;
  m.step_to = to;
  return m;
}

}  // namespace aqua::testing
