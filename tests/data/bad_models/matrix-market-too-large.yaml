format: floquet-model/1
period: 3.141592653589793
A:
  constant: {matrix-market: too-large.mtx}
