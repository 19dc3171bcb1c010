#!/usr/bin/env python3
"""G_cr calibration study for Example 2 (docs/examples.md): runs a case with each G_cr given and
prints, per run, what the crack analysis measured while the leading tip is inside the plate
(tip_x < 0.9 of its length, before the crack meets the far face): the largest branch count (bands
met by one vertical line), when 2 and 3 bands first appear and where the tip was then, the largest
tip speed over the Rayleigh speed; and the final tip x and crack length.

usage: calibrate_gcr.py MUPPM CASE.yaml OUTDIR G1 [G2 ...]
"""
import csv
import os
import re
import subprocess
import sys

muppm, case, outdir, values = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
os.makedirs(outdir, exist_ok=True)
text = open(case).read()
print(f"{'G_cr':>8} {'bands':>5} {'t(2 bands)':>10} {'tip x':>6} {'t(3 bands)':>10} {'tip x':>6} {'v_tip/c_R':>9} {'tip x end':>9} {'length':>7}")
for g in values:
    variant = re.sub(r"energy_release_rate: [0-9.eE+-]+", f"energy_release_rate: {g}", text)
    path = os.path.join(outdir, f"gcr-{g}.yaml")
    open(path, "w").write(variant)
    run = os.path.join(outdir, f"gcr-{g}")
    subprocess.run([muppm, "run", path, "--out", run, "--quiet"], check=True, stdout=subprocess.DEVNULL)
    log = open(os.path.join(run, "run.log")).read()
    c_r = float(re.search(r"Rayleigh ([0-9.e+]+) m/s", log).group(1))
    all_rows = list(csv.DictReader(open(os.path.join(run, "series.csv"))))
    width = max(float(r["tip_x"]) for r in all_rows) / 0.997  # the plate's length, from the run
    rows = [r for r in all_rows if float(r["tip_x"]) < 0.9 * width]
    bands = [int(r["branch_count"]) for r in rows]

    def first(k):
        hit = next((r for r in rows if int(r["branch_count"]) >= k), None)
        return (f"{float(hit['time']):.2e}", f"{float(hit['tip_x']):.3f}") if hit else ("-", "-")

    vmax = max(float(r["tip_speed"]) for r in rows)
    (t2, x2), (t3, x3) = first(2), first(3)
    print(f"{g:>8} {max(bands):>5} {t2:>10} {x2:>6} {t3:>10} {x3:>6} {vmax / c_r:>9.2f} "
          f"{float(all_rows[-1]['tip_x']):>9.3f} {float(all_rows[-1]['crack_length']):>7.3f}")
