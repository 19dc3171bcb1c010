#!/usr/bin/env bash
# muppm check --ranks R: the decomposition of the case's points over R ranks (owned points, bonds,
# ghosts, messages; docs/architecture.md, "Distributed runs"): one line per rank, the ranks' points
# adding up to the case's; a bad rank count refused with its reason and exit status 2. The scaling
# case (bench/cases/scaling-3d-plate.yaml, 2 M points: 70 s and 10 GB to check) is checked at 8 x
# its spacing, so that its keys stay valid.
set -u
muppm=$1; dir=$2; bench=$3
text=$("$muppm" check "$dir/base.yaml" --ranks 3) || { echo "FAIL: check --ranks 3 failed"; exit 1; }
echo "$text"
echo "$text" | grep -q "decomposition: 3 rank(s)" || { echo "FAIL: no decomposition header"; exit 1; }
rank_lines() { awk '$1 ~ /^[0-9]+$/ && NF >= 5'; }
[ "$(echo "$text" | rank_lines | wc -l)" -eq 3 ] || { echo "FAIL: not one line per rank"; exit 1; }
points=$("$muppm" check "$dir/base.yaml" --ranks 1 | rank_lines | awk '{print $2}')
sum=$(echo "$text" | rank_lines | awk '{s += $2} END {print s}')
[ -n "$points" ] && [ "$sum" -eq "$points" ] || { echo "FAIL: the ranks own $sum points, the case has $points"; exit 1; }
# A rank holds its own bonds and its ghosts' families: more than its own where it has ghosts, all
# of them alone.
echo "$text" | rank_lines | awk '$4 > 0 && $6 <= $3 { bad = 1 } END { exit bad }' ||
  { echo "FAIL: a rank with ghosts holds no more bonds than its own"; exit 1; }
"$muppm" check "$dir/base.yaml" --ranks 1 | rank_lines | awk '$3 != $6 { bad = 1 } END { exit bad }' ||
  { echo "FAIL: one rank does not hold exactly the body's bonds"; exit 1; }
err=$(mktemp); coarse=$(mktemp --suffix=.yaml)
trap 'rm -f "$err" "$coarse"' EXIT
for bad in 0 $((points + 1)); do
  "$muppm" check "$dir/base.yaml" --ranks "$bad" > /dev/null 2> "$err"; rc=$?
  echo "--ranks $bad: exit status $rc: $(cat "$err")"
  [ $rc -eq 2 ] || { echo "FAIL: --ranks $bad exit status $rc, expected 2"; exit 1; }
  grep -q -- "--ranks $bad" "$err" || { echo "FAIL: the message does not name --ranks $bad"; exit 1; }
done
sed 's/^  spacing: 2.5e-3$/  spacing: 2.0e-2/' "$bench/scaling-3d-plate.yaml" > "$coarse"
grep -q "spacing: 2.0e-2" "$coarse" || { echo "FAIL: the scaling case's spacing line changed"; exit 1; }
plate=$("$muppm" check "$coarse" --ranks 4) || { echo "FAIL: the scaling case (coarse) does not check"; exit 1; }
echo "$plate" | tail -n 2
echo "ok: check --ranks"
