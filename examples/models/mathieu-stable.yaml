# Mathieu equation x'' + (a - 2 q cos 2t) x = 0 at (a, q) = (2.5, 0.5): inside a stability
# region, so the (undamped, Hamiltonian) system is marginally stable: both multipliers lie on the
# unit circle, exponents purely imaginary.
format: floquet-model/1
name: mathieu-stable
period: 3.141592653589793
states: [x, v]
A:
  constant: [[0, 1], [-2.5, 0]]
  harmonics:
    - order: 1            # cos(2t): omega = 2 rad/s
      cos: [[0, 0], [1.0, 0]]
