format: floquet-model/1
A:
  constant: [[0, 1], [-1, 0]]
