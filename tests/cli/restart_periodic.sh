#!/usr/bin/env bash
# A periodic checkpoint (output.checkpoint.every) does not change a run's files, and a restart of
# the finished run from its last checkpoint writes them again, byte-identical; a restart may extend
# time.end (the run goes on with the checkpoint's step).
set -u
muppm=$1; case_file=$2; out=$3
rm -rf "$out"; mkdir -p "$out"
"$muppm" run "$case_file" --out "$out/plain" --threads 1 --quiet > /dev/null || { echo "FAIL: the plain run"; exit 1; }
sed 's/^output:/output:\n  checkpoint: {every: 40}/' "$case_file" > "$out/case.yaml"
"$muppm" run "$out/case.yaml" --out "$out/run" --threads 2 --quiet > /dev/null || { echo "FAIL: the run with checkpoints"; exit 1; }
[ -s "$out/run/checkpoint.bin" ] || { echo "FAIL: no periodic checkpoint"; exit 1; }
diff -r -q -x run.log -x checkpoint.bin -x case.yaml "$out/plain" "$out/run" || { echo "FAIL: checkpoints changed the files"; exit 1; }
cp -r "$out/run" "$out/first"
"$muppm" run "$out/case.yaml" --restart "$out/run" --threads 1 --quiet > /dev/null || { echo "FAIL: the restart"; exit 1; }
step=$(sed -n 's/^RESTARTED from .* at step \([0-9]*\) .*/\1/p' "$out/run/run.log")
[ -n "$step" ] && [ $((step % 40)) -eq 0 ] || { echo "FAIL: not restarted from a checkpoint of every 40 steps ($step)"; exit 1; }
diff -r -q -x run.log -x checkpoint.bin "$out/first" "$out/run" || { echo "FAIL: the restarted tail differs"; exit 1; }
echo "ok: checkpoints every 40 steps leave the files as they are; the tail from step $step rewritten identical"
# A longer time.end: the run goes on from the checkpoint to the new end.
end=$(sed -n 's/^time: {end: \([^}]*\)}.*/\1/p' "$case_file")
sed -i "s/^time: {end: $end}/time: {end: 2.0e-4}/" "$out/case.yaml"
"$muppm" run "$out/case.yaml" --restart "$out/run" --threads 1 --quiet > /dev/null || { echo "FAIL: the extended restart"; exit 1; }
last=$(tail -1 "$out/run/series.csv" | cut -d, -f1)
/usr/bin/python3 -c "import sys; t=float('$last'); sys.exit(0 if abs(t-2.0e-4) < 1e-9 else 1)" ||
  { echo "FAIL: the extended run ends at t = $last, not 2.0e-4"; exit 1; }
echo "ok: time.end $end -> 2.0e-4 on restart: the series goes on to t = $last"
