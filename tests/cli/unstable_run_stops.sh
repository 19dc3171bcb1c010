#!/usr/bin/env bash
# A step forced above the stable limit must stop the run with a message and exit status 3,
# keeping the files written so far (resolved case, log with the reason, series, snapshots).
set -u
muppm=$1; dir=$2; out=$3
rm -rf "$out"
sed 's/time: {end: 1.0e-4}/time: {end: 1.0e-3, step: 6.0e-6, override_stable_limit: true}/' "$dir/base.yaml" > "$out.yaml"
"$muppm" run "$out.yaml" --out "$out" --quiet 2> "$out.err"; rc=$?
cat "$out.err"
[ $rc -eq 3 ] || { echo "FAIL: exit status $rc, expected 3"; exit 1; }
grep -q "unstable" "$out.err" || { echo "FAIL: no message"; exit 1; }
grep -q "UNSTABLE" "$out/run.log" || { echo "FAIL: run.log lacks the reason"; exit 1; }
for f in case.yaml series.csv fields.pvd fields/step_00000000.vtu; do
  [ -s "$out/$f" ] || { echo "FAIL: $f missing"; exit 1; }
done
ls "$out"/*.tmp.* "$out"/fields/*.tmp.* 2>/dev/null && { echo "FAIL: temporary files left"; exit 1; }
echo ok
