"""floquet.linearize and floquet.lqr against closed-form answers."""
import numpy as np
from scipy.linalg import solve_continuous_are

import floquet


def test_linearize_recovers_a_known_periodic_linear_part(rotated):
    # f(x, u, t) = A(t)(x - s(t)) + q(x - s(t)) + s'(t), q quadratic, s(t) = (sin wt, cos 2wt):
    # the orbit is x* = s and the linearization about it is exactly the rotated A(t). Central
    # differences are exact for quadratic terms, so only rounding remains.
    w = rotated.omega

    def s(t):
        return np.array([np.sin(w * t), np.cos(2 * w * t)])

    def ds(t):
        return np.array([w * np.cos(w * t), -2 * w * np.sin(2 * w * t)])

    def f(x, u, t):
        e = x - s(t)
        return rotated(t) @ e + np.array([e[0] * e[1], e[0] ** 2]) + ds(t)

    lin = floquet.linearize(f, n=2, period=rotated.period, guess=[0.1, 0.9], phases=16,
                            harmonics=3)
    assert lin.converged, lin.warnings
    assert np.max(np.abs(lin.orbit - np.array([s(t) for t in lin.phase_times]))) < 1e-9
    assert lin.A_fit_residual < 1e-8
    exponents = np.sort_complex(floquet.exponents(lin.A).exponents)
    assert np.max(np.abs(exponents - rotated.exact)) < 1e-7


def test_linearize_needs_the_sizes_with_a_callable():
    try:
        floquet.linearize(lambda x, u, t: -x, n=1)
    except floquet.InputError as error:
        assert "period" in str(error)
    else:
        raise AssertionError("no InputError")


def test_lqr_of_the_johansson_model_matches_the_lti_riccati_solution(examples):
    # z = P(t) x with P(t) = rot(-2t) (the model file's comment): X(t) = P X_lti P^T.
    a = np.array([[1.0, 0.5], [3.0, 5.0]])
    b = np.array([[3.0], [1.0]])
    x_lti = solve_continuous_are(a, b, np.eye(2), np.eye(1))
    closed_lti = np.sort_complex(np.linalg.eigvals(a - b @ b.T @ x_lti).astype(complex))
    result = floquet.lqr(str(examples / "johansson-lqr.yaml"))
    assert result.converged, result.warnings
    assert np.max(np.abs(np.sort_complex(result.closed_loop.exponents) - closed_lti)) < 1e-8
    for t, x in zip(result.grid[::64], result.X[::64]):
        p = np.array([[np.cos(2 * t), np.sin(2 * t)], [-np.sin(2 * t), np.cos(2 * t)]])
        assert np.max(np.abs(x - p @ x_lti @ p.T)) < 1e-7 * np.max(np.abs(x_lti))
    assert result.K.shape == (len(result.grid), 1, 2)
