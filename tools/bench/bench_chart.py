#!/usr/bin/python3
"""Benchmark of `floquet chart` on the Mathieu stability chart against the per-point scipy loop
users run today.

    bench_chart.py --floquet PATH/TO/floquet [--quick] [--threads N] [--sample N] [--seed S]
                   [--model MODEL.yaml] [--keep CHART.csv]

floquet: one whole process (start-up, every grid point, the CSV written), timed from outside:
    floquet chart examples/models/mathieu-chart.yaml --vary a=-1:10:161 --vary q=0:5:81 --out ...
(x'' + (a - 2q cos 2t) x = 0, P = pi; --quick: a 41 x 21 grid over the same ranges).

scipy: for each point the monodromy by n passes of solve_ivp(method='DOP853', rtol=1e-10,
atol=1e-12) over one period (tools/bench/scipy_npass.py's npass_exponents), the exponents from
the eigenvalues. Running every point would take minutes, so a fixed seeded random subset of the
chart's own grid points (default 200, --quick 40) is timed and the total is extrapolated
linearly to the whole grid; Python's start-up and imports are not counted. The agreement is the
largest |max_real_exponent(floquet) - max Re ln(eig M)/P (scipy)| over the timed points.

Exit codes: 0 ok, 1 a run failed, 2 bad usage (no such binary or model, or a binary without the
`chart` command: the script does not fake it).
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scipy_npass import harmonic_rhs, npass_exponents  # noqa: E402

REPOSITORY = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT_MODEL = os.path.join(REPOSITORY, "examples", "models", "mathieu-chart.yaml")
RESULT_COLUMNS = ["max_real_exponent", "spectral_radius", "stability", "steps", "error_estimate"]
PERIOD = math.pi
RTOL, ATOL = 1e-10, 1e-12


def fail(message, code):
    print(f"bench_chart: error: {message}", file=sys.stderr)
    sys.exit(code)


def last_line(text):
    lines = [line for line in text.strip().splitlines() if line.strip()]
    return lines[-1] if lines else "(no output)"


def scipy_max_real_exponent(a, q):
    # x' = [[0, 1], [-(a - 2q cos 2t), 0]] x: A0 = [[0, 1], [-a, 0]], cos(2t) term [[0, 0], [2q, 0]].
    rhs = harmonic_rhs(PERIOD, [[0.0, 1.0], [-a, 0.0]],
                       [(1, [[0.0, 0.0], [2.0 * q, 0.0]], [[0.0, 0.0], [0.0, 0.0]])])
    return float(np.max(npass_exponents(rhs, 2, PERIOD, RTOL, ATOL).real))


def read_chart(path, expected_rows):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0] if rows else []
    if header != ["a", "q"] + RESULT_COLUMNS:
        fail(f"{path}: unexpected header {','.join(header)} (expected a,q,"
             f"{','.join(RESULT_COLUMNS)})", 1)
    data = rows[1:]
    if len(data) != expected_rows:
        fail(f"{path}: {len(data)} rows, expected {expected_rows}", 1)
    return [(float(r[0]), float(r[1]), float(r[2])) for r in data]


def main():
    parser = argparse.ArgumentParser(description="floquet chart vs the per-point scipy loop.")
    parser.add_argument("--floquet", required=True, help="path of the floquet binary")
    parser.add_argument("--quick", action="store_true", help="a 41 x 21 grid, 40 scipy points")
    parser.add_argument("--threads", type=int, help="passed to floquet chart --threads")
    parser.add_argument("--sample", type=int, help="scipy points timed (default 200, quick 40)")
    parser.add_argument("--seed", type=int, default=12345, help="seed of the scipy subset")
    parser.add_argument("--model", default=DEFAULT_MODEL, help="the parametric Mathieu model")
    parser.add_argument("--keep", help="also copy the chart CSV here")
    args = parser.parse_args()

    floquet = args.floquet
    if not (os.path.isfile(floquet) and os.access(floquet, os.X_OK)):
        fail(f"{floquet}: not an executable file", 2)
    probe = subprocess.run([floquet, "chart", "--help"], capture_output=True, text=True,
                           stdin=subprocess.DEVNULL)
    if probe.returncode != 0:
        fail(f"{floquet} has no `chart` command (`floquet chart --help` exit {probe.returncode}: "
             f"{last_line(probe.stderr or probe.stdout)}); this benchmark needs it", 2)
    if not os.path.isfile(args.model):
        fail(f"{args.model}: no such model file (the parametric Mathieu model)", 2)

    a_count, q_count = (41, 21) if args.quick else (161, 81)
    a_range, q_range = (-1.0, 10.0), (0.0, 5.0)
    sample = args.sample or (40 if args.quick else 200)
    points = a_count * q_count
    sample = max(1, min(sample, points))

    with tempfile.TemporaryDirectory(prefix="bench-chart-") as folder:
        out = os.path.join(folder, "chart.csv")
        command = [floquet, "chart", args.model,
                   "--vary", f"a={a_range[0]:g}:{a_range[1]:g}:{a_count}",
                   "--vary", f"q={q_range[0]:g}:{q_range[1]:g}:{q_count}", "--out", out]
        if args.threads:
            command += ["--threads", str(args.threads)]
        print("floquet: " + " ".join(command))
        start = time.perf_counter()
        run = subprocess.run(command, capture_output=True, text=True, stdin=subprocess.DEVNULL)
        floquet_seconds = time.perf_counter() - start
        if run.returncode != 0:
            fail(f"floquet chart exit {run.returncode}: {last_line(run.stderr)}", 1)
        chart = read_chart(out, points)
        if args.keep:
            with open(out, "rb") as source, open(args.keep, "wb") as target:
                target.write(source.read())

    chosen = np.sort(np.random.default_rng(args.seed).choice(points, size=sample, replace=False))
    scipy_values = []
    start = time.perf_counter()
    for k in chosen:
        a, q, _ = chart[k]
        scipy_values.append(scipy_max_real_exponent(a, q))
    scipy_seconds = time.perf_counter() - start
    per_point = scipy_seconds / sample
    extrapolated = per_point * points
    difference = [abs(chart[k][2] - s) for k, s in zip(chosen, scipy_values)]
    worst = int(np.argmax(difference))
    disagree = sum((chart[k][2] > 1e-6) != (s > 1e-6) for k, s in zip(chosen, scipy_values))

    print(f"grid: a in [{a_range[0]:g}, {a_range[1]:g}] x {a_count}, q in [{q_range[0]:g}, "
          f"{q_range[1]:g}] x {q_count} = {points} points")
    print(f"floquet chart (whole process{', --threads ' + str(args.threads) if args.threads else ''}"
          f"): {floquet_seconds:.3f} s ({floquet_seconds / points * 1e6:.1f} us per point)")
    print(f"scipy n-pass (solve_ivp DOP853, rtol {RTOL:g}, atol {ATOL:g}, then eig): timed "
          f"{sample} of {points} points (seeded random subset, seed {args.seed}) in "
          f"{scipy_seconds:.3f} s = {per_point * 1e3:.3f} ms per point")
    print(f"scipy total for the whole grid: {extrapolated:.1f} s (EXTRAPOLATED from the "
          f"{sample} timed points, not measured)")
    print(f"ratio scipy (extrapolated) / floquet: {extrapolated / floquet_seconds:.1f}x")
    k = chosen[worst]
    print(f"agreement on the {sample} timed points: max |max_real_exponent difference| = "
          f"{difference[worst]:.3g} (at a = {chart[k][0]:g}, q = {chart[k][1]:g}); "
          f"classification (> 1e-6) differs at {disagree} point(s)")


if __name__ == "__main__":
    main()
