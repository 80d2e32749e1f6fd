# A reference to a device: read forever before the regular-file check (issue 19).
format: floquet-model/1
period: 3.141592653589793
A:
  constant: {matrix-market: /dev/zero}
