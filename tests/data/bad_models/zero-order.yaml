format: floquet-model/1
period: 3.141592653589793
A:
  constant: [[0, 1], [-1, 0]]
  harmonics:
    - order: 0
      cos: [[0, 0], [1, 0]]
