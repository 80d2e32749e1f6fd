#!/usr/bin/python3
"""What the programs load, against issue 16 item 14 (docs/packaging.md, "Start-up"):

- at start (ldd): no BLAS/LAPACK library and no Fortran runtime (the LAPACK routines are in the
  plugin floquet_lapack.so, opened on first use), no Open MPI (a plugin loaded under mpirun only);
  with --static-runtime, `floquet` loads no shared C++ runtime, libgcc_s, yaml-cpp, muParser or
  libgomp
  (muParser is in the plugin floquet_expressions.so), nor does its LAPACK plugin load libstdc++;
- the plugin itself: at most one BLAS/LAPACK library (none when OpenBLAS is linked into it);
- at run time (LD_DEBUG=files): `--help` opens no plugin; a model whose exponents need the periodic
  Schur form opens the LAPACK plugin once and succeeds, and opens no expression plugin; a model
  with expressions (--expression-model) opens the expression plugin once and succeeds;
- a program copied away from its plugins fails on such a model with one line naming the plugin,
  exit 1, and nothing on stdout; on the expression model likewise, naming the expression plugin.

    check_loaded_libraries.py --plugin PLUGIN --model MODEL [--expression-model MODEL
                              --static-runtime] FLOQUET AQUA

Prints what it found and exits 1 naming each failed check."""
import argparse
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

BLAS_LAPACK = re.compile(r"^lib(open)?blas|^liblapack|^libtmglib|^libmkl|^libblis|^libatlas")
FORTRAN = re.compile(r"^libgfortran|^libquadmath")
MPI = re.compile(r"^libmpi|^libopen-rte|^libopen-pal")
CXX_RUNTIME = re.compile(r"^libstdc\+\+|^libgcc_s|^libyaml-cpp|^libmuparser|^libgomp")
PLUGIN_NAME = "floquet_lapack.so"
EXPRESSION_PLUGIN_NAME = "floquet_expressions.so"


def loaded(binary):
    text = subprocess.run(["ldd", binary], check=True, capture_output=True, text=True).stdout
    return [line.split()[0] for line in text.splitlines() if "=>" in line]


def opened_at_run_time(command):
    """(exit code, stdout, the files the dynamic loader opened after start)."""
    env = dict(os.environ, LD_DEBUG="files")
    run = subprocess.run(command, capture_output=True, text=True, env=env)
    opened = re.findall(r"file=(\S+) \[\d+\];\s+dynamically loaded by", run.stderr)
    return run.returncode, run.stdout, opened


class Checks:
    def __init__(self):
        self.failures = []

    def expect(self, ok, what):
        print(f"  {'ok' if ok else 'FAILED'}: {what}")
        if not ok:
            self.failures.append(what)


def check_start(checks, program, static_runtime=False):
    names = loaded(program)
    print(f"{program}: {len(names)} libraries at start")
    patterns = [(BLAS_LAPACK, "BLAS/LAPACK"), (FORTRAN, "Fortran runtime"), (MPI, "MPI")]
    if static_runtime:
        patterns.append((CXX_RUNTIME,
                         "shared C++ runtime, libgcc_s, yaml-cpp, muParser or libgomp"))
    for pattern, what in patterns:
        found = [n for n in names if pattern.search(n)]
        checks.expect(not found, f"no {what} library at start ({', '.join(found) or 'none'})")
    code, _, opened = opened_at_run_time([program, "--help"])
    checks.expect(code == 0 and not opened, f"--help opens no plugin ({', '.join(opened) or 'none'})")


def check_plugin(checks, plugin, static_runtime=False):
    names = loaded(plugin)
    blas = [n for n in names if BLAS_LAPACK.search(n)]
    print(f"{plugin}: {len(names)} libraries; BLAS/LAPACK: {', '.join(blas) or 'linked in'}")
    checks.expect(len(blas) <= 1, "the plugin loads at most one BLAS/LAPACK library")
    if static_runtime:
        cxx = [n for n in names if n.startswith("libstdc++")]
        checks.expect(not cxx,
                      f"the plugin loads no shared C++ runtime ({', '.join(cxx) or 'none'})")


def check_lazy_load(checks, floquet, model):
    code, out, opened = opened_at_run_time([floquet, "exponents", model, "--json"])
    plugins = [f for f in opened if f.endswith(PLUGIN_NAME)]
    expressions = [f for f in opened if f.endswith(EXPRESSION_PLUGIN_NAME)]
    checks.expect(code == 0 and '"exponents"' in out, f"floquet exponents {model} succeeds")
    checks.expect(len(plugins) == 1, f"the run opens the LAPACK plugin once ({len(plugins)})")
    checks.expect(not expressions, "a model without expressions opens no expression plugin")


def check_expression_load(checks, floquet, model):
    code, out, opened = opened_at_run_time([floquet, "exponents", model, "--json"])
    expressions = [f for f in opened if f.endswith(EXPRESSION_PLUGIN_NAME)]
    checks.expect(code == 0 and '"exponents"' in out, f"floquet exponents {model} succeeds")
    checks.expect(len(expressions) == 1,
                  f"a model with expressions opens the expression plugin once ({len(expressions)})")


def check_missing_plugin(checks, floquet, model, plugin_name):
    with tempfile.TemporaryDirectory() as folder:
        lone = pathlib.Path(folder) / "bin" / "floquet"
        lone.parent.mkdir()
        shutil.copy2(floquet, lone)
        run = subprocess.run([str(lone), "exponents", model], capture_output=True, text=True)
        lines = run.stderr.splitlines()
        print(f"without its plugins, on {model}: exit {run.returncode}, stderr {lines}")
        checks.expect(run.returncode == 1, f"exit 1 without {plugin_name}")
        checks.expect(run.stdout == "", f"no output without {plugin_name}")
        checks.expect(len(lines) == 1 and lines[0].startswith("floquet: error: incomplete installation")
                      and plugin_name in lines[0], f"one line naming {plugin_name}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--model", required=True, help="a model whose exponents need LAPACK")
    parser.add_argument("--expression-model", help="a model whose matrices hold expressions")
    parser.add_argument("--static-runtime", action="store_true",
                        help="floquet was linked with the static C++ runtime")
    parser.add_argument("floquet")
    parser.add_argument("aqua")
    args = parser.parse_args()
    checks = Checks()
    check_start(checks, args.floquet, args.static_runtime)
    check_start(checks, args.aqua)
    check_plugin(checks, args.plugin, args.static_runtime)
    check_lazy_load(checks, args.floquet, args.model)
    if args.expression_model:
        check_expression_load(checks, args.floquet, args.expression_model)
    check_missing_plugin(checks, args.floquet, args.model, PLUGIN_NAME)
    if args.expression_model:
        check_missing_plugin(checks, args.floquet, args.expression_model, EXPRESSION_PLUGIN_NAME)
    for failure in checks.failures:
        print(f"check_loaded_libraries: FAILED: {failure}", file=sys.stderr)
    return 1 if checks.failures else 0


if __name__ == "__main__":
    sys.exit(main())
