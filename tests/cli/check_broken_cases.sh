#!/usr/bin/env bash
# Every broken case must make `muppm check` exit non-zero and name each expected key with its line,
# and none of its `# absent:` keys (errors that would only follow from the first one).
set -u
muppm=$1; dir=$2
fail=0; count=0
for f in "$dir"/*.yaml; do
  count=$((count + 1))
  expected=$(sed -n 's/^# expect: //p' "$f" | head -1)
  absent=$(sed -n 's/^# absent: //p' "$f" | head -1)
  err=$("$muppm" check "$f" 2>&1 >/dev/null); rc=$?
  if [ $rc -eq 0 ]; then echo "FAIL $f: exit 0"; fail=1; continue; fi
  for key in $expected; do
    if ! grep -qF -- ":" <<<"$err" || ! grep -qE -- ":[0-9]+: $(printf '%s' "$key" | sed 's/[][().*]/\\&/g'):" <<<"$err"; then
      echo "FAIL $f: key '$key' with a line number not reported:"; echo "$err"; fail=1
    fi
  done
  for key in $absent; do
    if grep -qF -- " $key:" <<<"$err"; then
      echo "FAIL $f: key '$key' reported, but its error only follows from another:"; echo "$err"; fail=1
    fi
  done
done
echo "$count broken cases checked"
exit $fail
