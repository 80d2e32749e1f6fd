# Vertically driven pendulum theta'' + (g/l - (a W^2/l) cos W t) sin theta = 0 with g/l = 1,
# a W^2/l = 0.4, W = 2 rad/s. Linearized at theta = 0 it is the Mathieu equation
# x'' + (1 - 0.4 cos 2t) x = 0 of examples/models/mathieu-unstable.yaml.
format: floquet-nonlinear/1
name: vertically-driven-pendulum
period: 3.141592653589793
parameters: {g_over_l: 1.0, drive: 0.4, W: 2.0}
states:
  - {name: theta, guess: 0.0}
  - {name: omega, guess: 0.0}
inputs:
  - {name: u, nominal: "0"}
equations:
  theta: "omega"
  omega: "-(g_over_l - drive*cos(W*t))*sin(theta) + u"
