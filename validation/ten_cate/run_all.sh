#!/usr/bin/env bash
# run_all.sh: the ten Cate settling-sphere results of docs/validation/ten_cate.md in one command —
# runs the case files cases/validation/ten_cate/E1.toml ... E4.toml with `ibdem run` at 3, 4.5 and
# 6 cells per diameter and E4 at 12, plus E4 at smaller steps, one after the other on one thread;
# post.py turns each run folder into the summary, options and thinned series in
# docs/validation/ten_cate/; summarize.py writes the GCI table, the report and the figures.
#
#   validation/ten_cate/run_all.sh                       # run, post-process, report
#   SKIP_RUNS=1 validation/ten_cate/run_all.sh           # post-process the run folders, report
#   SKIP_RUNS=1 SKIP_POST=1 validation/ten_cate/run_all.sh   # only the report from docs/
# Environment: IBDEM (the program, default build/src/app/ibdem), RUNS (run folders, default
# build/ten_cate_runs), CASES (default "E1 E2 E3 E4"), NS (default "3 4.5 6"), FINE (runs beyond
# NS, default "E4:12"), DT_CHECK (case:N:dt runs at smaller steps for the time-step sensitivity,
# default E4 at 3 and 6 cells/d with dt = 5e-4, 2.5e-4, 1e-4 s and at 12 with 5e-4 s), EXTRA_SET
# (more --set key=value, for every run), DOCS (default docs/validation/ten_cate) and REPORT
# (default docs/validation): where the stored outputs and the report go. All 20 runs: about 75 min on one loaded core (E4 at 12
# cells/d and E4 at 6 with dt = 1e-4 s: 11-13 min each).
#
# The step of each run is the old driver's automatic one, dt = min(1e-3 s, 0.2 h/u_inf,
# 0.06 h^2/nu), DEM sub-steps of <= 1e-5 s: 1 ms with 100 sub-steps for every run of NS and FINE
# but E1 at 6 cells/d, whose 0.06 h^2/nu = 0.975 ms (98 sub-steps) E1.toml states itself; a run
# at another step sets time.fluid_step and the keys that must be whole numbers of it.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
IBDEM="${IBDEM:-$ROOT/build/src/app/ibdem}"
RUNS="${RUNS:-$ROOT/build/ten_cate_runs}"
CASES="${CASES:-E1 E2 E3 E4}"
NS="${NS:-3 4.5 6}"
FINE="${FINE-E4:12}"
DT_CHECK="${DT_CHECK-E4:3:0.0005 E4:3:0.00025 E4:3:0.0001 E4:6:0.0005 E4:6:0.00025 E4:6:0.0001 E4:12:0.0005}"
EXTRA_SET="${EXTRA_SET:-}"
DOCS="${DOCS:-$ROOT/docs/validation/ten_cate}"
REPORT="${REPORT:-$ROOT/docs/validation}"
CASEDIR="$ROOT/cases/validation/ten_cate"
PY=/usr/bin/python3

# --set of a step dt (s) for case c: the step, its DEM sub-steps (<= 1e-5 s), and the end time,
# output interval, trace interval and checkpoint interval as whole numbers of it (the end: the
# case's, 1.5 x the experiment's end, rounded up to whole steps)
step_sets() {
  local c=$1 dt=$2
  $PY - "$CASEDIR/$c.toml" "$dt" <<'EOF'
import math, sys, tomllib
case = tomllib.load(open(sys.argv[1], "rb"))
dt = float(sys.argv[2])
t_exp_end = {"E1": 4.0553, "E2": 2.5193, "E3": 1.6377, "E4": 1.2050}[
    sys.argv[1].rsplit("/", 1)[-1][:2]]
steps = math.ceil(1.5 * t_exp_end / dt - 1e-9)
sub = max(1, math.ceil(dt / 1e-5 - 1e-9))
print(" ".join("--set %s=%r" % kv for kv in [
    ("time.fluid_step", dt), ("time.dem_substeps", sub), ("time.end", steps * dt),
    ("output.every", dt), ("output.trace_every", dt),
    ("output.checkpoint_every", round(0.5 / dt) * dt)]))
EOF
}

# one run: case, cells per diameter, name, the step (empty: the case file's)
run_one() {
  local c=$1 n=$2 name=$3 dt=${4:-}
  local out="$RUNS/$name" sets=(--set "grid.cells_per_diameter=$n")
  # E1 at 3 and 4.5 cells/d: 1 ms (E1.toml holds its 6-cell step)
  if [[ -z "$dt" && $c == E1 && $n != 6 ]]; then dt=0.001; fi
  # shellcheck disable=SC2207
  [[ -n "$dt" ]] && sets+=($(step_sets "$c" "$dt"))
  # shellcheck disable=SC2206
  for kv in $EXTRA_SET; do sets+=(--set "$kv"); done
  echo "== $name: $c.toml, $n cells per diameter${dt:+, dt = $dt s} -> $out"
  rm -rf "$out"
  OMP_NUM_THREADS=1 "$IBDEM" run "$CASEDIR/$c.toml" --out "$out" "${sets[@]}" \
    > "$RUNS/$name.log" 2>&1
  tail -n 1 "$out/log.txt"
}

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
    run_one "$c" "$n" "${c}_N${n}_dt$dt" "$dt"
  done
fi

# post: each finished run folder -> summary_NAME.txt, options_NAME.txt and series_NAME.csv (the
# record cut at the gap of 0.1 d, thinned to at most ~600 rows; u_max from the full record)
if [[ "${SKIP_POST:-0}" != 1 && -d "$RUNS" ]]; then
  mkdir -p "$DOCS"
  for d in "$RUNS"/*/; do
    name=$(basename "$d")
    grep -q "finished; outputs in" "$d/log.txt" 2>/dev/null ||
      { echo "skip $name (not finished)"; continue; }
    $PY "$ROOT/validation/ten_cate/post.py" "$d" --name "$name" --docs "$DOCS"
    [[ -f "$d/provenance.json" ]] && cp "$d/provenance.json" "$DOCS/provenance_$name.json"
  done
  # the provenance of these runs (summarize.py prints it; docs/dev/docs.md): this machine,
  # written only when the runs were made here
  if [[ "${SKIP_RUNS:-0}" != 1 ]]; then
    {
      echo "version = $("$IBDEM" --version 2>/dev/null | head -n 1 || echo not recorded)"
      echo "machine = $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores"
      echo "threads = 1"
      echo "dates = $(date -u +%F) (each run's date in its summary_*.txt)"
      echo "command = validation/ten_cate/run_all.sh (ibdem run cases/validation/ten_cate/E*.toml)"
    } > "$DOCS/provenance.txt"
  fi
fi
$PY "$ROOT/validation/ten_cate/summarize.py" --docs "$DOCS" \
  --data "$ROOT/validation/ten_cate/data" --out "$REPORT"
