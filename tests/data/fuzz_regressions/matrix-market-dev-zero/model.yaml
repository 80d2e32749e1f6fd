format: floquet-model/1
period: 1
A:
  constant: {matrix-market: /dev/zero}
