#!/usr/bin/env bash
# run_all.sh: the results of docs/validation/settling_tube.md in one command: runs the case files
# of cases/validation/settling_tube/ with `ibdem run` one after the other on one thread, turns
# each run into the series post.py reads (to_series.py), then writes
# docs/validation/settling_tube.md, settling_tube.csv and the figures settling_tube_*.png:
#   single:   one 6 mm grain released from rest on the axis of a 256 mm tube of still water
#             (2 s; its terminal velocity: paper 0.12 m/s);
#   pack:     48 grains at particle fraction 0.46 released from rest in the same tube (1.5 s;
#             the pack's settling velocity: paper 0.075 m/s);
#   fluidise: 49 grains in a 160 mm tube fluidised by water entering at the bottom at
#             U = 0.03 ... 0.08 m/s, 2.5 s per speed (the bed's void fraction at each U: the
#             Richardson-Zaki fit, paper n = 2.33); the bed reaches the top plane at
#             U = 0.07 (where the run stopped: see the report);
#   fluidise_low: the same bed at U = 0.015, 0.02, 0.025 m/s, 3 s each, 128 mm tube;
#   single_offaxis: as single, released 0.5 mm off the axis (lets the wake break its symmetry);
#   single_paper: as single with the paper's force form, 1 s;
#   single_h075: as single at h = 0.75 mm (d/h = 8) in a 150 mm tube, 0.8 s;
#   single_offaxis_h075: h = 0.75 mm, released 0.375 mm (half a cell) off the axis, 240 mm
#             tube, 1.6 s;
#   fluidise_low_paper: the bed at U = 0.015 and 0.025 m/s, 3 s each, the paper's force form.
# Each case is the file cases/validation/settling_tube/<name>.toml (its header says what it
# sets); the run goes to $RUNS/<name>.run, its series (series.csv, options.txt, timing.txt in the
# former driver's format) to $RUNS/<name>, which post.py reads and copies into results/.
#
#   validation/settling_tube/run_all.sh                          # build, run, post-process (~100 min)
#   SKIP_BUILD=1 SKIP_RUNS=1 validation/settling_tube/run_all.sh # only post-process
#   CASES="single pack" SET="time.end=0.1" SKIP_POST=1 RUNS=/tmp/st \
#     validation/settling_tube/run_all.sh         # a short check (post.py needs the full runs)
# Environment: BUILD (build folder, default build), IBDEM (the program, default
# $BUILD/src/app/ibdem), RUNS (run folders, default $BUILD/tube_runs), CASES (default all nine,
# in the order above), SET (space-separated key=value overrides given to every run with --set),
# DOCS (where post.py writes the page, default docs/validation), RESULTS (where it stores the
# runs' series, default validation/settling_tube/results).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
RUNS="${RUNS:-$BUILD/tube_runs}"
IBDEM="${IBDEM:-$BUILD/src/app/ibdem}"
CASES="${CASES:-single pack fluidise fluidise_low single_offaxis single_h075 single_paper
  single_offaxis_h075 fluidise_low_paper}"
CASEDIR="$ROOT/cases/validation/settling_tube"
HERE="$ROOT/validation/settling_tube"
PY=/usr/bin/python3

if [[ "${SKIP_BUILD:-0}" != 1 ]]; then
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build "$BUILD" -j"${JOBS:-2}" --target ibdem
fi

if [[ "${SKIP_RUNS:-0}" != 1 ]]; then
  mkdir -p "$RUNS"
  sets=()
  for kv in ${SET:-}; do sets+=(--set "$kv"); done
  for c in $CASES; do
    [[ -f "$CASEDIR/$c.toml" ]] || { echo "!! no case file $CASEDIR/$c.toml"; exit 1; }
    echo "== $c -> $RUNS/$c ($(date -u +%H:%M:%S))"
    OMP_NUM_THREADS=1 "$IBDEM" run "$CASEDIR/$c.toml" --out "$RUNS/$c.run" --overwrite \
      ${sets[@]+"${sets[@]}"} > "$RUNS/$c.log" 2>&1 ||
      echo "!! $c failed (see $RUNS/$c.log); its series up to the failure is kept"
    $PY "$HERE/to_series.py" "$RUNS/$c.run" "$RUNS/$c" --name "$c"
    tail -1 "$RUNS/$c.log"
  done
fi

[[ "${SKIP_POST:-0}" == 1 ]] && exit 0
$PY "$HERE/post.py" --runs "$RUNS" --docs "${DOCS:-$ROOT/docs/validation}" --data "$HERE/data" \
  --results "${RESULTS:-$HERE/results}"
