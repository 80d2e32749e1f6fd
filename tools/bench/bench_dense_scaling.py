#!/usr/bin/python3
"""Dense scaling (issue 18): whole `floquet exponents MODEL --json` processes on random dense LTP
models of growing n, against the whole scipy n-pass process users run today
(`/usr/bin/python3 tools/bench/scipy_npass.py`, interpreter start and imports included), measured in
the same run.

    tools/bench/bench_dense_scaling.py [--bin build/bin] [--sizes 12,25,50,100,200] [--runs 5]
                                       [--seed 1] [--keep DIR] [--floquet-env clean|caller]

Both processes, and the product of the floor, run in the same environment: the caller's without
OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE. The development machine sets OPENBLAS_CORETYPE=Haswell,
which on its AVX-512 CPU (AMD EPYC) keeps OpenBLAS off the kernels it would pick itself (Cooperlake:
at n = 200 the floquet run took 466 ms with the setting and 372 ms without) and slows numpy.
`--floquet-env caller` runs floquet with the caller's settings; the scipy baseline and the floor's
product still run without them.

The models: A(t) = A0 + sum_{k=1..3} E_k cos(k w t) + D_k sin(k w t), period 3 s, with A0 and the
harmonics drawn from a seeded normal distribution (A0 ~ N(0, 1/n) - 0.3 I, E_k, D_k ~ N(0, 1/n) / k),
written as floquet-model/1 YAML (and as the JSON scipy_npass.py reads).

For each n it prints
- the median wall and CPU time (user + system, of the child) of the whole floquet process (--runs
  runs, at least 15 below n = 100) and of the scipy process (--runs runs, at most 3 from n = 100
  on), their ratio, and the largest difference between the two exponent sets;
- `cpu/wall` of floquet (about 2 when both cores work);
- the floor: the step count floquet chose times one n x n product (numpy's matmul on one thread:
  OpenBLAS's dgemm, the best product on this machine), and floquet's wall time over it;
- the per-step cost in products: (t(2S) - t(S)) / (3 S) / product, from two whole runs at fixed
  step counts S = steps / 2 and 2S (a fixed-step run computes S and 2S steps: 3S in all); wall
  time, so with both cores stepping it is about half the work of a step. Below n = 50 a step
  costs microseconds and this figure is only as good as the medians of 31 whole processes.
"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
PERIOD = 3.0
HARMONICS = 3


def random_model(n, seed):
    """(A0, [(order, E, D)]) of the seeded random model of size n."""
    rng = np.random.default_rng([seed, n])
    a0 = rng.standard_normal((n, n)) / np.sqrt(n) - 0.3 * np.eye(n)
    harmonics = [(k, rng.standard_normal((n, n)) / np.sqrt(n) / k,
                  rng.standard_normal((n, n)) / np.sqrt(n) / k) for k in range(1, HARMONICS + 1)]
    return a0, harmonics


def rows(matrix):
    return "[" + ", ".join("[" + ", ".join(repr(float(x)) for x in row) + "]" for row in matrix) + "]"


def write_model(folder, n, seed):
    """Paths of the YAML model (floquet) and of the JSON model (scipy_npass.py)."""
    a0, harmonics = random_model(n, seed)
    yaml_path = pathlib.Path(folder) / f"dense-{n}.yaml"
    lines = ["format: floquet-model/1", f'name: "random dense n = {n}, seed {seed}"',
             f"period: {PERIOD}", "A:", f"  constant: {rows(a0)}", "  harmonics:"]
    for k, cos, sin in harmonics:
        lines += [f"    - order: {k}", f"      cos: {rows(cos)}", f"      sin: {rows(sin)}"]
    yaml_path.write_text("\n".join(lines) + "\n")
    json_path = pathlib.Path(folder) / f"dense-{n}.json"
    json_path.write_text(json.dumps({
        "period": PERIOD, "constant": a0.tolist(),
        "harmonics": [{"order": k, "cos": c.tolist(), "sin": s.tolist()} for k, c, s in harmonics]}))
    return yaml_path, json_path


def run(command, env=None):
    """(wall seconds, CPU seconds, stdout) of one whole process."""
    start = time.perf_counter()
    child = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env)
    out = child.stdout.read()
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"bench_dense_scaling: {' '.join(map(str, command))} failed")
    return wall, usage.ru_utime + usage.ru_stime, out


def medians(command, runs, env=None):
    results = [run(command, env) for _ in range(runs)]
    return (statistics.median(r[0] for r in results), statistics.median(r[1] for r in results),
            results[-1][2])


def product_seconds(n, env):
    """One n x n product with numpy's matmul (OpenBLAS dgemm) on one thread."""
    code = f"""
import time, numpy as np
a, b = np.random.default_rng(0).standard_normal((2, {n}, {n}))
reps = max(5, int(2e9 / (2 * {n} ** 3)))
best = float("inf")
for _ in range(5):
    t = time.perf_counter()
    for _ in range(reps):
        c = a @ b
    best = min(best, (time.perf_counter() - t) / reps)
print(best)"""
    env = dict(env, OPENBLAS_NUM_THREADS="1")
    return float(subprocess.run(["/usr/bin/python3", "-c", code], check=True, env=env,
                                capture_output=True, text=True).stdout)


