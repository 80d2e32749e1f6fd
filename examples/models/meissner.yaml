# Meissner equation x'' + (a + b s(t)) x = 0 with the square wave s = +1 on [0, P/2),
# -1 on [P/2, P); (a, b) = (1, 0.5), P = pi. Piecewise-constant samples: A is exact and the
# monodromy is the closed-form product of two 2x2 oscillator blocks.
format: floquet-model/1
name: meissner
period: 3.141592653589793
states: [x, v]
A:
  samples:
    - [[0, 1], [-1.5, 0]]
    - [[0, 1], [-0.5, 0]]
  interpolation: piecewise-constant
