#!/usr/bin/python3
"""The sparse route (issue 15): the K leading exponents of a large sparse model from Matrix Market
files, whole `floquet exponents MODEL --leading K --json` processes, against the scipy script a
user writes today (tools/bench/scipy_sparse_leading.py: ARPACK's eigs on a LinearOperator whose
matvec is one period of solve_ivp DOP853), measured in the same run.

    tools/bench/bench_sparse_exponents.py [--bin build/bin] [--sizes 20000,100000] [--k 10]
                                          [--agreement 5] [--agreement-n 500] [--no-scipy]
                                          [--keep DIR]

The models (make_sparse_model N FOLDER 4): x = R(t) z, z' = A0 z with R(t) a block-diagonal
rotation and A0 block triangular, so that the exponents are known exactly; about 10 nonzeros per
row in A0 + C1 + S1 (999640 at n = 100000). For each size it prints the wall and CPU time and the
peak memory (max RSS) of the whole process, the largest relative error of the K exponents against
the exact ones, steps and monodromy applications, the bytes per structural nonzero (memory
O(nnz K) means this stays flat as n grows), and scipy's time, error and ratio.

--agreement M: M seeded random sparse models of --agreement-n states (a random sparsity pattern,
A(t) = A0 + C cos wt + S sin wt with 6 entries per row, diagonal shifted to -1), each through the
dense route (all exponents, periodic Schur) and the sparse route (--leading K): the largest
difference of the K leading exponents relative to their modulus.
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent


def run(command, env=None):
    """(wall s, CPU s, max RSS bytes, stdout) of one whole process."""
    start = time.perf_counter()
    child = subprocess.Popen([str(c) for c in command], stdout=subprocess.PIPE,
                             stderr=subprocess.DEVNULL, env=env)
    out = child.stdout.read()
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"bench_sparse_exponents: {' '.join(map(str, command))} failed")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss * 1024, out


def complex_list(values):
    return np.array([complex(re, im) for re, im in values])


def largest_relative_error(got, exact):
    return max(abs(g - e) / abs(e) for g, e in zip(got, exact))


def bench_size(n, args, folder):
    model = folder / f"n{n}"
    model.mkdir(exist_ok=True)
    subprocess.run([args.bin / "make_sparse_model", str(n), str(model), "4"], check=True)
    exact = json.loads((model / "exact.json").read_text())
    wall, cpu, rss, out = run([args.bin / "floquet", "exponents", model / "model.yaml",
                               "--leading", str(args.k), "--json"])
    r = json.loads(out)
    k = len(r["exponents"])
    error = largest_relative_error(complex_list(r["exponents"]), complex_list(exact["exponents"][:k]))
    line = (f"n = {n:>7}  nnz = {exact['nonzeros']:>8}  floquet {wall:7.2f} s wall {cpu:7.2f} s cpu "
            f"{rss / 2**20:7.1f} MB ({rss / exact['nonzeros']:6.1f} B/nnz; dense Phi alone would "
            f"be {8 * n * n / 2**30:.1f} GB)  error {error:.1e}  steps {r['steps']}  "
            f"applications {r['operator_applications']}")
    if not args.no_scipy:
        s_wall, s_cpu, s_rss, s_out = run(["/usr/bin/python3", ROOT / "tools/bench/scipy_sparse_leading.py",
                                           model, "--k", str(args.k)])
        s = json.loads(s_out)
        s_error = largest_relative_error(complex_list(s["exponents"]),
                                         complex_list(exact["exponents"][:args.k]))
        line += (f"\n            scipy   {s_wall:7.2f} s wall {s_cpu:7.2f} s cpu {s_rss / 2**20:7.1f} MB"
                 f"  error {s_error:.1e}  matvecs {s['matvecs']}  ratio {s_wall / wall:.2f}x")
    print(line, flush=True)


def write_mtx(path, matrix):
    rows, cols = np.nonzero(matrix)
    with open(path, "w") as out:
        out.write(f"%%MatrixMarket matrix coordinate real general\n{matrix.shape[0]} "
                  f"{matrix.shape[1]} {len(rows)}\n")
        for i, j in zip(rows, cols):
            out.write(f"{i + 1} {j + 1} {matrix[i, j]!r}\n")


def random_sparse_model(folder, n, seed):
    rng = np.random.default_rng([seed, n])

    def sparse(scale):
        m = np.zeros((n, n))
        for i in range(n):
            m[i, rng.integers(0, n, 6)] = rng.standard_normal(6) * scale
        return m

    a0 = sparse(0.4) - np.eye(n)
    write_mtx(folder / "A0.mtx", a0)
    write_mtx(folder / "C1.mtx", sparse(0.3))
    write_mtx(folder / "S1.mtx", sparse(0.3))
    (folder / "model.yaml").write_text(
        "format: floquet-model/1\nname: random sparse\nperiod: 2\nA:\n"
        "  constant: {matrix-market: A0.mtx}\n  harmonics:\n"
        "    - {order: 1, cos: {matrix-market: C1.mtx}, sin: {matrix-market: S1.mtx}}\n")
    return folder / "model.yaml"


def agreement(args, folder):
    worst = 0.0
    for seed in range(1, args.agreement + 1):
        model_folder = folder / f"random{seed}"
        model_folder.mkdir(exist_ok=True)
        model = random_sparse_model(model_folder, args.agreement_n, seed)
        d_wall, _, _, d_out = run([args.bin / "floquet", "exponents", model, "--json"])
        s_wall, _, _, s_out = run([args.bin / "floquet", "exponents", model, "--leading",
                                   str(args.k), "--json"])
        dense = complex_list(json.loads(d_out)["exponents"])
        sparse = complex_list(json.loads(s_out)["exponents"])
        difference = largest_relative_error(sparse, dense[:len(sparse)])
        worst = max(worst, difference)
        print(f"random sparse model {seed} (n = {args.agreement_n}): leading {len(sparse)} agree "
              f"to {difference:.1e} relative (dense route {d_wall:.1f} s, sparse {s_wall:.1f} s)",
              flush=True)
    print(f"largest relative difference over {args.agreement} models: {worst:.1e}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--bin", type=pathlib.Path, default=ROOT / "build/bin")
    parser.add_argument("--sizes", default="20000,100000")
    parser.add_argument("--k", type=int, default=10)
    parser.add_argument("--agreement", type=int, default=5)
    parser.add_argument("--agreement-n", type=int, default=500)
    parser.add_argument("--no-scipy", action="store_true")
    parser.add_argument("--keep", type=pathlib.Path)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as temporary:
        folder = args.keep or pathlib.Path(temporary)
        folder.mkdir(parents=True, exist_ok=True)
        for n in (int(s) for s in args.sizes.split(",") if s):
            bench_size(n, args, folder)
        if args.agreement:
            agreement(args, folder)


if __name__ == "__main__":
    main()
