#!/usr/bin/env bash
# A crack in a plane of symmetry (docs/hydraulic-fracture.md, "The penny crack"): an octant of a
# penny crack (penny_octant.yaml: the crack plane a symmetry face) against its quarter twin
# (penny_quarter.yaml: both halves of the crack plane in the body). The mirror is exact, so the
# two agree to round-off: under a prescribed crack pressure (no flow) the octant's energies are half
# the quarter's at every row; with the injection the broken bonds, crack radius, wellbore width and
# pressure are the same and the fracture water half, through at least two advances of the crack
# in its plane (round-off then parts the runs: a quasi-static fluid-driven crack is sensitive to it).
# Usage: penny_symmetry.sh MUPPM PYTHON DIR OUT
set -u
muppm=$1; py=$2; dir=$3; out=$4
rm -rf "$out" && mkdir -p "$out"
for part in octant quarter; do
  # The same body under a crack pressure ramped to 1.5 MPa (below breakdown) instead of the injection.
  sed -e '/^  water:/d' -e '/^  order:/d' -e '/^  crack_compliance:/d' -e '/^  injection:/d' -e '/^    probes/d' \
      -e 's/^  retention: {model: saturated}/  retention: {model: saturated}\n  crack_pressure: {function: ramp_hold, value: 1.5e6, ramp_time: 0.8}/' \
      -e 's/^  probes: .*//' "$dir/penny_$part.yaml" > "$out/pressure_$part.yaml"
  "$muppm" run "$out/pressure_$part.yaml" --out "$out/pressure-$part" --quiet || { echo "FAIL: run pressure_$part"; exit 1; }
  "$muppm" run "$dir/penny_$part.yaml" --out "$out/injection-$part" --quiet || { echo "FAIL: run penny_$part"; exit 1; }
done
"$py" - "$out" "$dir" <<'PY'
import sys
sys.path.insert(0, sys.argv[2])
from series_checks import Checks, series_rows
out = sys.argv[1]
def rows(name): return series_rows(f"{out}/{name}")
check = Checks()
def rel(a, b): return abs(a - b) / max(abs(a), abs(b), 1e-300)
octant, quarter = rows("pressure-octant"), rows("pressure-quarter")
check(len(octant) == len(quarter) > 5 and quarter[-1]["strain"] > 0, f"{len(octant)} rows under the crack pressure")
worst = max(rel(2 * o[k], q[k]) for o, q in zip(octant, quarter) for k in ("strain", "kinetic", "external_work") if q[k] != 0)
check(worst < 1e-8, f"crack pressure: 2 x the octant's energies are the quarter's within {worst:.1e} at every row (1e-8)")
octant, quarter = rows("injection-octant"), rows("injection-quarter")
same, advances = 0, 0
for o, q in zip(octant, quarter):
    if o["broken_bonds"] != q["broken_bonds"]: break
    same += 1
    advances += same > 1 and o["broken_bonds"] > octant[same - 2]["broken_bonds"]
agree = octant[:same]
worst = max(max(rel(o[k], q[k]) for k in ("crack_radius", "wellbore_width", "pf_wellbore")) for o, q in zip(agree, quarter) if o["time"] > 0)
worst_volume = max(rel(2 * o["fracture_volume"], q["fracture_volume"]) for o, q in zip(agree, quarter) if o["time"] > 0)
check(advances >= 2, f"injection: the same broken bonds over {same} rows, through {advances} advances of the crack (at least 2)")
check(worst < 1e-6, f"injection: crack radius, wellbore width and pressure the same within {worst:.1e} over those rows (1e-6)")
check(worst_volume < 1e-6, f"injection: 2 x the octant's fracture water is the quarter's within {worst_volume:.1e} (1e-6)")
grown = agree[-1]["crack_radius"] > agree[0]["crack_radius"]
check(grown, f"the crack grew in its plane of symmetry: radius {agree[0]['crack_radius']:.3f} -> {agree[-1]['crack_radius']:.3f} m")
check.finish()
PY
