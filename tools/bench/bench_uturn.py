#!/usr/bin/python3
"""Benchmark of the U-turn optimization (issue: chapter 5, Tables 5-1 and 5-2): whole
`aqua uturn --distances A:B --json` processes per method, timed from outside, against the
thesis's genetic algorithm (`--algorithm thesis-ga`) run in the same session as the baseline.

    bench_uturn.py [--aqua build/bin/aqua] [--distances 1:10] [--variables radius,speed,bank]
                   [--algorithms thesis-ga,pso] [--seed 1]

For each method it prints, per D, the settling time of the optimum, the semicircle's, how much
shorter the optimum is, T_min (5.5), the evaluations and the optimization's wall time; then the
whole process's wall time against the budgets (5 minutes per D, 30 minutes for the table) and,
for every method after the first, its total wall time and evaluations over the first's. Long
(tens of minutes per method for ten distances): run by hand, not by CTest.

Exit codes: 0 ok, 1 a run failed, 2 bad usage.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

REPOSITORY = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run_method(aqua, args, algorithm):
    command = [aqua, "uturn", "--distances", args.distances, "--variables", args.variables,
               "--algorithm", algorithm, "--seed", str(args.seed), "--json"]
    start = time.perf_counter()
    child = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if child.returncode != 0:
        sys.exit(f"bench_uturn: {' '.join(command)} failed: {child.stderr.strip()[-300:]}")
    return json.loads(child.stdout), wall


def print_method(algorithm, rows, wall):
    print(f"\n{algorithm}: whole process {wall:.0f} s (budget 1800 s for the table: "
          f"{wall / 1800:.2f}x)")
    print("| D (m) | R_in (m) | u_in (m/s) | bank (rad) | settling (s) | semicircle (s) | shorter "
          "| T_min (s) | evaluations | wall (s) |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        best, semi = r["settling_time"], r["semicircle_settling_time"]
        shorter = (f"{100 * (1 - best / semi):.1f} %"
                   if best is not None and semi is not None else "-")
        show = (lambda v: "never" if v is None else f"{v:.2f}")
        print(f"| {r['distance']:g} | {r['radius']:.3f} | {r['speed']:.3f} | {r['bank']:.3f} | "
              f"{show(best)} | {show(semi)} | {shorter} | {r['minimum_time']:.2f} | "
              f"{r['evaluations']} | {r['wall_time']:.0f}{' (over 300)' if r['wall_time'] > 300 else ''} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--aqua", default=os.path.join(REPOSITORY, "build", "bin", "aqua"))
    parser.add_argument("--distances", default="1:10")
    parser.add_argument("--variables", default="radius,speed,bank")
    parser.add_argument("--algorithms", default="thesis-ga,pso")  # the baseline first
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    if not os.access(args.aqua, os.X_OK):
        print(f"bench_uturn: error: {args.aqua} is not an executable", file=sys.stderr)
        return 2
    results = []
    for algorithm in args.algorithms.split(","):
        rows, wall = run_method(args.aqua, args, algorithm)
        rows = rows if isinstance(rows, list) else [rows]
        print_method(algorithm, rows, wall)
        results.append((algorithm, rows, wall))
    base_algorithm, base_rows, base_wall = results[0]
    for algorithm, rows, wall in results[1:]:
        evaluations = sum(r["evaluations"] for r in rows)
        base_evaluations = sum(r["evaluations"] for r in base_rows)
        better = sum(1 for a, b in zip(rows, base_rows)
                     if (a["settling_time"] or math.inf) < (b["settling_time"] or math.inf) - 0.01)
        print(f"\n{algorithm} / {base_algorithm}: wall {wall / base_wall:.2f}x, evaluations "
              f"{evaluations / base_evaluations:.2f}x; a better optimum at {better} of "
              f"{len(rows)} distances")
    return 0


if __name__ == "__main__":
    sys.exit(main())