def exponents(output):
    values = [complex(*z) for z in json.loads(output)["exponents"]]
    return sorted(values, key=lambda z: (round(z.real, 6), z.imag))


def bench(n, args, folder, baseline_env, floquet_env):
    yaml_path, json_path = write_model(folder, n, args.seed)
    floquet = [str(pathlib.Path(args.bin) / "floquet"), "exponents", str(yaml_path), "--json"]
    # Below n = 100 a floquet process takes milliseconds, and a 5-run median moved by a fifth
    # between runs of the benchmark; 15 runs cost well under a second. The scipy process at
    # n = 200 took 24 to 37 s in runs of the same day, so its median is of 3 runs there.
    f_wall, f_cpu, f_out = medians(floquet, args.runs if n >= 100 else max(args.runs, 15),
                                   floquet_env)
    scipy = ["/usr/bin/python3", str(HERE / "scipy_npass.py"), str(json_path), "1"]
    s_wall, _, s_out = medians(scipy, min(args.runs, 3) if n >= 100 else args.runs, baseline_env)
    ours, theirs = exponents(f_out), exponents(s_out)
    difference = max(abs(a - b) for a, b in zip(ours, theirs))
    steps = json.loads(f_out)["steps"]
    product = product_seconds(n, baseline_env)
    fixed = max(steps // 2, 8)
    # Small models: a step costs microseconds, so the difference needs many runs to rise above
    # the noise of whole processes.
    repeats = args.runs if n >= 50 else max(args.runs, 31)
    t_single = medians(floquet + ["--steps", str(fixed), "--allow-unconverged"], repeats,
                       floquet_env)[0]
    t_double = medians(floquet + ["--steps", str(2 * fixed), "--allow-unconverged"], repeats,
                       floquet_env)[0]
    per_step = (t_double - t_single) / (3 * fixed) / product
    print(f"| {n} | {f_wall:.3f} | {f_cpu / f_wall:.2f} | {s_wall:.2f} | {s_wall / f_wall:.0f}x | "
          f"{difference:.1e} | {steps} | {product * 1e6:.1f} | {f_wall / (steps * product):.1f} | "
          f"{per_step:.1f} |", flush=True)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin", default=str(ROOT / "build" / "bin"))
    parser.add_argument("--sizes", default="12,25,50,100,200")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--keep", help="write the models into this folder and keep them")
    parser.add_argument("--floquet-env", choices=("clean", "caller"), default="clean",
                        help="floquet without the OPENBLAS_* settings (as the baseline) or with them")
    args = parser.parse_args()
    # As in bench_process.py: the OPENBLAS_* settings of the development machine slow numpy, so
    # the baseline runs without them (its best conditions), and so does floquet unless asked.
    baseline_env = {k: v for k, v in os.environ.items()
                    if k not in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")}
    floquet_env = baseline_env if args.floquet_env == "clean" else None
    print("| n | floquet (s) | cpu/wall | scipy n-pass (s) | ratio | max difference (1/s) | steps "
          "| product (us) | floquet / floor | products per step |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as scratch:
        folder = args.keep or scratch
        pathlib.Path(folder).mkdir(parents=True, exist_ok=True)
        for n in (int(s) for s in args.sizes.split(",")):
            bench(n, args, folder, baseline_env, floquet_env)
    return 0


if __name__ == "__main__":
    sys.exit(main())
