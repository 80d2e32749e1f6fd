#!/usr/bin/python3
"""The baseline users run today: the monodromy matrix column by column with scipy's solve_ivp
(DOP853, rtol 1e-12), then numpy's eig of the formed matrix.

    scipy_npass.py MODEL.json [REPEATS]

MODEL.json holds {"period": P, "constant": A0, "harmonics": [{"order": k, "cos": E, "sin": D}]}
(written by bench_monodromy). Prints one JSON object: best and median wall time of the
integration + eig (seconds, Python start-up excluded), the exponents ln(eig)/P and the number of
right-hand-side evaluations of one run.
"""
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp


def main():
    with open(sys.argv[1]) as f:
        model = json.load(f)
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    period = float(model["period"])
    omega = 2.0 * math.pi / period
    a0 = np.array(model["constant"], dtype=float)
    terms = [(h["order"] * omega, np.array(h["cos"], dtype=float), np.array(h["sin"], dtype=float))
             for h in model["harmonics"]]
    n = a0.shape[0]
    evaluations = [0]

    def rhs(t, x):
        evaluations[0] += 1
        a = a0.copy()
        for w, c, s in terms:
            a += c * math.cos(w * t) + s * math.sin(w * t)
        return a @ x

    def monodromy_exponents():
        m = np.empty((n, n))
        for j in range(n):
            e = np.zeros(n)
            e[j] = 1.0
            sol = solve_ivp(rhs, (0.0, period), e, method="DOP853", rtol=1e-12, atol=1e-14)
            m[:, j] = sol.y[:, -1]
        return np.log(np.linalg.eigvals(m).astype(complex)) / period

    times = []
    for _ in range(repeats):
        evaluations[0] = 0
        start = time.perf_counter()
        exponents = monodromy_exponents()
        times.append(time.perf_counter() - start)
    times.sort()
    print(json.dumps({"seconds": times[0], "median_seconds": times[len(times) // 2],
                      "rhs_evaluations": evaluations[0],
                      "exponents": [[z.real, z.imag] for z in exponents]}))


if __name__ == "__main__":
    main()
