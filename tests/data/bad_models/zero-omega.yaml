format: floquet-model/1
omega: 0
A:
  constant: [[0, 1], [-1, 0]]
