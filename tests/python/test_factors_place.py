"""floquet.factors and floquet.place on the rotated LTI system, whose transition matrix is known
in closed form: Phi(t, 0) = R(wt) exp(A_lti t)."""
import numpy as np
import pytest
from scipy.linalg import expm

import floquet


def test_factors_reproduce_the_exact_transition_matrix(rotated):
    matrix = floquet.PeriodicMatrix.from_callable(rotated, 2, rotated.period)
    f = floquet.factors(matrix)
    assert f.converged and f.is_modal
    assert np.max(np.abs(np.sort_complex(f.exponents) - rotated.exact)) < 1e-9
    F0_inverse = np.linalg.inv(f.F0)
    for t in (0.2, 1.1, 3.0):
        phi = f.F(t) @ expm(f.J * t) @ F0_inverse
        exact = rotated_rotation(rotated, t) @ expm(rotated.a_lti * t)
        assert np.max(np.abs(phi - exact)) < 1e-8
    assert f.grid_values.shape == (len(f.grid_times), 2, 2)


def rotated_rotation(rotated, t):
    c, s = np.cos(rotated.omega * t), np.sin(rotated.omega * t)
    return np.array([[c, -s], [s, c]])


def test_place_moves_the_least_stable_mode_and_the_closed_loop_confirms_it(rotated):
    A = floquet.PeriodicMatrix.from_callable(rotated, 2, rotated.period)
    B = floquet.PeriodicMatrix.from_callable(
        lambda t: rotated_rotation(rotated, t) @ np.array([[0.0], [1.0]]), 2, rotated.period,
        cols=1)
    result = floquet.place(A, B, exponents=[-4.0])
    assert result.converged, result.warnings
    assert result.gains.shape == (len(result.grid_times), 1, 2)
    # An independent check through the public API: the exponents of A + B K_x.
    closed = floquet.PeriodicMatrix.from_callable(
        lambda t: A(t) + B(t) @ result.gain(t), 2, rotated.period)
    achieved = np.sort_complex(floquet.exponents(closed).exponents)
    others = sorted(rotated.exact, key=lambda z: z.real)[0]  # the untouched, more stable mode
    assert np.max(np.abs(achieved - np.sort_complex([others, -4.0]))) < 1e-7


def test_place_rejects_a_wrong_count_of_exponents(rotated):
    A = floquet.PeriodicMatrix.from_callable(rotated, 2, rotated.period)
    B = floquet.PeriodicMatrix.constant(np.array([[0.0], [1.0]]), period=rotated.period)
    with pytest.raises(floquet.InputError):
        floquet.place(A, B, exponents=[-4.0, -5.0, -6.0])
