format: floquet-model/1
period: 3.141592653589793
A:
  constant: [[0, 1], [-1, 0]]
B: [[0], [1]]
cost:
  Q: [[1, 2], [0, 1]]
  R: [[1]]
