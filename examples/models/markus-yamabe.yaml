# Markus-Yamabe system: A(t) = [[-1 + 1.5 cos^2 t, 1 - 1.5 cos t sin t],
#                               [-1 - 1.5 sin t cos t, -1 + 1.5 sin^2 t]].
# The eigenvalues of A(t) are -0.25 +/- 0.661i for every t, yet x(t) = e^{t/2} (-cos t, sin t)
# grows: over the declared period 2*pi (omega = 1) the exponents are exactly +1/2 and -1.
# cos^2 t = (1 + cos 2t)/2, sin^2 t = (1 - cos 2t)/2, sin t cos t = sin(2t)/2.
format: floquet-model/1
name: markus-yamabe
omega: 1
states: [x1, x2]
A:
  constant: [[-0.25, 1], [-1, -0.25]]
  harmonics:
    - order: 2
      cos: [[0.75, 0], [0, -0.75]]
      sin: [[0, -0.75], [-0.75, 0]]
