#!/usr/bin/env bash
# run.log describes the fluid steps the case takes: with an implicit bulk and no fracture, no
# explicit sub-steps (neither at the start nor in the closing counts); with an explicit bulk, its
# stable step and the sub-step count.
set -u
muppm=$1; dir=$2; out=$3
rm -rf "$out"; mkdir -p "$out"
sed 's/time: {end: 1.0e-2}/time: {end: 1.0e-3}/; s/  retention: {model: saturated}/  retention: {model: saturated}\n  bulk_flow: implicit/' \
  "$dir/coupled_column.yaml" > "$out/implicit.yaml"
"$muppm" run "$out/implicit.yaml" --out "$out/implicit" --quiet > /dev/null || { echo "FAIL: implicit run"; exit 1; }
grep -q "^bulk pressure: implicit" "$out/implicit/run.log" || { echo "FAIL: run.log does not say the bulk is implicit"; exit 1; }
if grep -qi "explicit\|sub-step" "$out/implicit/run.log"; then
  echo "FAIL: run.log of an implicit bulk without fracture describes explicit sub-steps:"; grep -i "explicit\|sub-step" "$out/implicit/run.log"; exit 1
fi
sed 's/time: {end: 1.0e-2}/time: {end: 1.0e-3}/' "$dir/coupled_column.yaml" > "$out/explicit.yaml"
"$muppm" run "$out/explicit.yaml" --out "$out/explicit" --quiet > /dev/null || { echo "FAIL: explicit run"; exit 1; }
grep -q "^bulk pressure: explicit (forward Euler), stable step at t = 0" "$out/explicit/run.log" || { echo "FAIL: no bulk stable step"; exit 1; }
grep -q "^fluid: at most [0-9]* explicit sub-steps per coupling step" "$out/explicit/run.log" || { echo "FAIL: no sub-step count"; exit 1; }
echo ok
