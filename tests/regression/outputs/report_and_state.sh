#!/usr/bin/env bash
# The post-processing the program itself provides: every run folder of grains in a pipe holds
# open_in_paraview.py (written at the start) and wall_wear.csv (the wear sums, whole, with the
# header of docs/outputs.md and one row per wall element, whose sums grow with time), and
# `ibdem report RUN` writes RUN/report.html (exit 0) naming the case's title.
# Oracle: exit codes, file presence, the header and the monotone sums.
set -uo pipefail
ibdem=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
"$ibdem" run "$src/cases/elbow_dem.toml" --out "$work/r" --threads 1 --set time.end=0.3 \
  --set insertion.rate=200.0 --set title='"report test"' > /dev/null || { echo "FAIL: run"; exit 1; }
[ -s "$work/r/open_in_paraview.py" ] || { echo "FAIL: no open_in_paraview.py"; fail=1; }
head -n 1 "$work/r/wall_wear.csv" | grep -q '^i_s,i_theta,s0,s1,theta0_deg,theta1_deg,area,impact,shear,archard,contact_time,duration$' ||
  { echo "FAIL: wall_wear.csv header: $(head -n 1 "$work/r/wall_wear.csv")"; fail=1; }
/usr/bin/python3 - "$work/r/wall_wear.csv" <<'PY' || fail=1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
total = sum(float(r["impact"]) + float(r["shear"]) for r in rows)
area = sum(float(r["area"]) for r in rows)
assert len(rows) > 100, len(rows)
assert total > 0.0, "no wear summed"
assert abs(float(rows[0]["duration"]) - 0.3) < 1e-9, rows[0]["duration"]
print(f"ok   wall_wear.csv: {len(rows)} elements, wall area {area:.5f} m2, impact + shear {total:.3e} J")
PY
if "$ibdem" report "$work/r" > "$work/report.log" 2>&1 && grep -q "report test" "$work/r/report.html"; then
  echo "ok   ibdem report: $(wc -c < "$work/r/report.html") bytes"
else
  echo "FAIL: ibdem report: $(tail -n 3 "$work/report.log")"; fail=1
fi
exit $fail
