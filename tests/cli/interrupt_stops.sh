#!/usr/bin/env bash
# SIGINT during a run: it stops after the step it is in with status 130, says where it stopped and
# how to go on (stderr and run.log), and keeps whole files: the series up to that step, a last
# snapshot of it and a checkpoint to restart from (tests/cli/restart.sh restarts). The run is far too long to end by itself; the signal is sent once run.log exists
# (the handler is in place by then), so nothing here depends on timing.
set -u
muppm=$1; dir=$2; out=$3
rm -rf "$out" "$out.err"
sed 's/time: {end: 1.0e-4}/time: {end: 100.0}/; s/output: {every: 20}/output: {every: 1000000, series_every: 10}/' "$dir/base.yaml" > "$out.yaml"
"$muppm" run "$out.yaml" --out "$out" --threads 1 2> "$out.err" &
pid=$!
for _ in $(seq 600); do [ -s "$out/run.log" ] && break; sleep 0.1; done
[ -s "$out/run.log" ] || { echo "FAIL: run.log never appeared"; kill $pid; exit 1; }
kill -INT $pid
wait $pid; rc=$?
cat "$out.err" | tr '\r' '\n' | tail -3
[ $rc -eq 130 ] || { echo "FAIL: exit status $rc, expected 130"; exit 1; }
grep -q "interrupted by SIGINT after step [0-9]* of [0-9]* (t = .* s of 100 s).* To go on: muppm run $out.yaml --restart $out" "$out.err" ||
  { echo "FAIL: the message does not say where the run stopped and how to go on"; exit 1; }
grep -q "^INTERRUPTED by SIGINT after step" "$out/run.log" || { echo "FAIL: run.log lacks the interruption"; exit 1; }
grep -q "the fields at the last step are the last snapshot" "$out/run.log" || { echo "FAIL: no last snapshot"; exit 1; }
step=$(sed -n 's/^INTERRUPTED by SIGINT after step \([0-9]*\) .*/\1/p' "$out/run.log")
last=$(tail -1 "$out/series.csv" | cut -d, -f2)
[ "$last" = "$step" ] || { echo "FAIL: series.csv ends at step $last, not at the step it stopped at ($step)"; exit 1; }
[ -s "$out/fields/step_$(printf '%08d' "$step").vtu" ] || { echo "FAIL: no snapshot of step $step"; exit 1; }
[ -s "$out/checkpoint.bin" ] || { echo "FAIL: no checkpoint"; exit 1; }
ls "$out"/*.tmp.* "$out"/fields/*.tmp.* 2>/dev/null && { echo "FAIL: temporary files left"; exit 1; }
echo "ok: stopped at step $step with status 130"
