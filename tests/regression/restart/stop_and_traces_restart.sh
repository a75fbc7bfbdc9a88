#!/usr/bin/env bash
# A box case with the new case language, run whole and in two pieces: a grain dropped onto the
# floor of a closed box (DEM alone), traced every DEM step, every contact written, a kinetic-
# energy stop and a steadiness stop armed. Oracles: the whole run ends early by its stop
# condition (log line, exit 0, before time.end); a run cut at t = 0.05 s (time.end) and
# continued with --restart and the full time.end ends at the same instant with byte-identical
# series.csv, traces.csv and contacts.csv (the trace rows at the restart instant are neither lost
# nor doubled; the steadiness window survives the checkpoint).
# Would catch: a stop test that is not checkpointed or not at output instants, a traces cut at
# the restart that drops or repeats rows, a contacts.csv not reopened.
set -euo pipefail
ibdem=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/drop.toml" <<'TOML'
title = "one grain dropped onto the floor of a box"
[domain]
kind = "box"
lower = [0.0, 0.0, 0.0]
upper = [0.02, 0.02, 0.02]
[coupling]
mode = "none"
[insertion]
rate = 0.0
[grid]
cell_size = 0.002
[initial]
grains = [{ position = [0.01, 0.01, 0.006], velocity = [0.01, 0.0, 0.0], spin = [0.0, 3.0, 0.0] }]
[stop]
after = 0.02
kinetic_energy_below = 1e-14
steady = "grain0.z"
steady_window = 0.01
steady_tolerance = 1e-12
[time]
end = 0.5
fluid_step = 1e-3
dem_substeps = 50
[output]
every = 0.002
checkpoint_every = 0.01
vtk = false
dump = false
contacts = true
traces = [0]
trace_every = 0.0
TOML
export OMP_NUM_THREADS=1
"$ibdem" run "$work/drop.toml" --out "$work/whole" > "$work/whole.out" 2>&1
grep -q "stop condition at t = " "$work/whole/log.txt" || { echo "FAIL: no stop condition in the log"; cat "$work/whole/log.txt"; exit 1; }
t_stop=$(tail -n 1 "$work/whole/series.csv" | cut -d, -f1)
awk -v t="$t_stop" 'BEGIN { exit !(t > 0.02 && t < 0.5) }' || { echo "FAIL: stopped at $t_stop"; exit 1; }
"$ibdem" run "$work/drop.toml" --out "$work/cut" --set time.end=0.05 > /dev/null 2>&1
"$ibdem" run "$work/drop.toml" --restart "$work/cut" > /dev/null 2>&1
for f in series.csv traces.csv contacts.csv; do
  cmp "$work/whole/$f" "$work/cut/$f" || { echo "FAIL: $f differs after the restart"; exit 1; }
done
rows=$(wc -l < "$work/whole/traces.csv")
echo "ok: stopped at t = $t_stop s ($(grep -o 'stop condition.*' "$work/whole/log.txt" | head -c 120)...); restart at 0.05 s byte-identical ($rows trace rows)"
