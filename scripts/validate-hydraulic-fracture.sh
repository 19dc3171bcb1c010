#!/usr/bin/env bash
# The long hydraulic-fracture checks (docs/hydraulic-fracture.md): the breakdown of a Griffith
# crack of half-length 6 delta (remote tension, crack pressure, sealed and saturated), and V11 on
# the 6 x 8 m block against the K vertex with the issue's tolerances (length 10 %, width and
# pressure 15 %), V14, the viscosity-dominated KGD against the M vertex (confined, and unconfined for
# the record), and V15, the penny crack
# against the radial K vertex (radius 10 %, centre width 15 %, pressure 20 %) and its breakdown
# against a remote-tension twin. About an hour on two cores.
set -u -o pipefail
muppm=${1:-build/bin/muppm}
here="$(cd "$(dirname "$0")/.." && pwd)/tests/verification"
out=${OUT:-out/validate/hydraulic-fracture}
mkdir -p "$out"
status=0
bash "$here/griffith_breakdown.sh" "$muppm" /usr/bin/python3 "$here" "$out/griffith-6delta" 0.9 6.0e+5 14.0 | tee "$out/griffith-6delta.log" || status=1
bash "$here/kgd_toughness.sh" "$muppm" /usr/bin/python3 "$here" "$out/v11-large" kgd_toughness_large.yaml 0.10 0.15 0.15 | tee "$out/v11-large.log" || status=1
# V14: the viscosity-dominated KGD against the M vertex (length, width 15 %; net pressure profile
# 20 %), confined by 10 MPa across the crack and 15 MPa along it (the vertex has no fluid lag).
rm -rf "$out/v14"
{ "$muppm" run "$here/kgd_viscosity_confined_large.yaml" --out "$out/v14" --quiet &&
  /usr/bin/python3 "$here/check_kgd_viscosity.py" "$out/v14" 0.05 0.15 0.15 0.15 0.20 1.0e7; } | tee "$out/v14.log" || status=1
# The same fracture unconfined: its water-filled part is the vertex's, but the broken-bond crack
# runs ahead of the water on a suction zone (a fluid lag, which the vertex assumes away), so its
# length is +74 %. Printed for the record (docs/hydraulic-fracture.md, "V14"); it does not decide
# the status.
rm -rf "$out/v14-unconfined"
{ "$muppm" run "$here/kgd_viscosity.yaml" --out "$out/v14-unconfined" --quiet &&
  /usr/bin/python3 "$here/check_kgd_viscosity.py" "$out/v14-unconfined" 0.05 0.15 0.15 0.15 0.20; } | tee "$out/v14-unconfined.log"
# V15: an octant of a penny-shaped crack against the radial K vertex (about 20 minutes).
bash "$here/penny.sh" "$muppm" /usr/bin/python3 "$here" "$out/penny" 0.10 0.15 0.20 | tee "$out/penny.log" || status=1
# V15's breakdown: remote tension against LEFM, the crack pressure against the remote tension.
bash "$here/penny_breakdown.sh" "$muppm" /usr/bin/python3 "$here" "$out/penny-breakdown" | tee "$out/penny-breakdown.log" || status=1
exit $status
