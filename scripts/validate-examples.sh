#!/usr/bin/env bash
# Long validation: the full-resolution Example 2 cases, their figures (damage and micro-rotation
# on the deformed configuration, magnification 25; tip speed / Rayleigh speed with the branch
# count) and a summary of the crack measures. Results in out/validate/<case>.
set -euo pipefail
muppm=${1:-build/bin/muppm}
py=/usr/bin/python3
root=$(cd "$(dirname "$0")/.." && pwd)
out=${VALIDATE_DIR:-out/validate}
mkdir -p "$out"
for c in ex2a-grid1 ex2a-grid2 ex2b-grid1 ex2b-grid2; do
  "$muppm" run "$root/cases/$c.yaml" --out "$out/$c" --quiet
  $py "$root/tools/plot_fields.py" "$out/$c" --field damage >/dev/null
  $py "$root/tools/plot_fields.py" "$out/$c" --field micro_rotation >/dev/null
  $py "$root/tools/plot_series.py" "$out/$c" --tip-speed-ratio >/dev/null
  $py - "$out/$c" <<'PY'
import csv, re, sys
run = sys.argv[1]
rows = list(csv.DictReader(open(f"{run}/series.csv")))
c_r = float(re.search(r"Rayleigh ([0-9.e+]+) m/s", open(f"{run}/run.log").read()).group(1))
inside = [r for r in rows if float(r["tip_x"]) < 0.9]
first = lambda k: next((f"t = {float(r['time'])*1e3:.3f} ms at tip x = {float(r['tip_x']):.3f} m" for r in inside if int(r["branch_count"]) >= k), "never")
print(f"{run}: max bands (tip inside 0.9 m) {max(int(r['branch_count']) for r in inside)}; "
      f"2 bands {first(2)}; 3 bands {first(3)}; max tip speed / c_R {max(float(r['tip_speed']) for r in rows) / c_r:.2f}")
PY
done
