#!/usr/bin/env bash
# The clang-format check of CI (scripts/check.sh): every C++ file of the repository must be
# formatted as .clang-format says (clang-format 14, Debian 12). Prints the offending places and
# exits non-zero if any. Fix with: clang-format -i FILE...
set -euo pipefail
cd "$(dirname "$0")/.."
format=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$format" ]; then
  echo "check_format: clang-format not found (Debian: apt-get install clang-format)" >&2
  exit 2
fi
if [ -d .git ] || [ -f .git ]; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
else
  mapfile -t files < <(find lib periodic vehicle tools tests examples \
    \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) | sort)
fi
"$format" --dry-run -Werror "${files[@]}"
echo "check_format: ${#files[@]} files formatted ($("$format" --version | head -1))"
