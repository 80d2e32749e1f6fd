#!/usr/bin/python3
"""Whole-process timing (issue 16 item 14): `floquet exponents MODEL` as a user runs it, start-up,
file reading and output included, against the whole scipy baseline process
(`/usr/bin/python3 tools/bench/scipy_npass.py`, interpreter start and imports included, without
the OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE settings that slow numpy), measured in the same run
with the two interleaved; also `floquet --help` and `aqua --help` alone. The floquet programs run
in the caller's environment (note: without OPENBLAS_CORETYPE, OpenBLAS detects the CPU at every
start, which costs a virtual machine several milliseconds).

    tools/bench/bench_process.py [--bin build/bin] [--model MODEL.yaml] [--runs 40]

Prints the median and the fastest wall time and the median CPU time (user + system, of the child
process) of each, the ratio scipy / floquet of the medians and of the fastest runs, and checks that
both found the same exponents."""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import yaml

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def run(command):
    """(wall seconds, CPU seconds, stdout) of one run of `command`."""
    start = time.perf_counter()
    child = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    out = child.stdout.read()
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode != 0:
        sys.exit(f"bench_process: {' '.join(command)} failed (exit {child.returncode})")
    return wall, usage.ru_utime + usage.ru_stime, out


def scipy_model(model_path, folder):
    """The JSON model scipy_npass.py reads (period, constant, harmonics of A)."""
    model = yaml.safe_load(model_path.read_text())
    period = model["period"] if "period" in model else 2 * 3.141592653589793 / model["omega"]
    data = {"period": period, "constant": model["A"]["constant"],
            "harmonics": model["A"].get("harmonics", [])}
    path = pathlib.Path(folder) / "model.json"
    path.write_text(json.dumps(data))
    return path


def summary(times):
    walls, cpus = [w for w, _ in times], [c for _, c in times]
    return statistics.median(walls), min(walls), statistics.median(cpus)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin", default=str(ROOT / "build" / "bin"))
    parser.add_argument("--model", default=str(ROOT / "examples/models/synthetic-12-state.yaml"))
    parser.add_argument("--runs", type=int, default=40)
    args = parser.parse_args()
    floquet, aqua = str(pathlib.Path(args.bin) / "floquet"), str(pathlib.Path(args.bin) / "aqua")
    model = pathlib.Path(args.model)
    with tempfile.TemporaryDirectory() as folder:
        commands = {
            "floquet exponents": [floquet, "exponents", str(model), "--json"],
            # As in bench_monodromy: the OPENBLAS_* settings of the development machine slow
            # numpy, so the baseline runs without them (its best conditions).
            "scipy n-pass": ["env", "-u", "OPENBLAS_CORETYPE", "-u", "OPENBLAS_L2_SIZE",
                             "/usr/bin/python3", str(HERE / "scipy_npass.py"),
                             str(scipy_model(model, folder)), "1"],
            "floquet --help": [floquet, "--help"],
            "aqua --help": [aqua, "--help"],
        }
        times = {name: [] for name in commands}
        outputs = {}
        for name, command in commands.items():  # warm-up (page cache), and the outputs
            outputs[name] = run(command)[2]
        for _ in range(args.runs):  # interleaved, so that load changes hit all alike
            for name, command in commands.items():
                times[name].append(run(command)[:2])
    def spectrum(name):
        values = [complex(*z) for z in json.loads(outputs[name])["exponents"]]
        return sorted(values, key=lambda z: (z.real, z.imag))

    ours, theirs = spectrum("floquet exponents"), spectrum("scipy n-pass")
    difference = max(abs(a - b) for a, b in zip(ours, theirs))
    print(f"model: {model.name}, {args.runs} interleaved runs of each whole process")
    print(f"{'process':<20} {'median wall (ms)':>17} {'fastest (ms)':>13} {'median CPU (ms)':>16}")
    for name in commands:
        median, fastest, cpu = summary(times[name])
        print(f"{name:<20} {median * 1e3:17.2f} {fastest * 1e3:13.2f} {cpu * 1e3:16.2f}")
    f_median, f_fastest, _ = summary(times["floquet exponents"])
    s_median, s_fastest, _ = summary(times["scipy n-pass"])
    print(f"ratio scipy / floquet, whole process: {s_median / f_median:.1f}x (medians), "
          f"{s_fastest / f_fastest:.1f}x (fastest runs)")
    print(f"largest exponent difference floquet vs scipy: {difference:.1e} 1/s")
    return 0 if difference < 1e-6 else 1


if __name__ == "__main__":
    sys.exit(main())
