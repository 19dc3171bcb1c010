#!/usr/bin/env bash
# A distributed run writes the files of the one-process run, byte for byte (issue 15): each case
# run by itself (no mpirun) and with mpirun -n 2 and -n 4 (4 oversubscribes a 2-core machine), one
# thread a process. run.log holds timings and the process count: it is the one file left out, and
# it must say how many processes ran.
# Usage: rank_identity.sh MUPPM MPIRUN OUT CASE...
set -u
muppm=$1; mpirun=$2; out=$3; shift 3
# As root (CI), OpenMPI wants to be told; shared memory and self only (the machine may have no network).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
fail=0
for case_file in "$@"; do
  c=$(basename "$case_file" .yaml)
  rm -rf "$out/$c-1"
  "$muppm" run "$case_file" --out "$out/$c-1" --threads 1 --quiet >/dev/null || { echo "FAIL: $c by itself"; exit 1; }
  files=$(cd "$out/$c-1" && find . -type f ! -name run.log | sort)
  for r in 2 4; do
    rm -rf "$out/$c-$r"
    if ! log=$("$mpirun" -n $r --bind-to none "$muppm" run "$case_file" --out "$out/$c-$r" --threads 1 --quiet 2>&1); then
      echo "FAIL: $c with $r processes:"; echo "$log"; fail=1; continue
    fi
    grep -q "^processes $r (MPI)" "$out/$c-$r/run.log" || { echo "FAIL: $c: run.log does not say $r processes ran"; fail=1; }
    n=0
    for f in $files; do
      n=$((n + 1))
      cmp -s "$out/$c-1/$f" "$out/$c-$r/$f" || { echo "FAIL: $c: $f differs between 1 and $r processes"; fail=1; }
    done
    [ "$(cd "$out/$c-$r" && find . -type f ! -name run.log | sort)" = "$files" ] || { echo "FAIL: $c: file sets differ at $r processes"; fail=1; }
    echo "$c: $n files identical at 1 and $r processes"
  done
done
exit $fail
