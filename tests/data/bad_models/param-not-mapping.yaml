format: floquet-model/1
omega: 2
parameters: [a, q]
A:
  constant: [[0, 1], ["-a", 0]]
