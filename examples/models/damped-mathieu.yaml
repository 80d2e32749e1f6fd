# Damped Mathieu equation x'' + 0.1 x' + (2 - cos 2t) x = 0 (the model-format example).
# Liouville: the exponents sum to the mean trace, -0.1.
format: floquet-model/1
name: damped-mathieu
period: 3.141592653589793
states: [x, v]
inputs: [u]
outputs: [y]
A:
  constant: [[0, 1], [-2.0, -0.1]]
  harmonics:
    - order: 1
      cos: [[0, 0], [1.0, 0]]
      sin: [[0, 0], [0, 0]]
B: [[0], [1]]
C: [[1, 0]]
