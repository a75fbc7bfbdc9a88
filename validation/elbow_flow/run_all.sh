#!/usr/bin/env bash
# run_all.sh: the elbow-flow results of docs/validation/elbow_flow.md in one command — builds
# elbow_flow (Release), runs water at U = 0.06, 0.08, 0.10 m/s at h = 1 mm one after the other on
# one thread (three flow-through times 0.2304 m / U each; averages over the last two), then copies
# the CSVs into docs/validation/elbow_flow/ and draws the figures.
#
#   validation/elbow_flow/run_all.sh            # build, run, copy, plot (about 25-30 min)
#   SKIP_BUILD=1 SKIP_RUNS=1 validation/elbow_flow/run_all.sh   # only copy and plot
# Environment: BUILD (build folder, default build-analysis), RUNS (run folders, default
# $BUILD/elbow_runs), ELBOW_FLOW (the binary, default $BUILD/validation/elbow_flow/elbow_flow),
# H (cell size, default 0.001), US (inlet speeds, default "0.06 0.08 0.10").
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
BUILD="${BUILD:-$ROOT/build-analysis}"
RUNS="${RUNS:-$BUILD/elbow_runs}"
ELBOW_FLOW="${ELBOW_FLOW:-$BUILD/validation/elbow_flow/elbow_flow}"
H="${H:-0.001}"
US="${US:-0.06 0.08 0.10}"
DOCS="$ROOT/docs/validation/elbow_flow"
PY=/usr/bin/python3

if [[ "${SKIP_BUILD:-0}" != 1 ]]; then
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DIBDEM_BENCH=OFF > /dev/null
  cmake --build "$BUILD" -j2 --target elbow_flow
fi

if [[ "${SKIP_RUNS:-0}" != 1 ]]; then
  mkdir -p "$RUNS"
  for U in $US; do
    # one flow-through time: the centreline length 0.2304 m over U
    T=$($PY -c "print(0.2304 / $U)")
    T_END=$($PY -c "print(round(3 * $T, 6))")
    OUT="$RUNS/U$U"
    echo "== U = $U m/s: t_end = $T_END s, averages from $T s -> $OUT"
    start=$(date +%s)
    OMP_NUM_THREADS=1 "$ELBOW_FLOW" --U "$U" --h "$H" --t_end "$T_END" --average_from "$T" \
      --report_every 10 --slice_every 0.5 --vtk_mean 1 --out "$OUT" > "$RUNS/U$U.log" 2>&1
    echo "wall_s $(( $(date +%s) - start ))" >> "$OUT/timing.txt"
    tail -12 "$RUNS/U$U.log"
  done
fi

mkdir -p "$DOCS"
for U in $US; do
  OUT="$RUNS/U$U"
  for f in profiles pressure_drop dean_summary series; do
    cp "$OUT/$f.csv" "$DOCS/${f}_U$U.csv"
  done
  # the secondary flow at the elbow exit only, and the plane y = 0 (the time-averaged field)
  awk -F, 'NR == 1 || $1 == "exit"' "$OUT/dean.csv" > "$DOCS/dean_exit_U$U.csv"
  cp "$OUT/slice_y0.csv" "$DOCS/slice_y0_U$U.csv"
  cp "$OUT/timing.txt" "$DOCS/timing_U$U.txt"
done
# the provenance of these runs (plot_elbow.py prints it in tables.md; docs/dev/docs.md): this
# machine, written only when the runs were made here; each run's provenance.json where written
if [[ "${SKIP_RUNS:-0}" != 1 ]]; then
  {
    echo "version = $(git -C "$ROOT" describe --always --dirty 2>/dev/null || echo not recorded)"
    echo "machine = $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores"
    echo "threads = 1"
    echo "dates = $(date -u +%F)"
    echo "command = validation/elbow_flow/run_all.sh"
  } > "$DOCS/provenance.txt"
  for U in $US; do
    [[ -f "$RUNS/U$U/provenance.json" ]] && cp "$RUNS/U$U/provenance.json" "$DOCS/provenance_U$U.json"
  done
fi
$PY "$ROOT/validation/elbow_flow/plot_elbow.py" --docs "$DOCS" --us $US
