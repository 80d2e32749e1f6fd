#!/usr/bin/python3
"""Mutation fuzzer of the floquet and aqua programs' inputs (issue 19; run by ctest, label fuzz).

Each target takes seed inputs (the shipped examples and tests/data/fuzz_seeds), mutates them with a
fixed-seed random generator, runs one command on each case and checks the contract of the
programs: the exit code is 0, 1 or 2 within a time bound; never a signal, a hang or a sanitizer
report; and on an exit other than 0 no output file is left (nor a temporary one).

Standard library only. Deterministic: the same --seed and --cases give the same cases.
A failing case is copied to --save-dir (default: the work folder's failures/) with the command
line, so that it can be filed as a regression file under tests/data/fuzz_regressions/.

Usage: fuzz_inputs.py --floquet BIN --aqua BIN --source-dir REPO [--target NAME] [--cases N]
"""

import argparse
import concurrent.futures
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SANITIZER_MARKS = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:",
                   "ERROR: ThreadSanitizer", "WARNING: ThreadSanitizer", "SUMMARY: UndefinedBehavior")

# Tokens that a mutation may put in place of a word: numbers at the edges of their types, YAML
# syntax, names of the formats' keys, devices and expressions muParser must reject cleanly.
NUMBERS = ["0", "-0", "1", "-1", "2", "1e308", "-1e308", "1e-308", "4.9e-324", "1e400", "nan",
           ".nan", ".inf", "-.inf", "2147483648", "-2147483649", "9223372036854775808", "0x10",
           "1e9", "3.5", "1_000", "+1", "00", "1e", "--1"]
SYNTAX = ["[", "]", "{", "}", ":", ": ", "- ", ",", "&a ", "*a", "!!str ", "!!binary ", "!foo ",
          "? ", "|", ">", "\"", "'", "#", "\t", "\n", "~", "null", "<<: *a", "%YAML 1.2\n", "---\n",
          "...\n", "\\u0000", "\x00", "\xff", "é"]
KEYS = ["format", "period", "omega", "states", "inputs", "outputs", "A", "B", "C", "constant",
        "harmonics", "order", "cos", "sin", "samples", "interpolation", "parameters", "cost", "Q",
        "R", "matrix-market", "equations", "guess", "nominal", "drift", "name", "body", "paddles"]
EXPRESSIONS = ["1/0", "sqrt(-1)", "q^q^q^q", "(((((((((((1)))))))))))", "sin(", "a+", "q*1e308*1e308",
               "ln(0)", "_", "x,y", "rnd()", "sum()", "1?2:3", "q=3", "\"q\""]
REFERENCES = ["{matrix-market: /dev/zero}", "{matrix-market: /dev/null}", "{matrix-market: .}",
              "{matrix-market: /proc/self/status}", "{matrix-market: A0.mtx}",
              "{matrix-market: B.mtx}", "{matrix-market: Q.mtx}", "{matrix-market: ''}",
              "{matrix-market: /dev/stdin}"]
MTX_LINES = ["%%MatrixMarket matrix coordinate real general", "%%MatrixMarket matrix array real "
             "general", "%%MatrixMarket matrix coordinate pattern symmetric", "100000 100000 1",
             "2 2 1000000000", "1 1 1e999", "0 0 1", "-1 2 3", "2 2", "99999 1 0.5", "1 1"]


def mutate_text(rng, text, extra_tokens):
    """One to four random edits of a text: a token replaced, a line deleted or duplicated, bytes
    flipped, a deep nesting, a long run."""
    for _ in range(rng.randint(1, 4)):
        text = rng.choice(EDITS)(rng, text, extra_tokens)
    return text


def edit_token(rng, text, extra):
    words = [i for i in range(len(text)) if (i == 0 or not text[i - 1].isalnum()) and
             text[i].isalnum()]
    if not words:
        return text + rng.choice(NUMBERS)
    start = rng.choice(words)
    end = start
    while end < len(text) and (text[end].isalnum() or text[end] in "._-+"):
        end += 1
    pool = rng.choice([NUMBERS, SYNTAX, KEYS, EXPRESSIONS, extra or NUMBERS])
    return text[:start] + rng.choice(pool) + text[end:]


