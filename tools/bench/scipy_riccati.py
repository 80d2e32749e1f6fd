#!/usr/bin/python3
"""The baseline users run today for a periodic LQR: integrate the Riccati differential equation

    -X' = A(t)^T X + X A(t) - X B(t) R^-1 B(t)^T X + Q(t)

backwards in time from X = 0 with scipy's solve_ivp (DOP853, rtol 1e-10, atol 1e-12), one period
at a time, until X at the period's start changes by less than 1e-10 (relative) from one period to
the next (it then is the stabilizing periodic solution); then the closed loop
x' = (A - B R^-1 B^T X(t)) x over one period, column by column (the n-pass monodromy, same
solver), and numpy's eig of it: exponents ln(eig)/P.

    scipy_riccati.py PROBLEM.json [REPEATS]

PROBLEM.json (written by bench_riccati) holds an LTI problem and the orthogonal periodic change of
state z = P(t) x that makes it periodic: {"period": P, "A", "B", "Q", "R": matrices, "V": an
orthogonal matrix, "rates": [w_j] (rad/s, one per 2x2 block), "times": [t_k]}, with
P(t) = V blockdiag(rot(w_j t)) V^T, rot(a) = [[cos a, sin a], [-sin a, cos a]] (an odd last state
is not rotated), A_p = P' P^T + P A P^T, B_p = P B, Q_p = P Q P^T, R_p = R. Prints one JSON object:
the best wall time of the Riccati part and of the closed-loop part (seconds over REPEATS runs,
Python start-up excluded), the periods integrated, X at the given times (from the last period's
dense output) and the closed-loop exponents.
"""
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

RTOL, ATOL, PERIOD_TOL, MAX_PERIODS = 1e-10, 1e-12, 1e-10, 200


def rotation(V, rates, t):
    """P(t) and P'(t)."""
    n = V.shape[0]
    D, Dd = np.eye(n), np.zeros((n, n))
    for j, w in enumerate(rates):
        c, s = math.cos(w * t), math.sin(w * t)
        i = 2 * j
        D[i:i + 2, i:i + 2] = [[c, s], [-s, c]]
        Dd[i:i + 2, i:i + 2] = [[-w * s, w * c], [-w * c, -w * s]]
    return V @ D @ V.T, V @ Dd @ V.T


class Problem:
    def __init__(self, doc):
        self.period = float(doc["period"])
        self.A, self.B = np.array(doc["A"], float), np.array(doc["B"], float)
        self.Q, self.R = np.array(doc["Q"], float), np.array(doc["R"], float)
        self.Rinv = np.linalg.inv(self.R)
        self.V, self.rates = np.array(doc["V"], float), [float(w) for w in doc["rates"]]
        self.n = self.A.shape[0]

    def data(self, t):
        """A_p(t), B_p(t), Q_p(t) as a user would code them."""
        P, Pd = rotation(self.V, self.rates, t)
        return Pd @ P.T + P @ self.A @ P.T, P @ self.B, P @ self.Q @ P.T

    def riccati_rhs(self, t, x):
        X = x.reshape(self.n, self.n)
        A, B, Q = self.data(t)
        # X B R^-1 B^T X as written (X B R^-1 (X B)^T would make the antisymmetric rounding
        # errors grow backwards in time, at the rate of A + B R^-1 B^T X).
        return -(A.T @ X + X @ A - X @ B @ self.Rinv @ B.T @ X + Q).ravel()


def periodic_riccati(p):
    """X over the last period (a dense-output solution on [0, P]) and the periods integrated."""
    x = np.zeros(p.n * p.n)
    for periods in range(1, MAX_PERIODS + 1):
        sol = solve_ivp(p.riccati_rhs, (p.period, 0.0), x, method="DOP853", rtol=RTOL, atol=ATOL,
                        dense_output=True)
        change = np.linalg.norm(sol.y[:, -1] - x) / max(np.linalg.norm(sol.y[:, -1]), 1e-300)
        x = sol.y[:, -1]
        if change < PERIOD_TOL:
            return sol, periods
    raise RuntimeError(f"the Riccati integration did not become periodic in {MAX_PERIODS} periods")


def solution_at(p, sol, t):
    """X(t) from the dense output of the backward run (t kept inside its interval: scipy's
    OdeSolution of a descending run fails at the interval's end point)."""
    edge = 1e-14 * p.period
    return sol.sol(min(max(t, edge), p.period - edge)).reshape(p.n, p.n)


def closed_loop_exponents(p, sol):
    def rhs(t, x):
        A, B, _ = p.data(t)
        X = solution_at(p, sol, t)
        return (A - B @ p.Rinv @ B.T @ X) @ x

    M = np.empty((p.n, p.n))
    for j in range(p.n):
        e = np.zeros(p.n)
        e[j] = 1.0
        M[:, j] = solve_ivp(rhs, (0.0, p.period), e, method="DOP853", rtol=RTOL,
                            atol=ATOL).y[:, -1]
    return np.log(np.linalg.eigvals(M).astype(complex)) / p.period


def main():
    with open(sys.argv[1]) as f:
        doc = json.load(f)
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    p = Problem(doc)
    riccati_times, closed_times = [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        sol, periods = periodic_riccati(p)
        t1 = time.perf_counter()
        exponents = closed_loop_exponents(p, sol)
        t2 = time.perf_counter()
        riccati_times.append(t1 - t0)
        closed_times.append(t2 - t1)
    X = [solution_at(p, sol, t).tolist() for t in doc["times"]]
    print(json.dumps({"riccati_seconds": min(riccati_times),
                      "closed_loop_seconds": min(closed_times), "periods": periods,
                      "X": X, "exponents": [[z.real, z.imag] for z in exponents]}))


if __name__ == "__main__":
    main()
