"""Example 2-4 smoke checks, one scalar each, against bounds from physics:
  tip_x      the leading tip's x at the end lies in (0.8, 0.5 + c_R t]: 10 MPa is several times
             the static initiation stress of the 0.5 m edge crack, so the crack has run; no tip
             outruns the Rayleigh wave.
  tip_speed  the largest tip speed over c_R lies in (0.2, 1): the crack ran, below c_R.
  crack_suction  (pore water) at the end, the mean pore pressure along the crack path lies below
             the far field's: a fracture space that opens draws water from the bulk around it
             (13)-(14), so the bulk next to the crack loses pressure; the far field only feels
             the plate's stretch.
Example 1 smoke checks (hydraulic fracture; each also holds the issue's three-term water balance,
injected = fracture volume + leaked-off + compression storage, to 2 % at every row):
  sneddon_length  (high flux) at the end the crack's length lies in [(V E'/(π p_max))^½, 5 m]: a
             wing of length ℓ whose water pressure nowhere exceeds p_max holds at most the water
             of Sneddon's uniformly pressurised crack, V = π p_max ℓ²/E' (a peridynamic crack is
             stiffer, which only raises the bound); V is the fracture water at the end, p_max the
             largest wellbore pressure of the run, E' = E/(1 − ν²) of the case.
  leak_off   (low flux) at the end more than half the injected water has gone into the pores: the
             radial leak-off from the mouth, π (K_h/(ρ_w g)) p_w / ln(R/r), with the run's final
             wellbore pressure p_w, r a spacing and R = (4 c t)^½ the reach of the pore pressure
             (c = mobility / (φ/K_w + 1/(K + 4G/3))), is about the injection rate (printed), so the
             fracture cannot keep most of the water.
usage: check_crack_smoke.py RUN_DIR tip_x|tip_speed|crack_suction|sneddon_length|leak_off"""
import csv
import math
import re
import sys

import yaml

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
if check in ("sneddon_length", "leak_off"):
    case = yaml.safe_load(open(f"{run}/case.yaml"))
    number = lambda section, key: float(case[section][key])  # PyYAML reads 1.42e10 as a string
    K, G = number("material", "bulk_modulus"), number("material", "shear_modulus")
    values = [{k: float(v) for k, v in r.items()} for r in rows]
    balance = max(abs(r["injected_volume"] - r["fracture_volume"] - r["leaked_off"] - r["compression_storage"]) / r["injected_volume"]
                  for r in values if r["injected_volume"] > 0)
    print(f"injected = fracture volume + leaked-off + compression storage within {100 * balance:.2f} % at every row (2 %)")
    end = values[-1]
    if check == "sneddon_length":
        E, nu = 9 * K * G / (3 * K + G), (3 * K - 2 * G) / (2 * (3 * K + G))
        p_max = max(r["pf_wellbore"] for r in values)
        lo, hi = math.sqrt(end["fracture_volume"] * E / (1 - nu * nu) / (math.pi * p_max)), case["domain"]["box"]["max"][0]
        length = end["tip_x"]
        print(f"crack length at t = {end['time']:.1f} s: {length:.3f} m (must lie in [{lo:.3f}, {hi}] m; p_max {p_max / 1e6:.2f} MPa)")
        sys.exit(0 if lo <= length <= hi and balance < 0.02 else 1)
    water = case["fluid"]["water"]
    mobility = number("fluid", "hydraulic_conductivity") / (float(water["density"]) * 9.81)
    storage = number("material", "porosity") / float(water["bulk_modulus"]) + 1 / (K + 4 * G / 3)
    reach = math.sqrt(4 * mobility / storage * end["time"])
    spacing = (case["domain"]["box"]["max"][0] - case["domain"]["box"]["min"][0]) / case["domain"]["points"][0]
    capacity = math.pi * mobility * end["pf_wellbore"] / math.log(reach / spacing)
    rate = end["injected_volume"] / end["time"]
    leaked = end["leaked_off"] / end["injected_volume"]
    print(f"leaked-off {leaked:.3f} of the injected at t = {end['time']:.1f} s (must exceed 0.5); radial leak-off "
          f"{capacity:.3e} m^2/s at {end['pf_wellbore'] / 1e6:.2f} MPa over a reach of {reach:.2f} m, injected {rate:.3e} m^2/s")
    sys.exit(0 if leaked > 0.5 and balance < 0.02 else 1)
sys.exit(f"unknown check '{check}'")
