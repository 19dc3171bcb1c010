#!/usr/bin/env bash
# Every C++ file tracked in the repository must be formatted as .clang-format says (Debian's
# clang-format); lists the files that are not and exits 1. `--fix` formats them in place.
set -euo pipefail
cd "$(dirname "$0")/.."
files=$(git ls-files '*.cpp' '*.hpp')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i $files
  exit 0
fi
bad=()
for f in $files; do
  clang-format --dry-run --Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} file(s) not formatted as .clang-format says (run: make format):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "check-format: $(echo "$files" | wc -w) files formatted"
