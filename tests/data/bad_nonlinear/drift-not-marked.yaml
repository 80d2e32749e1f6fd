format: floquet-nonlinear/1
period: 1
states:
  - {name: x, guess: 0.0}
  - {name: X, guess: 0.0}
equations:
  x: "-x + cos(2*pi*t)"
  X: "1 + x"
