#!/usr/bin/env bash
# V12: the same case run with 1 and 2 threads writes identical files (run.log holds timings
# and the thread count, so it is the one file left out).
set -u
muppm=$1; dir=$2; out=$3
fail=0
for c in determinism_2d determinism_3d determinism_fluid determinism_hydraulic; do
  for t in 1 2; do
    rm -rf "$out/$c-$t"
    "$muppm" run "$dir/$c.yaml" --out "$out/$c-$t" --threads $t --quiet >/dev/null || { echo "FAIL: run $c with $t threads"; exit 1; }
  done
  files=$(cd "$out/$c-1" && find . -type f ! -name run.log | sort)
  n=0
  for f in $files; do
    n=$((n + 1))
    cmp -s "$out/$c-1/$f" "$out/$c-2/$f" || { echo "FAIL: $c: $f differs between 1 and 2 threads"; fail=1; }
  done
  [ "$(cd "$out/$c-2" && find . -type f ! -name run.log | sort)" = "$files" ] || { echo "FAIL: $c: file sets differ"; fail=1; }
  echo "$c: $n files compared"
done
exit $fail
