"""Example 2-4 smoke checks, one scalar each, against bounds from physics:
  tip_x      the leading tip's x at the end lies in (0.8, 0.5 + c_R t]: 10 MPa is several times
             the static initiation stress of the 0.5 m edge crack, so the crack has run; no tip
             outruns the Rayleigh wave.
  tip_speed  the largest tip speed over c_R lies in (0.2, 1): the crack ran, below c_R.
  crack_suction  (pore water) at the end, the mean pore pressure along the crack path lies below
             the far field's: a fracture space that opens draws water from the bulk around it
             (13)-(14), so the bulk next to the crack loses pressure; the far field only feels
             the plate's stretch.
usage: check_crack_smoke.py RUN_DIR tip_x|tip_speed|crack_suction"""
import csv
import re
import sys

run, check = sys.argv[1], sys.argv[2]
c_r = float(re.search(r"Rayleigh ([0-9.e+]+) m/s", open(f"{run}/run.log").read()).group(1))
rows = list(csv.DictReader(open(f"{run}/series.csv")))
if check == "tip_x":
    t, x = float(rows[-1]["time"]), float(rows[-1]["tip_x"])
    lo, hi = 0.8, 0.5 + c_r * t
    print(f"tip x at t = {t:.3e} s: {x:.3f} m (must lie in ({lo}, {hi:.3f}])")
    sys.exit(0 if lo < x <= hi else 1)
if check == "tip_speed":
    ratio = max(float(r["tip_speed"]) for r in rows) / c_r
    print(f"largest tip speed / c_R = {ratio:.3f} (must lie in (0.2, 1))")
    sys.exit(0 if 0.2 < ratio < 1.0 else 1)
if check == "crack_suction":
    path, far = float(rows[-1]["p_crack_path"]), float(rows[-1]["p_far_field"])
    print(f"p along the crack path {path / 1e3:.1f} kPa, far field {far / 1e3:.1f} kPa (must be lower along the path)")
    sys.exit(0 if path < far else 1)
sys.exit(f"unknown check '{check}'")
