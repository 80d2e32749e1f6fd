#!/usr/bin/env bash
# CI (scripts/check.sh, after the test suite): installs the build to a temporary prefix, then
#  - checks what was installed (the programs, the plot scripts, the CMake package; no private
#    headers, no tests or benchmarks),
#  - builds examples/consumer/ out of tree against it with find_package(floquet) and checks its
#    exponents of examples/models/markus-yamabe.yaml against the exact +1/2 and -1,
#  - runs the installed floquet with --plot (when matplotlib is installed), which must find its
#    script under PREFIX/share/floquet/plot/,
#  - imports the installed Python module, when it was built, and checks the same exponents.
#   scripts/check_install.sh [BUILD_DIR]     (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "check_install: FAILED: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$work/install.log" || fail "cmake --install (see above)"
for f in bin/floquet bin/aqua lib/floquet/floquet_lapack.so lib/floquet/floquet_expressions.so \
  lib/libfloquet_periodic.a lib/cmake/floquet/floquetConfig.cmake \
  lib/cmake/floquet/floquetConfigVersion.cmake lib/cmake/floquet/floquetTargets.cmake \
  include/floquet/exponents.hpp include/floquet/linalg/expm.hpp include/aqua/params.hpp \
  share/floquet/plot/plot_multipliers.py; do
  [ -e "$prefix/$f" ] || fail "$f was not installed"
done
for f in include/floquet/internal bin/test_cli bin/bench_monodromy bin/make_synthetic_models; do
  [ ! -e "$prefix/$f" ] || fail "$f must not be installed"
done

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
generator=()
if command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake -S examples/consumer -B "$work/consumer" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" "${launcher[@]}" >"$work/configure.log" ||
  { cat "$work/configure.log"; fail "configuring examples/consumer"; }
cmake --build "$work/consumer" -j2 >"$work/build.log" ||
  { cat "$work/build.log"; fail "building examples/consumer"; }

# The first two lines are "real imaginary" of the exponents, largest real part first.
check_markus_yamabe() {  # $1: the output to check, $2: who made it
  echo "$1" | /usr/bin/python3 -c '
import sys
rows = [line.split() for line in sys.stdin.read().splitlines()[:2]]
got = [complex(float(r[0]), float(r[1])) for r in rows]
exact = [0.5, -1.0]
error = max(abs(g - e) for g, e in zip(got, exact))
print(f"{sys.argv[1]}: exponents {got[0].real:.12g}, {got[1].real:.12g} (exact 0.5, -1; error {error:.1e})")
sys.exit(0 if error < 1e-9 else 1)' "$2" || fail "$2: wrong exponents"
}
model=examples/models/markus-yamabe.yaml
check_markus_yamabe "$("$work/consumer/model_exponents" "$model")" "consumer model_exponents"
mass=$("$work/consumer/vehicle_mass") || fail "consumer vehicle_mass"
echo "consumer vehicle_mass: $mass kg"

# The installed program's LAPACK routines are in PREFIX/lib/floquet/floquet_lapack.so, opened on
# first use (docs/packaging.md, "Start-up"): this run needs them (the periodic Schur form).
check_markus_yamabe "$("$prefix/bin/floquet" exponents "$model" --json | /usr/bin/python3 -c '
import json, sys
for z in json.load(sys.stdin)["exponents"]: print(*z)')" "installed floquet"

# Its muParser is in PREFIX/lib/floquet/floquet_expressions.so, opened on the first expression: the
# parametric Mathieu model at a = 1/4, q = 0 is the harmonic oscillator x'' + x/4 = 0, exponents
# ±i/2.
"$prefix/bin/floquet" exponents examples/models/mathieu-chart.yaml --set a=0.25 --set q=0 --json |
  /usr/bin/python3 -c '
import json, sys
got = sorted(complex(*z).imag for z in json.load(sys.stdin)["exponents"])
print(f"installed floquet, parametric model: exponents {got[0]:.12g}i, {got[1]:.12g}i (exact ±0.5i)")
sys.exit(0 if abs(got[0] + 0.5) < 1e-9 and abs(got[1] - 0.5) < 1e-9 else 1)' ||
  fail "installed floquet: wrong exponents of the parametric model"

if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  "$prefix/bin/floquet" exponents "$model" --plot "$work/multipliers.png" >/dev/null ||
    fail "the installed floquet could not run its plot script"
  [ -s "$work/multipliers.png" ] || fail "the installed floquet wrote no plot"
  echo "installed floquet --plot: found share/floquet/plot/plot_multipliers.py"
fi

python_dir=$(find "$prefix" -name "floquet*.so" -path "*python3*" -printf '%h\n' | head -n 1)
if [ -n "$python_dir" ]; then
  out=$(PYTHONPATH="$python_dir" /usr/bin/python3 -c '
import floquet, sys
r = floquet.exponents(sys.argv[1])
for z in r.exponents: print(z.real, z.imag)' "$model") || fail "importing the installed Python module"
  check_markus_yamabe "$out" "installed Python module (${python_dir#"$prefix"/})"
fi
echo "check_install: OK (prefix $prefix, removed)"