def edit_line(rng, text, _extra):
    lines = text.split("\n")
    i = rng.randrange(len(lines))
    choice = rng.randrange(4)
    if choice == 0:
        del lines[i]
    elif choice == 1:
        lines.insert(i, lines[rng.randrange(len(lines))])
    elif choice == 2:
        j = rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
    else:
        lines[i] = " " * rng.randint(1, 8) + lines[i]
    return "\n".join(lines)


def edit_bytes(rng, text, _extra):
    if not text:
        return chr(rng.randrange(256))
    i = rng.randrange(len(text))
    choice = rng.randrange(3)
    if choice == 0:
        return text[:i] + chr(rng.randrange(1, 256)) + text[i + 1:]
    if choice == 1:
        return text[:i] + text[i + rng.randint(1, 40):]
    return text[:i] + rng.choice(SYNTAX) + text[i:]


def edit_extreme(rng, text, _extra):
    """Deep nesting, long lines, long expressions, many entries, truncation."""
    i = rng.randrange(len(text) + 1)
    depth = rng.choice([50, 200, 1000, 3000])
    choice = rng.randrange(6)
    if choice == 0:
        piece = "[" * depth + "1" + "]" * depth
    elif choice == 1:
        piece = "\"" + "(" * depth + "q" + ")" * depth + "\""
    elif choice == 2:
        piece = "\"" + "+".join(["q"] * depth * 4) + "\""
    elif choice == 3:
        piece = "\n".join(" " * k + "- " for k in range(0, min(depth, 400), 2))
    elif choice == 4:
        piece = ", ".join(["1"] * depth * 10)
    else:
        return text[:i]
    return text[:i] + piece + text[i:]


REFERENCE_TARGETS = ["/dev/zero", "/dev/stdin", "/dev/full", ".", "..", "/proc/self/status",
                     "fifo.mtx", "missing.mtx", "A0.mtx", "B.mtx", "Q.mtx", "model.yaml", "''"]
MATRIX_LINE = re.compile(r"^(\s*(?:- )?(?:A|B|C|Q|R|constant|cos|sin):\s*)(\[.*|\{.*)$", re.M)


def edit_reference(rng, text, _extra):
    """A Matrix Market reference pointed elsewhere (a device, a FIFO, a folder, the model
    itself), or a nested-list matrix replaced by a reference."""
    target = rng.choice(REFERENCE_TARGETS)
    places = [m.start(1) for m in re.finditer(r"matrix-market:\s*(\S+?)\s*\}", text)]
    if places and rng.random() < 0.5:
        i = rng.choice(places)
        end = text.index("}", i)
        return text[:i] + target + text[end:]
    lines = list(MATRIX_LINE.finditer(text))
    if not lines:
        return text
    m = rng.choice(lines)
    return text[:m.start(2)] + "{matrix-market: " + target + "}" + text[m.end(2):]


EDITS = [edit_token, edit_token, edit_line, edit_bytes, edit_extreme]


class Case:
    def __init__(self, folder, argv, outputs, label):
        self.folder, self.argv, self.outputs, self.label = folder, argv, outputs, label


class Result:
    def __init__(self, case, problem, returncode, elapsed, stderr):
        self.case, self.problem, self.returncode = case, problem, returncode
        self.elapsed, self.stderr = elapsed, stderr


