#!/usr/bin/env bash
# The layers below setup know nothing of the case file (docs/architecture.md, "Layers"): no file in
# kernels/, physics/, fields/ or discretization/ includes anything from io/, directly or through
# another header (the preprocessor's dependency list, -MM -MG: system headers not followed); and
# no file in loads/, analysis/ or solvers/ but the setup (simulation, run_case) includes the case
# (io/case.hpp), which the setup turns into their narrow parameters (a time function's kind still
# reads its own keys through io/node_reader).
set -u
cxx=$1; src=$2
fail=0; count=0
check() {  # file, the pattern of what it must not include
  count=$((count + 1))
  deps=$("$cxx" -std=c++20 -I"$src" -MM -MG "$1" 2>&1) || { echo "FAIL: cannot list the includes of $1"; fail=1; return; }
  found=$(echo "$deps" | tr ' ' '\n' | grep "$2" | sort -u | tr '\n' ' ')
  [ -z "$found" ] || { echo "FAIL: ${1#"$src"/} includes $found"; fail=1; }
}
for f in "$src"/muppm/kernels/* "$src"/muppm/physics/* "$src"/muppm/fields/* "$src"/muppm/discretization/*; do
  check "$f" "muppm/io/"
done
for f in "$src"/muppm/loads/* "$src"/muppm/analysis/* "$src"/muppm/solvers/*; do
  case "$f" in */simulation.* | */run_case.*) continue ;; esac  # the setup: the case into the modules' parameters
  check "$f" "muppm/io/case.hpp"
done
echo "$count files below setup checked"
[ "$count" -gt 45 ] || { echo "FAIL: only $count files found"; fail=1; }
exit $fail
