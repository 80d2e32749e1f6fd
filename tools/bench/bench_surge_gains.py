#!/usr/bin/python3
"""How the controllers' order on the surge step depends on the shared surge gains (thesis
Table 4-3, §4.3.1): `aqua compare-controllers --maneuver surge-step --pid-gains FILE --json` for
every (K_d, K_p, K_I) of the x degree of freedom on a grid, the other gains as
`aqua_model_gains()`, the Floquet controller (which has no PID part) once.

    bench_surge_gains.py [--aqua build/bin/aqua] [--kd 12,24,48] [--kp 6,12,24] [--ki 0.5,1,2]
                         [--controllers pid,mbnl,miac] [--maneuver surge-step] [--metric settling]

`--maneuver surge-sine --controllers pid --metric rms` repeats the thesis's own tuning (§4.3.1:
the PID gains were tuned on the sinusoidal surge trajectory of Fig. 4-11): each gain set's RMS
tracking error, and the set with the smallest.

The thesis uses one set of PID gains in every controller with a PID part (§4.3: "These same PID
gains were used in every controller that contains a PID element"), so the order it reports
(Floquet 1.4 s < adaptive 4.5 s < PID 15 s, MBNL 15 s) is a property of the plant and of those
gains together. For each gain set this prints every controller's settling time and overshoot,
whether the thesis's order Floquet < MIAC < PID and Floquet < MBNL holds, and each settling time
over that of Table 4-2's surge gains (12, 12, 1), the first row; then the gain set at which the
PID settles fastest with at most 5 % overshoot (the limit the thesis puts on its adaptive gains)
and the order there. About 6 s per gain set on a 2-core machine: run by hand, not by CTest.

Exit codes: 0 ok, 1 a run failed, 2 bad usage.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

REPOSITORY = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TABLE_4_2 = (12.0, 12.0, 1.0)  # K_d, K_p, K_I of x


def numbers(text, option):
    try:
        values = [float(v) for v in text.split(",") if v]
    except ValueError:
        sys.stderr.write(f"bench_surge_gains: {option}: expected numbers separated by commas\n")
        sys.exit(2)
    if not values or any(not math.isfinite(v) or v < 0 for v in values):
        sys.stderr.write(f"bench_surge_gains: {option}: expected finite gains >= 0\n")
        sys.exit(2)
    return values


def compare(aqua, maneuver, controllers, gains_file):
    command = [aqua, "compare-controllers", "--maneuver", maneuver, "--controllers", controllers,
               "--json"]
    if gains_file:
        command += ["--pid-gains", gains_file]
    child = subprocess.run(command, capture_output=True, text=True)
    if child.returncode != 0:
        sys.stderr.write(f"bench_surge_gains: {' '.join(command)} failed: "
                         f"{child.stderr.strip()[-300:]}\n")
        sys.exit(1)
    return {run["controller"]: run for run in json.loads(child.stdout)["runs"]}


def failed(run):
    return run is None or run.get("status") == "failed" or "settling_time" not in run


def settled(run):
    return not failed(run) and run["settling_time"] is not None


def thesis_order(runs, floquet):
    """Floquet < MIAC < PID and Floquet < MBNL, every one of them settled; '-' without all four."""
    pid, mbnl, miac = runs.get("pid"), runs.get("mbnl"), runs.get("miac")
    if pid is None or mbnl is None or miac is None or floquet is None:
        return "-"
    if not (settled(floquet) and settled(pid) and settled(mbnl) and settled(miac)):
        return "no"
    f, p, n, m = (r["settling_time"] for r in (floquet, pid, mbnl, miac))
    return "yes" if f < m < p and f < n else "no"


def cell(run, reference, metric):
    if run is None:
        return "-"
    if failed(run):
        return "failed"
    if metric == "rms":
        text = f"RMS {run['rms_error']:.4g}"
        if not failed(reference) and reference["rms_error"] > 0:
            text += f" {run['rms_error'] / reference['rms_error']:.2f}x"
        return text
    if run["settling_time"] is None:
        return f"never ({run['overshoot']:.0f} %)"
    text = f"{run['settling_time']:.2f} s ({run['overshoot']:.0f} %)"
    if settled(reference):
        text += f" {run['settling_time'] / reference['settling_time']:.2f}x"
    return text


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--aqua", default=os.path.join(REPOSITORY, "build", "bin", "aqua"))
    parser.add_argument("--kd", default="12,24,48")
    parser.add_argument("--kp", default="6,12,24")
    parser.add_argument("--ki", default="0.5,1,2")
    parser.add_argument("--controllers", default="pid,mbnl,miac")
    parser.add_argument("--maneuver", default="surge-step")
    parser.add_argument("--metric", default="settling", choices=["settling", "rms"])
    args = parser.parse_args()
    names = [n for n in args.controllers.split(",") if n]
    if not names or any(n not in ("pid", "mbl", "mbnl", "miac") for n in names):
        sys.stderr.write("bench_surge_gains: --controllers: a list of pid, mbl, mbnl, miac\n")
        sys.exit(2)
    grid = [(kd, kp, ki) for kd in numbers(args.kd, "--kd") for kp in numbers(args.kp, "--kp")
            for ki in numbers(args.ki, "--ki")]
    grid = [TABLE_4_2] + [g for g in grid if g != TABLE_4_2]

    floquet = compare(args.aqua, args.maneuver, "floquet", None)["floquet"]
    print(f"{args.maneuver}; floquet (no PID part): {cell(floquet, None, args.metric)}")
    header = " | ".join(names)
    print(f"| K_d, K_p, K_I (x) | {header} | thesis order |")
    print("|---|" + "---:|" * len(names) + "---|")
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for i, (kd, kp, ki) in enumerate(grid):
            path = os.path.join(folder, f"gains-{i}.yaml")
            with open(path, "w") as f:
                f.write(f"format: aqua-pid-gains/1\nKd: {{x: {kd}}}\nKp: {{x: {kp}}}\n"
                        f"KI: {{x: {ki}}}\n")
            runs = compare(args.aqua, args.maneuver, ",".join(names), path)
            rows.append(((kd, kp, ki), runs))
            reference = rows[0][1]
            cells = " | ".join(cell(runs.get(n), reference.get(n), args.metric) for n in names)
            print(f"| {kd:g}, {kp:g}, {ki:g} | {cells} | {thesis_order(runs, floquet)} |",
                  flush=True)
            sys.stderr.write(f"bench_surge_gains: {i + 1} of {len(grid)} gain sets\n")

    orders = [thesis_order(runs, floquet) for _, runs in rows]
    if "-" not in orders:
        print(f"\nthe thesis's order holds at {orders.count('yes')} of {len(rows)} gain sets")
    if "pid" not in names:
        return 0
    if args.metric == "rms":
        tuned = [(runs["pid"]["rms_error"], gains, runs) for gains, runs in rows
                 if not failed(runs["pid"])]
        label = "smallest PID RMS error"
    else:
        tuned = [(runs["pid"]["settling_time"], gains, runs) for gains, runs in rows
                 if settled(runs["pid"]) and runs["pid"]["overshoot"] <= 5.0]
        label = "fastest PID with <= 5 % overshoot"
    if tuned:
        _, gains, runs = min(tuned, key=lambda t: t[0])
        print(f"{label}: K_d, K_p, K_I = {gains[0]:g}, {gains[1]:g}, {gains[2]:g}: " +
              ", ".join(f"{n} {cell(runs.get(n), None, args.metric)}" for n in names) +
              f"; thesis order: {thesis_order(runs, floquet)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