def run_case(case, timeout):
    before = set(os.listdir(case.folder))
    start = time.monotonic()
    try:
        p = subprocess.run(case.argv, cwd=case.folder, stdin=subprocess.DEVNULL,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=timeout,
                           env=dict(os.environ, LC_ALL="C", OMP_NUM_THREADS="1",
                                    OPENBLAS_NUM_THREADS="1"))
    except subprocess.TimeoutExpired:
        return Result(case, f"no exit within {timeout} s", None, timeout, "")
    elapsed = time.monotonic() - start
    stderr = p.stderr.decode("utf-8", "replace")
    code = p.returncode
    if code < 0:
        return Result(case, f"killed by signal {-code}", code, elapsed, stderr)
    if code not in (0, 1, 2):
        return Result(case, f"exit code {code}", code, elapsed, stderr)
    if any(mark in stderr for mark in SANITIZER_MARKS):
        return Result(case, "sanitizer report", code, elapsed, stderr)
    if code != 0:
        created = set(os.listdir(case.folder)) - before
        left = sorted(created | {o for o in case.outputs if o in before})
        if left:
            return Result(case, f"exit {code} left output {left}", code, elapsed, stderr)
    return Result(case, None, code, elapsed, stderr)


# ---- targets: each yields Case objects from a random generator -----------------------------

def write_case(root, index, files):
    folder = Path(root) / f"case{index:05d}"
    folder.mkdir()
    for name, text in files.items():
        (folder / name).write_bytes(text.encode("utf-8", "surrogateescape"))
    return folder


def seed_texts(paths):
    return [(p, p.read_text(encoding="utf-8")) for p in paths]


def model_cases(rng, args, root, count):
    src = Path(args.source_dir)
    seeds = sorted((src / "examples/models").glob("*.yaml")) + \
        sorted((src / "tests/data/fuzz_seeds").glob("*.yaml"))
    mtx = {p.name: p.read_text() for p in sorted((src / "tests/data/fuzz_seeds").glob("*.mtx"))}
    texts = seed_texts(seeds)
    commands = [["exponents", "model.yaml", "--steps", "32", "--json"],
                ["exponents", "model.yaml", "--steps", "32", "--set", "q=0.7"],
                ["lqr", "model.yaml", "--out", "gain.csv", "--phases", "8", "--steps", "32"],
                ["factors", "model.yaml", "--out", "out.json", "--steps", "32", "--grid", "8"],
                ["h2norm", "model.yaml"]]
    for index in range(count):
        path, text = rng.choice(texts)
        files = dict(mtx)
        if rng.random() < 0.25:  # mutate a referenced Matrix Market file instead
            name = rng.choice(sorted(mtx))
            files[name] = mutate_text(rng, mtx[name], MTX_LINES)
        elif rng.random() < 0.25:
            text = edit_reference(rng, text, None)
        else:
            text = mutate_text(rng, text, REFERENCES)
        files["model.yaml"] = text
        command = rng.choice(commands)
        outputs = [command[i + 1] for i, a in enumerate(command) if a == "--out"]
        if command[0] == "lqr":
            outputs.append("gain.json")
        folder = write_case(root, index, files)
        os.mkfifo(folder / "fifo.mtx")  # a reference to it must not block
        yield Case(folder, [args.floquet] + command, outputs,
                   f"model from {path.name}: {' '.join(command)}")


def nonlinear_cases(rng, args, root, count):
    src = Path(args.source_dir)
    texts = seed_texts(sorted((src / "examples/nonlinear").glob("*.yaml")))
    for index in range(count):
        path, text = rng.choice(texts)
        files = {"model.yaml": mutate_text(rng, text, EXPRESSIONS)}
        command = ["linearize", "model.yaml", "--out", "lin.yaml", "--phases", "16",
                   "--harmonics", "4"]
        yield Case(write_case(root, index, files), [args.floquet] + command, ["lin.yaml"],
                   f"nonlinear from {path.name}")


