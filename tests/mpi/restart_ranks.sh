#!/usr/bin/env bash
# Restart at another process count (issue 15): a run interrupted at step N with R processes and
# restarted from its checkpoint with R' writes every file but run.log byte-identical to the
# uninterrupted one-process run's (2 -> 4, 4 -> 1 and 1 -> 2 processes); a snapshot written as a
# .pvtu with its pieces is compared joined (compare_runs.sh).
# Usage: restart_ranks.sh MUPPM MPIRUN VTU_JOIN CASE OUT N
set -u
muppm=$1; mpirun=$2; join=$3; case_file=$4; out=$5; at=$6
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
launch() {  # processes, then the muppm arguments; 1: no mpirun
  local r=$1; shift
  if [ "$r" = 1 ]; then "$muppm" "$@"; else "$mpirun" -n "$r" --bind-to none "$muppm" "$@"; fi
}
rm -rf "$out"; mkdir -p "$out"
"$muppm" run "$case_file" --out "$out/whole" --threads 1 --quiet > /dev/null || { echo "FAIL: the whole run"; exit 1; }
for pair in "2 4" "4 1" "1 2"; do
  set -- $pair
  dir="$out/interrupted-$1-$2"
  launch "$1" run "$case_file" --out "$dir" --threads 1 --quiet --interrupt-after "$at" 2> "$dir.err" > /dev/null
  rc=$?
  [ $rc -eq 130 ] || { echo "FAIL: interrupted with $1 process(es), the run exited with $rc, not 130"; cat "$dir.err"; exit 1; }
  [ -s "$dir/checkpoint.bin" ] || { echo "FAIL: no checkpoint after the interruption ($1 processes)"; exit 1; }
  launch "$2" run "$case_file" --restart "$dir" --threads 1 --quiet > "$dir.restart" 2>&1 || {
    echo "FAIL: the restart with $2 process(es)"; cat "$dir.restart"; exit 1
  }
  grep -q "^RESTARTED from .* at step $at " "$dir/run.log" || { echo "FAIL: run.log does not say where it restarted"; exit 1; }
  if ! bash "$(dirname "$0")/compare_runs.sh" "$join" "$out/whole" "$dir" run.log checkpoint.bin; then
    echo "FAIL: interrupted at step $at with $1 process(es) and restarted with $2, the files differ from the whole run's"
    exit 1
  fi
  echo "ok: interrupted at step $at with $1 process(es), restarted with $2: every file but run.log identical"
done
