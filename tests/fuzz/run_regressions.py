#!/usr/bin/python3
"""Runs the inputs the fuzzers once failed on (tests/data/fuzz_regressions/<case>/): each folder
holds the input files, ARGS (the program, floquet or aqua, then one argument per line), OUTPUTS
(the output files the command names) and EXPECT (the exit code now expected); a FIFO named
fifo.mtx is made in each, as the model fuzzer does. The contract is
that of fuzz_inputs.py: exit 0, 1 or 2 in time, no signal, no sanitizer report, no output left on
failure; and the exit code is the expected one."""

import argparse
import os
import shutil
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fuzz_inputs  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--floquet", required=True)
    parser.add_argument("--aqua", required=True)
    parser.add_argument("--folder", required=True)
    parser.add_argument("--timeout", type=float, default=60.0)
    args = parser.parse_args()
    programs = {"floquet": str(Path(args.floquet).resolve()), "aqua": str(Path(args.aqua).resolve())}
    cases = sorted(p for p in Path(args.folder).iterdir() if (p / "ARGS").is_file())
    failed = 0
    with tempfile.TemporaryDirectory(prefix="fuzz-regressions-") as root:
        for source in cases:
            folder = Path(root) / source.name
            shutil.copytree(source, folder)
            words = (source / "ARGS").read_text().splitlines()
            outputs = [w for w in (source / "OUTPUTS").read_text().splitlines() if w]
            for name in ("ARGS", "OUTPUTS", "EXPECT", "README", "COMMAND"):
                (folder / name).unlink(missing_ok=True)
            os.mkfifo(folder / "fifo.mtx")  # as in every fuzzed model case
            case = fuzz_inputs.Case(folder, [programs[words[0]]] + words[1:], outputs, source.name)
            result = fuzz_inputs.run_case(case, args.timeout)
            expected = int((source / "EXPECT").read_text().split()[0])
            problem = result.problem
            if not problem and result.returncode != expected:
                problem = f"exit {result.returncode}, expected {expected}"
            print(f"{source.name}: {problem or 'ok'} (exit {result.returncode})")
            if problem:
                failed += 1
                print("  " + result.stderr.strip()[-2000:])
    print(f"{len(cases)} regression cases, {failed} failing")
    return 1 if failed or not cases else 0


if __name__ == "__main__":
    sys.exit(main())
