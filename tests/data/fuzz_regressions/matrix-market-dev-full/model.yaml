# Mathieu equation x'' + (a - 2 q cos 2t) x = 0 at (a, q) = (1, 0.2): inside the first
# instability tongue (parametric resonance): one multiplier outside the unit circle.
format: floquet-model/1
name: mathieu-unstable
period: 3.141592653589793
states: [x, v]
A:
  constant: {matrix-market: /dev/full}
  harmonics:
    - order: 1
      cos: [[0, 0], [0.4, 0]]
