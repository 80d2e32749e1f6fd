#!/bin/bash
# Under an address-space limit (ulimit -v) too small for the problem, the programs exit 1 with
# one line saying "out of memory" — never abort or die by a signal (issue 19). The same limit is
# first shown to be enough for a small problem, so that the failure is the problem's size.
# Usage: memory_limit_test.sh FLOQUET
set -u
floquet=$1
folder=$(mktemp -d)
trap 'rm -rf "$folder"' EXIT
limit_kib=400000  # 400 MB of address space: the program and its libraries need about 150 MB

# A 2000-state model: A = -I from a three-line Matrix Market file; each 2000 x 2000 matrix
# holds 32 MB and the stepping needs a dozen of them (more than the limit).
{
  echo '%%MatrixMarket matrix coordinate real general'
  echo '2000 2000 2000'
  for ((i = 1; i <= 2000; ++i)); do echo "$i $i -1"; done
} >"$folder/big.mtx"
printf 'format: floquet-model/1\nperiod: 1\nA:\n  constant: {matrix-market: big.mtx}\n' \
  >"$folder/big.yaml"
printf 'format: floquet-model/1\nperiod: 1\nA:\n  constant: [[-1, 0], [0, -2]]\n' \
  >"$folder/small.yaml"

run() {  # run NAME ARGS...: under the limit, stdout and stderr to files, the exit code in $code
  local name=$1
  shift
  (ulimit -v "$limit_kib" && exec "$@") >"$folder/$name.out" 2>"$folder/$name.err"
  code=$?
}
failures=0
check() {  # check CONDITION MESSAGE
  if ! eval "$1"; then
    echo "FAIL: $2"
    failures=$((failures + 1))
  fi
}

run small "$floquet" exponents "$folder/small.yaml" --steps 16
check '[ "$code" = 0 ]' "the small model must run under the limit (exit $code): $(cat "$folder/small.err")"

run big "$floquet" exponents "$folder/big.yaml" --steps 16
echo "big model: exit $code, stderr: $(cat "$folder/big.err")"
check '[ "$code" = 1 ]' "exit code $code, expected 1"
check '[ "$(wc -l <"$folder/big.err")" = 1 ]' "stderr must be one line"
check 'grep -q "^floquet: error: out of memory" "$folder/big.err"' \
  "stderr must say out of memory"
check '[ ! -s "$folder/big.out" ]' "no output on stdout"

run factors "$floquet" factors "$folder/big.yaml" --out "$folder/factors.json" --steps 16
echo "factors: exit $code, stderr: $(cat "$folder/factors.err")"
check '[ "$code" = 1 ]' "factors: exit code $code, expected 1"
check '[ ! -e "$folder/factors.json" ]' "factors: no output file"
check '[ -z "$(ls "$folder" | grep -v -e "\.mtx$" -e "\.yaml$" -e "\.out$" -e "\.err$")" ]' \
  "no temporary files left: $(ls "$folder")"
exit $((failures > 0))
