#!/usr/bin/env bash
# Checks that the tracked C and C++ files follow .clang-format (clang-format --dry-run --Werror):
# prints the differences and exits non-zero if any file would change. Formats nothing.
#   scripts/check_format.sh [files...]    (default: every tracked .c .h .cpp .hpp file)
# CLANG_FORMAT selects the binary (default: clang-format).
set -euo pipefail
cd "$(dirname "$0")/.."
CLANG_FORMAT="${CLANG_FORMAT:-clang-format}"
if ! command -v "$CLANG_FORMAT" >/dev/null; then
  echo "check_format: $CLANG_FORMAT not found (apt-get install clang-format)" >&2
  exit 2
fi
if [ $# -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files '*.c' '*.h' '*.cpp' '*.hpp')
fi
if "$CLANG_FORMAT" --dry-run --Werror "${files[@]}"; then
  echo "check_format: ${#files[@]} files follow .clang-format"
else
  echo "check_format: files differ from .clang-format (run $CLANG_FORMAT -i on them)" >&2
  exit 1
fi
