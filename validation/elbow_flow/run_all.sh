#!/usr/bin/env bash
# run_all.sh: the elbow-flow results of docs/validation/elbow_flow.md in one command: runs the
# case files cases/validation/elbow_flow/U0.06.toml, U0.08.toml, U0.10.toml (water alone at
# h = 1 mm, three flow-through times 0.2304 m / U each, averages over the last two) with
# `ibdem run` one after the other on one thread, measures each run with post.py (profiles,
# secondary flow, pressure drop, the plane y = 0: the files of the former driver elbow_flow),
# copies the CSVs into docs/validation/elbow_flow/ and draws the figures (plot_elbow.py).
#
#   validation/elbow_flow/run_all.sh            # build, run, measure, copy, plot (about 25-30 min)
#   SKIP_BUILD=1 SKIP_RUNS=1 validation/elbow_flow/run_all.sh   # only measure, copy and plot
#   US=0.06 SET="time.end=0.02 output.average_start=0.011" SKIP_COPY=1 RUNS=/tmp/ef \
#     validation/elbow_flow/run_all.sh          # a short check: docs untouched
# Environment: BUILD (build folder, default build), IBDEM (the program, default
# $BUILD/src/app/ibdem), RUNS (run folders, default $BUILD/elbow_runs), US (inlet speeds, default
# "0.06 0.08 0.10": the case files U$U.toml), SET (space-separated key=value overrides given to
# every run with --set), SKIP_COPY=1 (measure only: no copy into docs/, no figures).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
RUNS="${RUNS:-$BUILD/elbow_runs}"
IBDEM="${IBDEM:-$BUILD/src/app/ibdem}"
US="${US:-0.06 0.08 0.10}"
DOCS="$ROOT/docs/validation/elbow_flow"
CASEDIR="$ROOT/cases/validation/elbow_flow"
HERE="$ROOT/validation/elbow_flow"
PY=/usr/bin/python3

if [[ "${SKIP_BUILD:-0}" != 1 ]]; then
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build "$BUILD" -j"${JOBS:-2}" --target ibdem
fi

if [[ "${SKIP_RUNS:-0}" != 1 ]]; then
  mkdir -p "$RUNS"
  sets=()
  for kv in ${SET:-}; do sets+=(--set "$kv"); done
  for U in $US; do
    echo "== U = $U m/s: $CASEDIR/U$U.toml -> $RUNS/U$U.run ($(date -u +%H:%M:%S))"
    start=$(date +%s)
    OMP_NUM_THREADS=1 "$IBDEM" run "$CASEDIR/U$U.toml" --out "$RUNS/U$U.run" --overwrite \
      ${sets[@]+"${sets[@]}"} > "$RUNS/U$U.log" 2>&1
    echo "wall_s $(( $(date +%s) - start ))" > "$RUNS/U$U.wall"
    tail -3 "$RUNS/U$U.log"
  done
fi

# the measurements of each run (post.py: the former driver's files)
for U in $US; do
  $PY "$HERE/post.py" "$RUNS/U$U.run" "$RUNS/U$U" --report-every 10
  [[ -f "$RUNS/U$U.wall" ]] && cat "$RUNS/U$U.wall" >> "$RUNS/U$U/timing.txt"
done
[[ "${SKIP_COPY:-0}" == 1 ]] && exit 0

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
    [[ -f "$RUNS/U$U.run/provenance.json" ]] && cp "$RUNS/U$U.run/provenance.json" "$DOCS/provenance_U$U.json"
  done
fi
$PY "$HERE/plot_elbow.py" --docs "$DOCS" --us $US
