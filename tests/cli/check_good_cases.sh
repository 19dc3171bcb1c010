#!/usr/bin/env bash
# Every shipped case must pass `muppm check`.
set -u
muppm=$1; dir=$2; fail=0
for f in "$dir"/*.yaml; do
  if ! "$muppm" check "$f" >/dev/null; then echo "FAIL $f"; fail=1; fi
done
exit $fail
