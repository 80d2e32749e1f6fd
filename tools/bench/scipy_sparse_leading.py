#!/usr/bin/python3
"""The scipy baseline of the sparse route: what a scipy user writes today for the K leading Floquet
multipliers of a large sparse x' = A(t) x. ARPACK (scipy.sparse.linalg.eigs) on a LinearOperator
whose matvec integrates one period with solve_ivp (DOP853, rtol = atol = 1e-12 by default) and
A(t) = A0 + C cos(w t) + S sin(w t) as scipy.sparse CSR matrices.

    scipy_sparse_leading.py MODEL_FOLDER [--k 10] [--rtol 1e-12]

MODEL_FOLDER holds A0.mtx, C1.mtx and S1.mtx (make_sparse_model), period 1 s. Prints one JSON
object: exponents ([re, im], by decreasing real part), matvecs, seconds (whole computation after
loading).
"""
import argparse
import json
import pathlib
import sys
import time

import numpy as np
import scipy.io
import scipy.integrate
import scipy.sparse.linalg


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("folder", type=pathlib.Path)
    parser.add_argument("--k", type=int, default=10)
    parser.add_argument("--rtol", type=float, default=1e-12)
    parser.add_argument("--period", type=float, default=1.0)
    args = parser.parse_args()
    a0, c1, s1 = (scipy.io.mmread(str(args.folder / name)).tocsr()
                  for name in ("A0.mtx", "C1.mtx", "S1.mtx"))
    n = a0.shape[0]
    w = 2.0 * np.pi / args.period
    count = [0]

    def rhs(t, x):
        return a0 @ x + np.cos(w * t) * (c1 @ x) + np.sin(w * t) * (s1 @ x)

    def monodromy(v):
        count[0] += 1
        sol = scipy.integrate.solve_ivp(rhs, (0.0, args.period), np.ravel(v), method="DOP853",
                                        rtol=args.rtol, atol=args.rtol * 1e-2)
        print(f"scipy: matvec {count[0]}", file=sys.stderr, flush=True)
        return sol.y[:, -1]

    start = time.perf_counter()
    op = scipy.sparse.linalg.LinearOperator((n, n), matvec=monodromy, dtype=float)
    mu = scipy.sparse.linalg.eigs(op, k=args.k, which="LM", tol=1e-12, return_eigenvectors=False)
    seconds = time.perf_counter() - start
    exponents = sorted((np.log(m) / args.period for m in mu), key=lambda z: (-z.real, -z.imag))
    json.dump({"exponents": [[z.real, z.imag] for z in exponents], "matvecs": count[0],
               "seconds": seconds}, sys.stdout)
    print()


if __name__ == "__main__":
    main()
