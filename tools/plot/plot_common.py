"""Shared pieces of the plot scripts: one-line failures, reading a CSV file and the atomic PNG
write.

Exit codes (the same convention as the floquet programs): 2 bad input or usage (a missing or
malformed input file, an output folder that does not exist), 3 matplotlib is not installed
(Debian package python3-matplotlib), 1 any other failure. Every failure is one line on stderr.
"""
import argparse
import csv
import os
import sys
import tempfile

EXIT_NUMERICAL = 1
EXIT_INPUT = 2
EXIT_NO_MATPLOTLIB = 3


class InputError(Exception):
    """Bad input: the script exits 2 with the message as its one line on stderr."""


def program_name():
    return os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "plot"


def fail(message, code):
    print(f"{program_name()}: error: {' '.join(str(message).split())}", file=sys.stderr)
    sys.exit(code)


class ArgumentParser(argparse.ArgumentParser):
    """argparse with usage errors as one line on stderr and exit 2 (--help still prints the
    full usage)."""

    def error(self, message):
        fail(f"{message} (try --help)", EXIT_INPUT)


def import_pyplot():
    """matplotlib's pyplot with the Agg backend (no display needed); exits 3 when it is missing."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        fail(f"matplotlib is not installed (Debian package python3-matplotlib): {e}",
             EXIT_NO_MATPLOTLIB)
    return plt


def read_csv_rows(path, expected):
    """The rows of the CSV file `path` as lists of strings, the header first; an unreadable,
    binary or empty file is an InputError naming the file (`expected` says what it should hold)."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a text file")
    if not rows:
        raise InputError(f"{path}: empty file (expected {expected})")
    return rows


def check_output_path(path):
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise InputError(f"{path}: the folder {folder} does not exist")
    if os.path.isdir(path):
        raise InputError(f"{path}: is a folder")


def save_atomically(fig, path, dpi=120):
    """Saves `fig` as PNG to a temporary file in the folder of `path`, then renames it over
    `path`: either the whole new file is there or nothing changed."""
    check_output_path(path)
    folder = os.path.dirname(os.path.abspath(path))
    fd, temporary = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(path) + ".",
                                     suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format="png", dpi=dpi)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)  # mkstemp creates 0600; give the usual mode
        os.replace(temporary, path)
    except BaseException:
        try:
            os.unlink(temporary)
        except OSError:
            pass
        raise


def run(main):
    """Runs main() and maps failures to one line on stderr and an exit code."""
    try:
        main()
    except InputError as e:
        fail(e, EXIT_INPUT)
    except SystemExit:
        raise
    except KeyboardInterrupt:
        fail("interrupted", EXIT_NUMERICAL)
    except Exception as e:  # noqa: BLE001 - anything else is a failure of this script
        fail(f"{type(e).__name__}: {e}", EXIT_NUMERICAL)
