# Forced, damped Duffing oscillator x'' + 0.2 x' + x + 0.5 x^3 = 0.8 cos(1.2 t): a stable
# periodic orbit of non-trivial shape (all harmonics present in its linearization).
format: floquet-nonlinear/1
name: forced-duffing
omega: 1.2
parameters: {damping: 0.2, stiffness: 1.0, cubic: 0.5, force: 0.8}
states:
  - {name: x, guess: 0.0}
  - {name: v, guess: 0.0}
equations:
  x: "v"
  v: "-damping*v - stiffness*x - cubic*x^3 + force*cos(1.2*t)"
