#!/usr/bin/env bash
# The full V8 matrix (docs/validation.md): the Terzaghi column on 60 rows at widths 3, 6, 12 x both
# orders x both bulk solvers x symmetry or free sides x drained top or both, checked against the
# series at T_v = 0.05, 0.2, 0.5 (5 %); prints one line per variant and a count. About an hour on
# two cores (JOBS runs in parallel, default 2).
set -u
muppm=${1:-build/bin/muppm}
here="$(cd "$(dirname "$0")/.." && pwd)/tests/verification"
out=${OUT:-out/validate/v8-matrix}
jobs=${JOBS:-2}
mkdir -p "$out"
run() {
  local w=$1 order=$2 bulk=$3 sides=$4 dr=$5 dir="$out/$1-$2-$3-$4-$5"
  if bash "$here/terzaghi_matrix.sh" "$muppm" /usr/bin/python3 "$here" "$dir" "$w" 60 "$order" "$bulk" "$sides" "$dr" "0.05 0.2 0.5" > "$dir.log" 2>&1; then
    status=ok; else status=FAIL; fi
  echo "$status $w $order $bulk $sides $dr: $(grep -o 'p0 = [0-9.]*' "$dir.log" | head -1) $(sed -n 's/.*largest |p - p_series| \/ p0 = \([0-9.]*\).*/\1/p' "$dir.log" | tr '\n' ' ')"
}
export -f run; export muppm here out
for w in 3 6 12; do for order in solid_first fluid_first; do for bulk in explicit implicit; do
  for sides in symmetry free; do for dr in single double; do echo "$w $order $bulk $sides $dr"; done; done; done; done; done |
  xargs -P "$jobs" -L 1 bash -c 'run "$@"' _ | sort -k2,2n -k3 | tee "$out/summary.txt"
echo "$(grep -c '^ok' "$out/summary.txt") of $(wc -l < "$out/summary.txt") variants within 5 %"
grep -q '^FAIL' "$out/summary.txt" && exit 1 || exit 0
