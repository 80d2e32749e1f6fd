format: floquet-model/1
period: fast
A:
  constant: [[0, 1], [-1, 0]]
