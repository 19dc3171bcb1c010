#!/usr/bin/env bash
# Every key the case reader looks up (a string literal given to a NodeReader lookup in the reader
# sources) must appear in docs/case-format.md as `key`, as the last part of a dotted `a.key`, or
# inside a map written out in the text (`{key: ...}`, `{..., key: ...}`).
set -u
root=$1
doc="$root/docs/case-format.md"
readers="$root/src/muppm/io/case_reader.cpp $root/src/muppm/loads/time_function.cpp"
lookup='(number|required_number|maybe_number|maybe_numbers|numbers|string|strings|boolean|integer|child|has|mark_known|read_vector|read_required_vector|read_box|read_time_function|positive_length)'
keys=$(grep -ohE "\b$lookup\(([a-z_]+, )?\"[a-z_0-9]+\"" $readers | grep -oE '"[a-z_0-9]+"' | tr -d '"' | sort -u)
count=0; fail=0
for key in $keys; do
  count=$((count + 1))
  # internal bookkeeping keys the reader writes itself
  case $key in spacing_resolved) continue;; esac
  if ! grep -qE "(\`([a-z_0-9]+\.)*$key(\`|[ :.])|[{,] ?$key:)" "$doc"; then echo "FAIL: input key '$key' is not in docs/case-format.md"; fail=1; fi
done
echo "$count input keys looked up, each documented unless listed above"
[ "$count" -gt 50 ] || { echo "FAIL: only $count keys found: the pattern no longer matches the reader"; fail=1; }
exit $fail
