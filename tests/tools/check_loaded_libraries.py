#!/usr/bin/python3
"""The shared libraries a program loads at start (ldd), against issue 16 item 14: one BLAS/LAPACK
object only (Debian's OpenBLAS is libopenblas.so.0; the generic libblas.so.3, liblapack.so.3 and
libtmglib.so.3 beside it meant three copies of the symbol tables to relocate at every start) and no
Open MPI (it is a plugin loaded under mpirun only).

    check_loaded_libraries.py PROGRAM...

Prints what each program loads and exits 1 naming the offending libraries."""
import re
import subprocess
import sys

BLAS_LAPACK = re.compile(r"^lib(open)?blas|^liblapack|^libtmglib|^libmkl|^libblis|^libatlas")
FORBIDDEN = re.compile(r"^libmpi|^libopen-rte|^libopen-pal")


def loaded(program):
    text = subprocess.run(["ldd", program], check=True, capture_output=True, text=True).stdout
    return [line.split()[0] for line in text.splitlines() if "=>" in line]


def main():
    failed = False
    for program in sys.argv[1:]:
        names = loaded(program)
        blas = [n for n in names if BLAS_LAPACK.search(n)]
        forbidden = [n for n in names if FORBIDDEN.search(n)]
        print(f"{program}: {len(names)} libraries; BLAS/LAPACK: {', '.join(blas) or 'none'}")
        if len(blas) > 1:
            print(f"  FAILED: {len(blas)} BLAS/LAPACK libraries loaded, expected one", file=sys.stderr)
            failed = True
        if forbidden:
            print(f"  FAILED: loads {', '.join(forbidden)} at every start", file=sys.stderr)
            failed = True
    if not sys.argv[1:]:
        print("usage: check_loaded_libraries.py PROGRAM...", file=sys.stderr)
        return 2
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
