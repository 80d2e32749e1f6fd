"""CTest's entry to the Python module's tests: runs pytest on this folder and fails loudly when
pytest collected nothing (its exit code 5), e.g. when the module or the tests went missing, so
that an empty run is never mistaken for a pass."""
import pathlib
import sys

import pytest

if __name__ == "__main__":
    folder = pathlib.Path(__file__).resolve().parent
    code = pytest.main(["-q", "-p", "no:cacheprovider", str(folder), *sys.argv[1:]])
    if code == pytest.ExitCode.NO_TESTS_COLLECTED:
        print("run_pytest: FAILED: pytest collected no tests in", folder, file=sys.stderr)
        sys.exit(1)
    sys.exit(int(code))
