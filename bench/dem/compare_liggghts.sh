#!/usr/bin/env bash
# DEM throughput of ibdem against LIGGGHTS 3.8 on the same dense bed, measured side by side in
# one sitting and alternating (ibdem, LIGGGHTS, ibdem, LIGGGHTS) so that machine load affects both.
# The bed is the LIGGGHTS peer case (shared/peers/liggghts-bed: lattice of 6 mm grains of the
# paper's material, periodic in x and y, floor z = 0, 20,000 settling steps then 2 x 5,000 timed
# steps at dt = 2e-5 s); ibdem reads the peer's data file, so both start from the same positions.
# Needs: the `liggghts` Debian package, the peer folder, and a Release build with bench_dem_bed.
# Usage: bench/dem/compare_liggghts.sh [PEER_DIR] [BUILD_DIR] [NX_NY ...]   (default 10 20 40)
# Writes docs/bench/dem_vs_liggghts.csv and prints a table (particle-steps per second, 1 core).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
peer=$(cd "${1:-$root/../shared/peers/liggghts-bed}" && pwd)
build=$(cd "${2:-$root/build}" && pwd)
shift $(( $# > 2 ? 2 : $# )) || true
sizes=${*:-10 20 40}
command -v liggghts >/dev/null || { echo "liggghts not found (apt-get install liggghts)"; exit 2; }
[ -x "$build/bench/bench_dem_bed" ] || { echo "no $build/bench/bench_dem_bed"; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$peer"/. "$work"/
chmod -R u+w "$work"
mkdir -p "$root/docs/bench"
out="$root/docs/bench/dem_vs_liggghts.csv"
echo "date,machine,n,round,ibdem_bed_ps,ibdem_bed_ps_repeat,liggghts_bed_ps,liggghts_bed_ps_repeat,load1" > "$out"
machine="$(nproc) cores; $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
for nxy in $sizes; do
  n=$((nxy * nxy * 20))
  (cd "$work" && /usr/bin/python3 make_bed.py "$nxy" "$nxy" 20 >/dev/null)
  for round in 1 2; do
    load=$(cut -d' ' -f1 /proc/loadavg)
    ib=$(OMP_NUM_THREADS=1 "$build/bench/bench_dem_bed" "$nxy" "$nxy" 20 --data "$work/bed_$n.data" | grep '^csv,[0-9]' | cut -d, -f5,6)
    (cd "$work" && liggghts -in in.bed -var data "bed_$n.data" -log none -echo none -nocite > "log.$n.$round" 2>&1)
    lg=$(grep -o "Loop time of [0-9.e+-]* on 1 procs for [0-9]* steps" "$work/log.$n.$round" | tail -n 2 |
         awk -v n="$n" '{printf "%s%.4g", (NR>1?",":""), n*$9/$4}')
    echo "$(date -u +%F),$machine,$n,$round,$ib,$lg,$load" >> "$out"
  done
done
/usr/bin/python3 - "$out" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("%8s %6s %14s %14s %7s" % ("grains", "round", "ibdem p-st/s", "LIGGGHTS p-st/s", "ratio"))
for r in rows:
    ib = max(float(r["ibdem_bed_ps"]), float(r["ibdem_bed_ps_repeat"]))
    lg = max(float(r["liggghts_bed_ps"]), float(r["liggghts_bed_ps_repeat"]))
    print("%8s %6s %14.4g %14.4g %7.2f" % (r["n"], r["round"], ib, lg, ib / lg))
PY
