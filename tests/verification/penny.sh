#!/usr/bin/env bash
# The penny crack (validation.md, docs/hydraulic-fracture.md): an octant of a radial toughness-
# dominated hydraulic fracture (penny.yaml) against the radial K vertex. Once the crack radius is
# past 5 horizons its radius must be within R_TOL of the vertex at every row, its centre width
# (wellbore_width: twice the normal displacement beside the injection point) and pressure within
# W_TOL and P_TOL over the rows (the crack advances a spacing at a time), with the vertex's trends;
# the water budget closed at every row (a crack that turns out of its plane stalls the radius: the
# slope check).
# Usage: penny.sh MUPPM PYTHON DIR OUT R_TOL W_TOL P_TOL (fractions)
set -u
muppm=$1; py=$2; dir=$3; out=$4; r_tol=$5; w_tol=$6; p_tol=$7
rm -rf "$out"
"$muppm" run "$dir/penny.yaml" --out "$out" --quiet || { echo "FAIL: run"; exit 1; }
"$py" - "$out" "$r_tol" "$w_tol" "$p_tol" "$dir" <<'PY'
import sys
sys.path.insert(0, sys.argv[5])
from series_checks import Checks, loglog_slope, series_rows
out, r_tol, w_tol, p_tol = sys.argv[1], *map(float, sys.argv[2:5])
rows = series_rows(out)
horizon, spacing = 0.3, 0.1
check = Checks()
# The fractured points stop about half a spacing short of the front (as V11's tip): the crack's
# radius is the fractured area's plus half a spacing.
def radius(r): return r["crack_radius"] + 0.5 * spacing
late = [r for r in rows if r["time"] > 0 and radius(r) > 5 * horizon]
check(len(late) >= 5, f"{len(late)} rows with the crack radius past 5 horizons")
widths, pressures = [], []
for r in late:
    dr, dw = radius(r) / r["radial_k_radius"] - 1, r["wellbore_width"] / r["radial_k_width"] - 1
    dp = r["pf_wellbore"] / r["radial_k_pressure"] - 1
    widths.append(dw)
    pressures.append(dp)
    check(abs(dr) < r_tol, f"t = {r['time']:.1f} s: radius {radius(r):.3f} m ({100 * dr:+.1f} % of the K vertex), centre width "
          f"{1e6 * r['wellbore_width']:.1f} um ({100 * dw:+.1f} %), pressure {1e-6 * r['pf_wellbore']:.3f} MPa ({100 * dp:+.1f} %), "
          f"K_m {r['radial_toughness']:.2f}")
mean_w, mean_p = sum(widths) / len(widths), sum(pressures) / len(pressures)
check(abs(mean_w) < w_tol, f"centre width {100 * mean_w:+.1f} % of the K vertex over the rows ({100 * w_tol:.0f} %)")
check(abs(mean_p) < p_tol, f"wellbore pressure {100 * mean_p:+.1f} % of the K vertex over the rows ({100 * p_tol:.0f} %)")
def slope(value): return loglog_slope([r["time"] for r in late], [value(r) for r in late])
sr, sw = slope(radius), slope(lambda r: r["wellbore_width"])
check(0.25 < sr < 0.55, f"radius grows as t^{sr:.3f} (K vertex t^0.4; 0.25 .. 0.55)")
check(0.05 < sw < 0.4, f"centre width grows as t^{sw:.3f} (K vertex t^0.2; 0.05 .. 0.4)")
worst = max(abs(r["water_balance_error"]) for r in rows)
check(worst < 1e-6, f"fracture water budget closes to {worst:.2e} at every row")
three = max(abs(r["injected_volume"] - r["fracture_volume"] - r["leaked_off"] - r["compression_storage"]) / r["injected_volume"]
            for r in rows if r["injected_volume"] > 0)
check(three < 0.02, f"injected = fracture volume + leaked-off + compression storage within {100 * three:.2f} % (2 %)")
check.finish()
PY
