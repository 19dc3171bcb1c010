#!/usr/bin/env bash
# The layers below setup know nothing of the case file (docs/architecture.md, "Layers"): no file in
# kernels/, physics/, fields/ or discretization/ includes anything from io/, directly or through
# another header (the preprocessor's dependency list, -MM -MG: system headers not followed).
set -u
cxx=$1; src=$2
fail=0; count=0
for f in "$src"/muppm/kernels/* "$src"/muppm/physics/* "$src"/muppm/fields/* "$src"/muppm/discretization/*; do
  count=$((count + 1))
  deps=$("$cxx" -std=c++20 -I"$src" -MM -MG "$f" 2>&1) || { echo "FAIL: cannot list the includes of $f"; fail=1; continue; }
  io=$(echo "$deps" | tr ' ' '\n' | grep "muppm/io/" | sort -u | tr '\n' ' ')
  [ -z "$io" ] || { echo "FAIL: ${f#"$src"/} includes $io"; fail=1; }
done
echo "$count files below setup checked"
[ "$count" -gt 20 ] || { echo "FAIL: only $count files found"; fail=1; }
exit $fail