def vehicle_cases(rng, args, root, count):
    src = Path(args.source_dir)
    path = src / "examples/vehicle/aqua.yaml"
    text = path.read_text()
    reference = (src / "examples/references/surge-ramp.csv").read_text()
    commands = [["thrust", "--params", "aqua.yaml", "--amplitude-deg", "60", "--period", "0.5"],
                ["simulate", "--params", "aqua.yaml", "--amplitude-deg", "40", "--period", "0.5",
                 "--duration", "0.5", "--out", "run.csv"],
                ["control", "--params", "aqua.yaml", "--controller", "pid", "--ideal-force",
                 "--reference", "ref.csv", "--duration", "0.3", "--out", "run.csv"]]
    for index in range(count):
        files = {"aqua.yaml": text, "ref.csv": reference}
        command = rng.choice(commands)
        if command[0] == "control" and rng.random() < 0.5:
            files["ref.csv"] = mutate_text(rng, reference, NUMBERS)
        else:
            files["aqua.yaml"] = mutate_text(rng, text, NUMBERS)
        outputs = [command[i + 1] for i, a in enumerate(command) if a == "--out"]
        yield Case(write_case(root, index, files), [args.aqua] + command, outputs,
                   f"vehicle: {' '.join(command)}")


# Command lines that work, whose words the argument fuzzer drops, repeats, swaps and replaces.
ARGUMENT_SEEDS = [
    ["floquet", "exponents", "M", "--steps", "64", "--method", "magnus4"],
    ["floquet", "exponents", "M", "--tol", "1e-6", "--max-steps", "4096", "--json"],
    ["floquet", "factors", "M", "--out", "f.json", "--grid", "16", "--harmonics", "4"],
    ["floquet", "place", "M", "--exponents", "-1,-2", "--out", "g.csv", "--phases", "16"],
    ["floquet", "lqr", "L", "--out", "g.csv", "--phases", "16"],
    ["floquet", "lyapunov", "M", "--out", "x.json"],
    ["floquet", "h2norm", "M", "--json"],
    ["floquet", "chart", "P", "--vary", "a=0:2:3", "--vary", "q=0:1:3", "--out", "c.csv"],
    ["floquet", "linearize", "N", "--out", "l.yaml", "--phases", "16", "--harmonics", "4"],
    ["aqua", "thrust", "--amplitude-deg", "60", "--period", "0.5", "--speed", "0.2"],
    ["aqua", "simulate", "--duration", "0.5", "--out", "s.csv", "--amplitude-deg", "40",
     "--period", "0.5"],
    ["aqua", "simulate", "--force", "1,0,0,0,0,0", "--duration", "0.5", "--out", "s.csv"],
    ["aqua", "validate", "--help"],
    ["aqua", "control", "--controller", "pid", "--maneuver", "surge-step", "--duration", "0.3",
     "--ideal-force", "--out", "c.csv"],
]
ARGUMENT_WORDS = ["--steps", "--tol", "--out", "--json", "--set", "q=1", "a=", "=", "--method",
                  "npass", "pim", "--phases", "--grid", "--harmonics", "--threads", "0", "-1",
                  "1e400", "-1e400", "nan", "inf", "abc", "", "-", "--", "-h", "--help",
                  "--version", "1,2,,3", ",", "/dev/full", "/dev/zero", ".", "M", "N", "L", "P",
                  "x" * 5000, "--vary", "a=2:0:3", "q=0:1:0", "--exponents", "-1", "1e-300",
                  "--speed", "--period", "0.000001", "--duration", "--amplitude-deg", "720",
                  "--params", "--reference", "--maneuver", "--controller", "pid,mbl", "é", "\x01"]
# Values a word may not take: they make the programs run long on purpose (caps are issue 16).
SLOW_WORDS = {"--duration", "--steps", "--max-steps", "--phases", "--grid", "--harmonics"}
ARGUMENT_FILES = {"M": "examples/models/damped-mathieu.yaml",
                  "L": "examples/models/johansson-lqr.yaml",
                  "P": "examples/models/mathieu-chart.yaml",
                  "N": "examples/nonlinear/forced-duffing.yaml"}


