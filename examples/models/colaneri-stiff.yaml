# Stiff example (Colaneri): A(t) = [[0, 1], [-10 cos t, -24 - 10 sin t]], P = 2 pi.
# The periodic Lyapunov transformation [[12 + 5 sin t, 1/2], [1, 0]] reduces it to
# [[0, 0], [2, -24 - 10 sin t]]: exact exponents 0 and -24, multipliers 1 and e^{-48 pi} ~ 3e-66.
# Forming the monodromy matrix and calling eig loses the small multiplier (gives about -6.4).
format: floquet-model/1
name: colaneri-stiff
period: 6.283185307179586
states: [x1, x2]
A:
  constant: [[0, 1], [0, -24]]
  harmonics:
    - order: 1
      cos: [[0, 0], [-10, 0]]
      sin: [[0, 0], [0, -10]]
