format: floquet-model/1
omega: 2
parameters: {a: 1.0, pi: 3}
A:
  constant: [[0, 1], ["-a", 0]]
