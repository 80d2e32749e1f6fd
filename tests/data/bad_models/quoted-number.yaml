format: floquet-model/1
period: 3.141592653589793
A:
  constant: [[0, 1], ["-1.5", 0]]
