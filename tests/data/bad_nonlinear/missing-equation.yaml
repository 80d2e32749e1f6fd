format: floquet-nonlinear/1
period: 3.141592653589793
states:
  - {name: theta, guess: 0.0}
  - {name: omega, guess: 0.0}
equations:
  theta: "omega"
