#!/usr/bin/env bash
# V11 (validation.md, docs/hydraulic-fracture.md): a toughness-dominated KGD fracture driven by
# injection into a dry, impermeable skeleton (bulk_water: false: what KGD assumes) with the
# crack-compliance coupling and the quasi-static solid. Once the crack is longer than 5 horizons
# its length must be within LEN_TOL of the K vertex at every row, its wellbore width and
# pressure within WIDTH_TOL and P_TOL over the rows (the crack advances a spacing at a time), all
# with the K vertex's trends; the crack straight along its line; the water budget of the fracture
# spaces closed at every row and the issue's three-term balance (injected = fracture volume +
# leaked-off + compression storage) within 2 %.
# Usage: kgd_toughness.sh MUPPM PYTHON DIR OUT CASE LEN_TOL WIDTH_TOL P_TOL (fractions)
set -u
muppm=$1; py=$2; dir=$3; out=$4; case_file=$5; len_tol=$6; width_tol=$7; p_tol=$8
rm -rf "$out"
"$muppm" run "$dir/$case_file" --out "$out" --quiet || { echo "FAIL: run"; exit 1; }
"$py" - "$out" "$len_tol" "$width_tol" "$p_tol" "$dir" <<'PY'
import sys
sys.path.insert(0, sys.argv[5])
from series_checks import Checks, loglog_slope, series_rows
out, len_tol, width_tol, p_tol = sys.argv[1], *map(float, sys.argv[2:5])
rows = series_rows(out)
horizon, spacing = 0.15, 0.05
line = rows[0]["tip_y"]
check = Checks()
long = [r for r in rows if r["tip_x"] > 5 * horizon]
check(len(long) >= 3, f"{len(long)} rows with the crack longer than 5 horizons")
widths, pressures = [], []
for r in long:
    length = r["tip_x"] + 0.5 * spacing  # the last fractured point is half a spacing short of the tip
    dl, dw = length / r["kgd_k_length"] - 1, r["wellbore_width"] / r["kgd_k_width"] - 1
    dp = r["pf_wellbore"] / r["kgd_k_pressure"] - 1
    widths.append(dw)
    pressures.append(dp)
    check(abs(dl) < len_tol, f"t = {r['time']:.1f} s: length {length:.3f} m ({100 * dl:+.1f} % of the K vertex), wellbore width "
          f"{1e6 * r['wellbore_width']:.1f} um ({100 * dw:+.1f} %), pressure {1e-6 * r['pf_wellbore']:.3f} MPa ({100 * dp:+.1f} %)")
# The crack advances a spacing at a time: width and pressure swing by several per cent over each
# advance, so they are held to the K vertex over the advances, not at every row.
mean_dw, mean_dp = sum(widths) / len(widths), sum(pressures) / len(pressures)
check(abs(mean_dw) < width_tol, f"wellbore width {100 * mean_dw:+.1f} % of the K vertex over the rows ({100 * width_tol:.0f} %)")
check(abs(mean_dp) < p_tol, f"wellbore pressure {100 * mean_dp:+.1f} % of the K vertex over the rows ({100 * p_tol:.0f} %)")
# Trends by least-squares slopes of log(quantity) against log(t) over the rows past 5 horizons (the
# K vertex: 2/3 and 1/3): a fit over every row, not a comparison of a few, so that a one-spacing
# advance landing a step earlier or later (round-off) cannot flip it.
def slope(key, offset=0.0): return loglog_slope([r["time"] for r in long], [r[key] + offset for r in long])
sl, sw = slope("tip_x", 0.5 * spacing), slope("wellbore_width")
check(0.5 < sl < 0.85, f"length grows as t^{sl:.3f} (K vertex t^0.667; 0.5 .. 0.85)")
check(0.2 < sw < 0.5, f"wellbore width grows as t^{sw:.3f} (K vertex t^0.333; 0.2 .. 0.5)")
# The pressure falls from the breakdown pressure (its peak before the pre-crack grows) once the crack
# runs (in the 3 x 4 m block its late slope is flat: the block's fixed faces; docs/hydraulic-fracture.md).
def mean(rs, key): return sum(r[key] for r in rs) / len(rs)
breakdown = max(r["pf_wellbore"] for r in rows if r["tip_x"] <= rows[0]["tip_x"])
late = long[-max(1, len(long) // 3):]
check(mean(late, "pf_wellbore") < 0.9 * breakdown, f"pressure falls from the breakdown {1e-6 * breakdown:.3f} MPa to "
      f"{1e-6 * mean(late, 'pf_wellbore'):.3f} MPa over the last third (slope t^{slope('pf_wellbore'):.3f}; K vertex t^-0.333)")
first, last = long[0], long[-1]
check(abs(last["tip_y"] - line) < spacing, f"the tip stays on the crack line (y = {last['tip_y']:.3f} m)")
worst = max(abs(r["water_balance_error"]) for r in rows)
check(worst < 1e-6, f"fracture water budget closes to {worst:.2e} at every row")
three = max(abs(r["injected_volume"] - r["fracture_volume"] - r["leaked_off"] - r["compression_storage"]) / r["injected_volume"]
            for r in rows if r["injected_volume"] > 0)
check(three < 0.02, f"injected = fracture volume + leaked-off + compression storage within {100 * three:.2f} % (2 %)")
# The skeleton's opening holds the water: within 2 % at the rows from 5 s on that follow no advance
# (the mass-scaled skeleton rings a little while the pre-crack is pressurised and the water is
# still a small volume), within 10 % at the rows just after an advance (bonds broke since the
# last row: the skeleton is catching up with the new crack; which rows land there is chance).
def lag(r): return abs(r["crack_volume"] - r["fracture_volume"]) / r["injected_volume"]
pairs = [(a, b) for a, b in zip(rows, rows[1:]) if b["time"] >= 5.0]
at_rest = max(lag(b) for a, b in pairs if b["broken_bonds"] == a["broken_bonds"])
advancing = max(lag(b) for a, b in pairs if b["broken_bonds"] > a["broken_bonds"])
check(at_rest < 0.02, f"crack volume within {100 * at_rest:.2f} % of the water's between advances from 5 s on (2 %)")
check(advancing < 0.10, f"crack volume within {100 * advancing:.2f} % of the water's just after an advance (10 %)")
check.finish()
PY
