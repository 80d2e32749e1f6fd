# Forced van der Pol oscillator x'' - mu (1 - x^2) x' + x = 2 cos(1.2 t), mu = 0.5: the forcing
# entrains the oscillator on a periodic orbit of period 2 pi / 1.2 whose linearization is rich in
# harmonics (24 phases and 4 harmonics fit A(t) with a residual of about 0.2; `floquet linearize`
# doubles both until the residual meets --fit-tol).
format: floquet-nonlinear/1
name: forced-van-der-pol
omega: 1.2
parameters: {mu: 0.5, force: 2.0}
states:
  - {name: x, guess: 0.0}
  - {name: v, guess: 0.0}
equations:
  x: "v"
  v: "mu*(1 - x^2)*v - x + force*cos(1.2*t)"
