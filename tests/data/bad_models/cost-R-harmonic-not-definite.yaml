format: floquet-model/1
period: 3.141592653589793
A:
  constant: [[0, 1], [-1, 0]]
B: [[0], [1]]
cost:
  Q: [[1, 0], [0, 1]]
  R:
    constant: [[1]]
    harmonics:
      - order: 1
        cos: [[2]]
