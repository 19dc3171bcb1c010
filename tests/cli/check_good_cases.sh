#!/usr/bin/env bash
# Every shipped case must pass `muppm check`, and so must its resolved case (every default filled
# in, as a run writes it to case.yaml), which must resolve to itself.
set -u
muppm=$1; dir=$2; fail=0
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
for f in "$dir"/*.yaml; do
  name=$(basename "$f")
  if ! "$muppm" check "$f" --resolved "$work/$name" >/dev/null; then echo "FAIL $f"; fail=1; continue; fi
  if ! "$muppm" check "$work/$name" --resolved "$work/again-$name" >/dev/null; then echo "FAIL: the resolved case of $f"; fail=1; continue; fi
  cmp -s "$work/$name" "$work/again-$name" || { echo "FAIL: the resolved case of $f resolves to another case"; diff "$work/$name" "$work/again-$name" | head; fail=1; }
done
exit $fail
