# Fuzzer seed: a sampled A(t) and a symmetric Matrix Market cost Q.
format: floquet-model/1
period: 2.0
states: [a, b]
inputs: [u]
A:
  interpolation: piecewise-constant
  samples:
    - [[-1, 0.5], [0.5, -2]]
    - [[-1.5, 0.2], [0.1, -1]]
B: [[1], [0]]
cost:
  Q: {matrix-market: Q.mtx}
  R: [[2]]
