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

# A stable run checked at every step is not stopped at its first: the load has put in no work yet
# by the trapezoid rule (the half-step velocities of a body at rest are zero), while the body has
# started to move.
first="$out-first-step"
rm -rf "$first"
sed 's/time: {end: 1.0e-4}/time: {end: 1.0e-5}/; s/output: {every: 20}/output: {every: 20, series_every: 1}/' "$dir/base.yaml" > "$first.yaml"
"$muppm" run "$first.yaml" --out "$first" --quiet || { echo "FAIL: a stable run checked at its first step was stopped"; exit 1; }
[ "$(wc -l < "$first/series.csv")" -ge 5 ] || { echo "FAIL: the first steps' rows are missing"; exit 1; }
# A coupled run above its limit: the pore pressure never reaches its limit before the stored
# energy (kinetic, strain, water) runs far past the work put in; the guard must stop it, say which
# energy grew and where, and keep the files.
col="$out-coupled"
rm -rf "$col" "$col-limit"
"$muppm" run "$dir/coupled_column.yaml" --out "$col-limit" --quiet || { echo "FAIL: the coupled column does not run"; exit 1; }
limit=$(sed -n 's/^stable step (Silling-Askari): translation \([0-9.e+-]*\) s.*/\1/p' "$col-limit/run.log")
step=$(awk -v l="$limit" 'BEGIN { printf "%.6e", 3.3 * l }')
sed "s/time: {end: 1.0e-2}/time: {end: 1.0e-1, step: $step, override_stable_limit: true}/; s/series_every: 100/series_every: 10/" \
  "$dir/coupled_column.yaml" > "$col.yaml"
"$muppm" run "$col.yaml" --out "$col" --quiet 2> "$col.err"; rc=$?
cat "$col.err"
[ $rc -eq 3 ] || { echo "FAIL: coupled run above its limit: exit status $rc, expected 3"; exit 1; }
grep -q "the stored energy .* exceeds 100 x the energy put in .* largest speed .* at point" "$col.err" ||
  { echo "FAIL: the message does not say which energy grew and where"; exit 1; }
grep -q "UNSTABLE" "$col/run.log" || { echo "FAIL: run.log lacks the reason"; exit 1; }
for f in case.yaml series.csv fields.pvd fields/step_00000000.vtu; do
  [ -s "$col/$f" ] || { echo "FAIL: coupled: $f missing"; exit 1; }
done
echo ok
