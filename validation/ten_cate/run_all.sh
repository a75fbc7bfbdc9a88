#!/usr/bin/env bash
# run_all.sh: the ten Cate settling-sphere results of docs/validation/ten_cate.md in one command —
# builds ten_cate (Release), runs E1-E4 at 3, 4.5 and 6 cells per diameter and E4 at 12, one
# after the other on one thread, copies each run's summary and a thinned series into
# docs/validation/ten_cate/, then writes the GCI table, the report and the figures
# (validation/ten_cate/summarize.py).
#
#   validation/ten_cate/run_all.sh                               # build, run, copy, report
#   SKIP_BUILD=1 SKIP_RUNS=1 validation/ten_cate/run_all.sh      # only copy and report
# Environment: BUILD (build folder, default build-tencate), RUNS (run folders, default
# $BUILD/ten_cate_runs), TEN_CATE (the binary), CASES (default "E1 E2 E3 E4"), NS (default
# "3 4.5 6"), FINE (runs beyond NS, default "E4:12"), DT_CHECK (case:N:dt runs at smaller steps
# for the time-step sensitivity, default E4 at 3 and 6 cells/d with dt = 5e-4, 2.5e-4, 1e-4 s and
# at 12 with 5e-4 s), EXTRA_ARGS (passed to every run). All 20 runs: about 75 min on one loaded
# core (E4 at 12 cells/d and E4 at 6 with dt = 1e-4 s: 11-13 min each).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
BUILD="${BUILD:-$ROOT/build-tencate}"
RUNS="${RUNS:-$BUILD/ten_cate_runs}"
TEN_CATE="${TEN_CATE:-$BUILD/validation/ten_cate/ten_cate}"
CASES="${CASES:-E1 E2 E3 E4}"
NS="${NS:-3 4.5 6}"
FINE="${FINE-E4:12}"
DT_CHECK="${DT_CHECK-E4:3:0.0005 E4:3:0.00025 E4:3:0.0001 E4:6:0.0005 E4:6:0.00025 E4:6:0.0001 E4:12:0.0005}"
EXTRA_ARGS="${EXTRA_ARGS:-}"
DOCS="$ROOT/docs/validation/ten_cate"
PY=/usr/bin/python3

if [[ "${SKIP_BUILD:-0}" != 1 ]]; then
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DIBDEM_BENCH=OFF > /dev/null
  cmake --build "$BUILD" -j2 --target ten_cate
fi

# one run: case, cells per diameter, name, extra options
run_one() {
  local c=$1 n=$2 name=$3
  shift 3
  local out="$RUNS/$name"
  echo "== $name: case $c, $n cells per diameter $* -> $out"
  mkdir -p "$out"
  # shellcheck disable=SC2086
  OMP_NUM_THREADS=1 "$TEN_CATE" --case "$c" --cells_per_diameter "$n" --out "$out" \
    $EXTRA_ARGS "$@" > "$RUNS/$name.log" 2>&1
  tail -1 "$RUNS/$name.log"
}

NAMES=()
if [[ "${SKIP_RUNS:-0}" != 1 ]]; then
  mkdir -p "$RUNS"
  for n in $NS; do
    for c in $CASES; do
      run_one "$c" "$n" "${c}_N$n"
    done
  done
  for cn in $FINE; do
    run_one "${cn%%:*}" "${cn##*:}" "${cn%%:*}_N${cn##*:}"
  done
  for cnd in $DT_CHECK; do
    IFS=: read -r c n dt <<< "$cnd"
    run_one "$c" "$n" "${c}_N${n}_dt$dt" --dt "$dt"
  done
fi

# copy: summaries, options and the series thinned to at most ~600 rows (u_max is taken from the
# full series, in summary.txt)
mkdir -p "$DOCS"
for d in "$RUNS"/*/; do
  name=$(basename "$d")
  [[ -f "$d/summary.txt" ]] || { echo "skip $name (no summary: unfinished)"; continue; }
  cp "$d/summary.txt" "$DOCS/summary_$name.txt"
  cp "$d/options.txt" "$DOCS/options_$name.txt"
  rows=$(wc -l < "$d/series.csv")
  k=$(( (rows + 599) / 600 ))
  awk -v k="$k" -v last="$rows" 'NR == 1 || (NR - 2) % k == 0 || NR == last' "$d/series.csv" \
    > "$DOCS/series_$name.csv"
done
# the provenance of these runs (summarize.py prints it; docs/dev/docs.md): this machine, written
# only when the runs were made here; each run's provenance.json where the driver wrote one
if [[ "${SKIP_RUNS:-0}" != 1 ]]; then
  {
    echo "version = $(git -C "$ROOT" describe --always --dirty 2>/dev/null || echo not recorded)"
    echo "machine = $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores"
    echo "threads = 1"
    echo "dates = $(date -u +%F) (each run's date in its summary_*.txt)"
    echo "command = validation/ten_cate/run_all.sh"
  } > "$DOCS/provenance.txt"
  for d in "$RUNS"/*/; do
    [[ -f "$d/provenance.json" ]] && cp "$d/provenance.json" "$DOCS/provenance_$(basename "$d").json"
  done
fi
$PY "$ROOT/validation/ten_cate/summarize.py" --docs "$DOCS" \
  --data "$ROOT/validation/ten_cate/data" --out "$ROOT/docs/validation"
