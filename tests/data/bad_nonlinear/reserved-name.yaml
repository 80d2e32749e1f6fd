format: floquet-nonlinear/1
period: 1
states:
  - {name: t, guess: 0.0}
equations:
  t: "0"
