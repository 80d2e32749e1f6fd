"""Shared fixtures of the Python module's tests (run by CTest: Python.Bindings, which puts the
build tree's module on PYTHONPATH and names the CLI and the example folders)."""
import math
import os
import pathlib

import numpy as np
import pytest

import floquet


@pytest.fixture
def examples():
    return pathlib.Path(os.environ["FLOQUET_EXAMPLES_DIR"])


@pytest.fixture
def test_data():
    return pathlib.Path(os.environ["FLOQUET_TEST_DATA_DIR"])


@pytest.fixture
def cli():
    return os.environ["FLOQUET_CLI"]


def rotation(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s], [s, c]])


class RotatedLti:
    """x = R(wt) z with z' = A_lti z, R a rotation: x' = (R' R^T + R A_lti R^T) x. Over the
    period P = 2 pi / w, Phi(P, 0) = exp(A_lti P), so the exponents are exactly eig(A_lti), and
    Phi(t, 0) = R(wt) exp(A_lti t)."""

    def __init__(self, a_lti, omega):
        self.a_lti = np.array(a_lti, dtype=float)
        self.omega = omega
        self.period = 2.0 * math.pi / omega
        self.exact = np.sort_complex(np.linalg.eigvals(self.a_lti))

    def __call__(self, t):
        r = rotation(self.omega * t)
        spin = self.omega * np.array([[0.0, -1.0], [1.0, 0.0]])  # R' R^T
        return spin + r @ self.a_lti @ r.T

    def samples(self, count):
        return [self(j * self.period / count) for j in range(count)]

    def harmonic_terms(self):
        """The constant term and the second harmonic of A(t), from 8 samples by numpy's FFT
        (exact: A(t) has harmonics 0 and 2 of w only)."""
        values = np.array(self.samples(8))
        spectrum = np.fft.fft(values, axis=0) / 8
        constant = spectrum[0].real
        return constant, [(2, 2 * spectrum[2].real, -2 * spectrum[2].imag)]


@pytest.fixture
def rotated():
    return RotatedLti([[-1.0, 2.0], [0.0, -3.0]], omega=1.5)
