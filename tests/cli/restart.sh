#!/usr/bin/env bash
# Checkpoint and restart (docs/restart.md): a run interrupted by SIGINT at step N and restarted
# from its checkpoint writes every file but run.log byte-identical to the uninterrupted run's,
# interrupted at one thread count and restarted at the other (1 -> 2 and 2 -> 1).
# usage: restart.sh MUPPM CASE OUT N "SED-EDITS" (the edits shorten the case for the test)
set -u
muppm=$1; case_file=$2; out=$3; at=$4; edits=${5:-}
rm -rf "$out"; mkdir -p "$out"
sed "$edits" "$case_file" > "$out/case.yaml"
"$muppm" run "$out/case.yaml" --out "$out/whole" --threads 2 --quiet > /dev/null || { echo "FAIL: the whole run"; exit 1; }
total=$(tail -1 "$out/whole/series.csv" | cut -d, -f2)
[ "$at" -lt "$total" ] || { echo "FAIL: step $at is not before the end ($total steps)"; exit 1; }
for threads in "1 2" "2 1"; do
  set -- $threads
  dir="$out/interrupted-$1-$2"
  "$muppm" run "$out/case.yaml" --out "$dir" --threads "$1" --quiet --interrupt-after "$at" 2> "$dir.err" > /dev/null
  rc=$?
  [ $rc -eq 130 ] || { echo "FAIL: the interrupted run exited with $rc, not 130"; cat "$dir.err"; exit 1; }
  [ -s "$dir/checkpoint.bin" ] || { echo "FAIL: no checkpoint after the interruption"; exit 1; }
  grep -q -- "--restart $dir" "$dir.err" || { echo "FAIL: the message does not say how to go on"; cat "$dir.err"; exit 1; }
  "$muppm" run "$out/case.yaml" --restart "$dir" --threads "$2" --quiet > /dev/null || { echo "FAIL: the restart"; exit 1; }
  grep -q "^RESTARTED from .* at step $at " "$dir/run.log" || { echo "FAIL: run.log does not say where it restarted"; exit 1; }
  if ! diff -r -q -x run.log -x checkpoint.bin "$out/whole" "$dir"; then
    echo "FAIL: interrupted at step $at of $total ($1 thread(s)) and restarted ($2), the files differ from the whole run's"
    exit 1
  fi
  ls "$dir"/*.tmp.* "$dir"/fields/*.tmp.* 2>/dev/null && { echo "FAIL: temporary files left"; exit 1; }
  echo "ok: interrupted at step $at of $total on $1 thread(s), restarted on $2: every file but run.log identical"
done
