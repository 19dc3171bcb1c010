#!/usr/bin/env bash
# Long validation: the full-resolution Example 2, 3 and 4 cases, their figures (damage,
# micro-rotation and, with pore water, water pressure on the deformed configuration,
# magnification 25; tip speed / Rayleigh speed with the branch count) and a summary of the crack
# and pressure measures; then the Example 1 cases (EX1_CASES="..." picks a subset). Results in
# out/validate/<case>. CASES="..." picks a subset of Examples 2-4.
set -euo pipefail
muppm=${1:-build/bin/muppm}
py=/usr/bin/python3
root=$(cd "$(dirname "$0")/.." && pwd)
out=${VALIDATE_DIR:-out/validate}
mkdir -p "$out"
all="ex2a-grid1 ex2a-grid2 ex2a-grid3 ex2b-grid1 ex2b-grid2 ex2b-grid3 ex3-base ex3-grid1 ex3-grid2 ex4-base ex4-grid1 ex4-grid2 ex4-rate6e4 ex4-k1e-9 ex4-k1e-8 ex4-k1e-7"
for c in ${CASES:-$all}; do
  "$muppm" run "$root/cases/$c.yaml" --out "$out/$c" --quiet
  $py "$root/tools/plot_fields.py" "$out/$c" --field damage >/dev/null
  $py "$root/tools/plot_fields.py" "$out/$c" --field micro_rotation >/dev/null
  if grep -q "^fluid:" "$out/$c/case.yaml"; then
    $py "$root/tools/plot_fields.py" "$out/$c" --field pore_pressure >/dev/null
  fi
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
if "p_tips" in rows[0]:
    for r in rows:
        if abs(float(r["time"]) * 1e3 - round(float(r["time"]) * 1e3 * 2) / 2) < 1e-3 and float(r["time"]) > 0:
            print(f"  t = {float(r['time'])*1e3:.2f} ms: tip x {float(r['tip_x']):.3f} m, length {float(r['crack_length']):.3f} m, "
                  f"bands {r['branch_count']}; p at tips {float(r['p_tips'])/1e3:.1f} kPa, along the path "
                  f"{float(r['p_crack_path'])/1e3:.1f} kPa, far field {float(r['p_far_field'])/1e3:.1f} kPa")
PY
done

# Example 1 (KGD hydraulic fracture, docs/hydraulic-fracture.md): damage, water pressure (MPa)
# and micro-rotation on the deformed configuration; crack length, wellbore width and pressure
# against the KGD vertices (both grids of a flux together); V11's measures at the snapshot times.
ex1_all="ex1-low-grid1 ex1-low-grid2 ex1-high-grid1 ex1-high-grid2 ex1-low-grid2-k1e-12"
for c in ${EX1_CASES:-$ex1_all}; do
  "$muppm" run "$root/cases/$c.yaml" --out "$out/$c" --quiet
  $py "$root/tools/plot_fields.py" "$out/$c" --field damage >/dev/null
  $py "$root/tools/plot_fields.py" "$out/$c" --field micro_rotation >/dev/null
  $py "$root/tools/plot_fields.py" "$out/$c" --field fracture_pressure --pressure-unit MPa >/dev/null
  $py "$root/tools/plot_fields.py" "$out/$c" --field pore_pressure --pressure-unit MPa >/dev/null
  $py - "$out/$c" <<'PY'
import csv, re, sys
run = sys.argv[1]
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(f"{run}/series.csv"))]
wall = re.search(r"time loop: \d+ steps in ([0-9.]+) s", open(f"{run}/run.log").read()).group(1)
balance = max(abs(r["injected_volume"] - r["fracture_volume"] - r["leaked_off"] - r["compression_storage"]) / r["injected_volume"]
              for r in rows if r["injected_volume"] > 0)
print(f"{run}: time loop {wall} s; most bands {max(int(r['branch_count']) for r in rows)}; "
      f"injected = fracture + leaked-off + compression within {100 * balance:.2f} %")
for r in rows:
    if r["time"] > 0 and abs(r["time"] / 60 - round(r["time"] / 60)) < 1e-6:
        print(f"  t = {r['time'] / 60:.0f} min: tip x {r['tip_x']:.3f} m (K {r['kgd_k_length']:.3f}), y {r['tip_y']:.3f} m; "
              f"wellbore width {1e6 * r['wellbore_width']:.1f} um (K {1e6 * r['kgd_k_width']:.1f}); pressure "
              f"{1e-6 * r['pf_wellbore']:.3f} MPa (K {1e-6 * r['kgd_k_pressure']:.3f}); bands {int(r['branch_count'])}; "
              f"leaked-off {r['leaked_off'] / r['injected_volume']:.3f} of the injected")
PY
done
for flux in low high; do
  runs=""
  for g in grid1 grid2; do [ -f "$out/ex1-$flux-$g/series.csv" ] && runs="$runs $out/ex1-$flux-$g"; done
  [ -n "$runs" ] && $py "$root/tools/plot_kgd.py" $runs --out "$out/ex1-$flux-kgd" >/dev/null
done
