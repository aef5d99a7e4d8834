#!/usr/bin/env bash
# Formats wearlab's C++ sources with the repository's .clang-format (Debian 12's clang-format 14).
#   scripts/format.sh           rewrites every tracked .cc and .h in place
#   scripts/format.sh --check   changes nothing; lists the files that are not formatted, exit 1
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-format >/dev/null; then
  echo "format.sh: clang-format not found (expected Debian's clang-format package)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cc' '*.h')
if [ "${1:-}" = "--check" ]; then
  unformatted=0
  for f in "${files[@]}"; do
    if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
      echo "not formatted: $f (run scripts/format.sh)"
      unformatted=1
    fi
  done
  exit "$unformatted"
fi
clang-format -i "${files[@]}"
