# The periodic LQR example of PeriodicMatrixEquations.jl's Riccati tests (after Johansson): the
# LTI problem A = [1 0.5; 3 5], B = [3; 1], Q = I, R = 1 carried to a periodic one by the
# orthogonal change of state z = P(t) x, P(t) = [cos 2t, sin 2t; -sin 2t, cos 2t] (period pi).
# Then A(t) = P'Pᵀ + P A Pᵀ, B(t) = P B, Q(t) = P Q Pᵀ = I and R(t) = 1, written here exactly as
# harmonic series (Ω = 2 rad/s). The stabilizing Riccati solution is X(t) = P(t) X_lti P(t)ᵀ and
# the closed-loop exponents are the eigenvalues of A - B R⁻¹Bᵀ X_lti: -3.1332956507 and
# -5.4020790781 1/s.
format: floquet-model/1
name: johansson-lqr
period: 3.141592653589793
states: [z1, z2]
inputs: [u]
A:
  constant: {matrix-market: fifo.mtx}
  harmonics:
    - order: 2
      cos: [[-2, 1.75], [1.75, 2]]
      sin: [[1.75, 2], [2, -1.75]]
B:
  constant: [[0], [0]]
  harmonics:
    - order: 1
      cos: [[3], [1]]
      sin: [[1], [-3]]
cost:
  Q: [[1, 0], [0, 1]]
  R: [[1]]
