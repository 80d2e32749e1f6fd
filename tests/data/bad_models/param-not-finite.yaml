format: floquet-model/1
omega: 2
parameters: {a: 1.0, q: 0.2}
A:
  constant: [[0, 1], ["-a", 0]]
  harmonics:
    - order: 1
      cos: [[0, 0], ["2*q/(a-1)", 0]]