def argument_cases(rng, args, root, count):
    src = Path(args.source_dir)
    files = {name: (src / path).read_text() for name, path in ARGUMENT_FILES.items()}
    for index in range(count):
        words = list(rng.choice(ARGUMENT_SEEDS))
        for _ in range(rng.randint(1, 3)):
            i = rng.randrange(1, len(words) + 1)
            choice = rng.randrange(4)
            if choice == 0 and len(words) > 2:
                del words[min(i, len(words) - 1)]
            elif choice == 1:
                words.insert(i, rng.choice(ARGUMENT_WORDS))
            elif choice == 2 and len(words) > 2:
                j = rng.randrange(1, len(words))
                k = min(i, len(words) - 1)
                words[j], words[k] = words[k], words[j]
            else:
                words.insert(i, rng.choice(ARGUMENT_WORDS))
        bounded = [w if k == 0 or words[k - 1] not in SLOW_WORDS or not w.isdigit() or
                   int(w) <= 4096 else "64" for k, w in enumerate(words)]
        program = args.floquet if bounded[0] == "floquet" else args.aqua
        outputs = [w for w in bounded if w.endswith((".csv", ".json", ".yaml", ".png"))]
        yield Case(write_case(root, index, files), [program] + bounded[1:], outputs,
                   f"arguments: {' '.join(bounded)}")


TARGETS = {"model": model_cases, "nonlinear": nonlinear_cases, "vehicle": vehicle_cases,
           "arguments": argument_cases}


def save_failure(result, save_dir, target):
    folder = Path(save_dir) / f"{target}-{result.case.folder.name}"
    if folder.exists():
        shutil.rmtree(folder)
    # Only the regular files: the FIFO every model case has is made again by the replay.
    shutil.copytree(result.case.folder, folder, ignore=lambda d, names: [
        n for n in names if not (Path(d) / n).is_file() and not (Path(d) / n).is_dir()])
    (folder / "COMMAND").write_text(" ".join(result.case.argv) + "\n" + result.problem + "\n" +
                                    result.stderr[-4000:])
    # The form run_regressions.py reads: the program's name, then one argument per line.
    argv = [Path(result.case.argv[0]).name] + result.case.argv[1:]
    (folder / "ARGS").write_text("\n".join(argv) + "\n")
    (folder / "OUTPUTS").write_text("\n".join(result.case.outputs) + "\n")
    return folder


def run_target(name, args, save_dir):
    rng = random.Random(f"{args.seed}:{name}")
    codes = {0: 0, 1: 0, 2: 0}
    failures = []
    slowest = 0.0
    with tempfile.TemporaryDirectory(prefix=f"fuzz-{name}-") as root:
        cases = list(TARGETS[name](rng, args, root, args.cases))
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            for result in pool.map(lambda c: run_case(c, args.timeout), cases):
                slowest = max(slowest, result.elapsed)
                if result.problem:
                    failures.append((result, save_failure(result, save_dir, name)))
                else:
                    codes[result.returncode] += 1
    print(f"{name}: {len(cases)} cases, exit 0/1/2: {codes[0]}/{codes[1]}/{codes[2]}, "
          f"failures: {len(failures)}, slowest {slowest:.2f} s")
    for result, folder in failures[:10]:
        print(f"  FAIL {result.problem}: {result.case.label}\n    saved in {folder}\n    "
              + result.stderr.strip().replace("\n", "\n    ")[-1500:])
    return len(failures)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--floquet", required=True)
    parser.add_argument("--aqua", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--target", choices=sorted(TARGETS), action="append")
    parser.add_argument("--cases", type=int, default=200, help="cases per target")
    parser.add_argument("--seed", type=int, default=19)
    parser.add_argument("--timeout", type=float, default=20.0, help="seconds per case")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--save-dir", default=None)
    args = parser.parse_args()
    args.floquet, args.aqua = os.path.abspath(args.floquet), os.path.abspath(args.aqua)
    save_dir = args.save_dir or tempfile.mkdtemp(prefix="fuzz-failures-")
    failed = sum(run_target(name, args, save_dir) for name in (args.target or sorted(TARGETS)))
    if failed:
        print(f"{failed} failing cases saved under {save_dir}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
