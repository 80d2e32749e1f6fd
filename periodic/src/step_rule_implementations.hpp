// Factories of the step rules that live in their own files (internal).
#pragma once

#include <memory>

#include "floquet/step_rules.hpp"

namespace floquet {

// Cai–Gu–Zhong precise integration; with richardson, the per-step extrapolation 2·H_{h/2}² − H_h.
std::unique_ptr<Stepper> make_pim_stepper(const PeriodicMatrix& A, bool richardson);

// Adaptive Runge–Kutta–Fehlberg 7(8) (Boost.Odeint) once per column of the identity.
std::unique_ptr<Stepper> make_npass_stepper(const PeriodicMatrix& A,
                                            const StepRuleOptions& options);

}  // namespace floquet
