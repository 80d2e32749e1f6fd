#!/usr/bin/python3
"""Runs one libFuzzer target (tests/fuzz/libfuzzer_parsers.cpp) for a fixed number of runs from a
fixed seed, on a scratch copy of its seed corpus (libFuzzer adds to the corpus it is given).
A finding (crash, sanitizer report, timeout, out-of-memory) is written to --artifacts and fails
the test. Usage: run_libfuzzer.py TARGET --seeds FILE_OR_GLOB... --runs N [--artifacts DIR]"""

import argparse
import glob
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("target")
    parser.add_argument("--seeds", nargs="+", required=True, help="files or glob patterns")
    parser.add_argument("--runs", type=int, default=5000)
    parser.add_argument("--seed", type=int, default=19)
    parser.add_argument("--artifacts", default=None)
    args = parser.parse_args()
    artifacts = Path(args.artifacts or tempfile.mkdtemp(prefix="libfuzzer-findings-"))
    artifacts.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="libfuzzer-corpus-") as corpus:
        count = 0
        for pattern in args.seeds:
            for path in sorted(glob.glob(pattern)):
                shutil.copy(path, Path(corpus) / f"seed{count:03d}-{Path(path).name}")
                count += 1
        command = [args.target, f"-runs={args.runs}", f"-seed={args.seed}", "-timeout=10",
                   "-rss_limit_mb=2048", "-max_len=8192", "-print_final_stats=1",
                   f"-artifact_prefix={artifacts}/", corpus]
        p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        log = p.stdout.decode("utf-8", "replace")
        stats = [line for line in log.splitlines() if line.startswith(("stat::", "Done"))]
        print(f"{Path(args.target).name}: {count} seeds, exit {p.returncode}")
        print("\n".join(stats))
        if p.returncode != 0:
            print(log[-6000:])
            print(f"findings in {artifacts}")
    return 0 if p.returncode == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
