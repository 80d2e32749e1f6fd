format: floquet-model/1
period: -1.5
A:
  constant: [[0, 1], [-1, 0]]
