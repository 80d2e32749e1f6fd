#!/usr/bin/python3
"""The baseline users run today: the monodromy matrix column by column with scipy's solve_ivp
(DOP853, rtol 1e-12), then numpy's eig of the formed matrix.

    scipy_npass.py MODEL.json [REPEATS]

MODEL.json holds {"period": P, "constant": A0, "harmonics": [{"order": k, "cos": E, "sin": D}]}
(written by bench_monodromy). Prints one JSON object: best and median wall time of the
integration + eig (seconds, Python start-up excluded), the exponents ln(eig)/P and the number of
right-hand-side evaluations of one run.

The pieces (harmonic_rhs, npass_exponents) are also imported by bench_chart.py.
"""
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp


def harmonic_rhs(period, a0, harmonics, evaluations=None):
    """x' = A(t) x with A(t) = A0 + sum_k E_k cos(k w t) + D_k sin(k w t), w = 2 pi / P;
    `harmonics` is a list of (order, E_k, D_k). Counts the calls in evaluations[0] if given."""
    omega = 2.0 * math.pi / period
    a0 = np.array(a0, dtype=float)
    terms = [(k * omega, np.array(c, dtype=float), np.array(s, dtype=float))
             for k, c, s in harmonics]

    def rhs(t, x):
        if evaluations is not None:
            evaluations[0] += 1
        a = a0.copy()
        for w, c, s in terms:
            a += c * math.cos(w * t) + s * math.sin(w * t)
        return a @ x

    return rhs


def npass_exponents(rhs, n, period, rtol=1e-12, atol=1e-14):
    """The n-pass monodromy (one solve_ivp DOP853 per column over one period), then the exponents
    ln(eig(M)) / P."""
    m = np.empty((n, n))
    for j in range(n):
        e = np.zeros(n)
        e[j] = 1.0
        sol = solve_ivp(rhs, (0.0, period), e, method="DOP853", rtol=rtol, atol=atol)
        m[:, j] = sol.y[:, -1]
    return np.log(np.linalg.eigvals(m).astype(complex)) / period


def main():
    with open(sys.argv[1]) as f:
        model = json.load(f)
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    period = float(model["period"])
    harmonics = [(h["order"], h["cos"], h["sin"]) for h in model["harmonics"]]
    n = len(model["constant"])
    evaluations = [0]
    rhs = harmonic_rhs(period, model["constant"], harmonics, evaluations)

    times = []
    for _ in range(repeats):
        evaluations[0] = 0
        start = time.perf_counter()
        exponents = npass_exponents(rhs, n, period)
        times.append(time.perf_counter() - start)
    times.sort()
    print(json.dumps({"seconds": times[0], "median_seconds": times[len(times) // 2],
                      "rhs_evaluations": evaluations[0],
                      "exponents": [[z.real, z.imag] for z in exponents]}))


if __name__ == "__main__":
    main()
