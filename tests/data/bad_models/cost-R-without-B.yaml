format: floquet-model/1
period: 1
A:
  constant: [[0, 1], [-1, 0]]
cost:
  Q: [[1, 0], [0, 1]]
  R: [[1]]
