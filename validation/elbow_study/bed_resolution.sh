#!/usr/bin/env bash
# Does the elbow bed of Case II rest on a finer grid? (issue "The elbow study": at 6 cells per
# diameter ibdem's bed in the elbow slides at ~7 mm/s and renews itself, where the paper's
# CFDEM bed is a resting lattice; the fixed-sphere drag at 6 cells/d is 6-17 % high and
# converges under refinement, docs/validation/drag_convergence.md.) From the 10-s checkpoint of
# a finished Case II run (SOURCE, default runs/paper/case_II), two continuations at the same
# inflow (U = 0.06 m/s, Gamma = 50 /s) to t = END (default 13 s), both started the same way
# (initial.from: the grains, contact histories and insertion sequence of t = 10 s, the fluid
# velocity resampled, the pressure afresh):
#   cpd6   the paper's grid, h = d/6 = 1 mm, dt = 1 ms, 50 DEM sub-steps (the control);
#   cpd12  h = d/12 = 0.5 mm (8x the cells), dt = 0.5 ms (same Courant number), 25 DEM
#          sub-steps (the same DEM step, 2e-5 s).
# and a sensitivity to friction (not a fit: the paper's mu = 0.25 stays the model): cpd6 with
#   mu = 0.35 and 0.5 for every contact (particles.friction = wall.friction; a grain-wall pair
#   takes the smaller of the two), runs mu0.35 and mu0.5 (FRICTION="" skips them).
# Then scripts/analysis/settled.py on each (elbow bed over the last DRIFT s, default 2 s: the
# first second lets the flow adapt to the grid) and bed_resolution.py's table
# (docs/elbow-study/bed_resolution.{md,csv}). On one thread each, with the two runs side by
# side on the 2-core VM: cpd6 3-7 min, cpd12 ~1 h (52 min measured, two to three jobs on the
# two cores).
#
#   bash validation/elbow_study/bed_resolution.sh            # both runs, then the table
#   SKIP_RUNS=1 bash validation/elbow_study/bed_resolution.sh   # only the analyses and table
# Environment: IBDEM_EXE (default: build/ built here), SOURCE, OUT (default runs/bed_resolution),
# END, DRIFT.
set -euo pipefail
cd "$(dirname "$0")/../.."
SOURCE=${SOURCE:-runs/paper/case_II}
OUT=${OUT:-runs/bed_resolution}
END=${END:-13.0}
DRIFT=${DRIFT:-2.0}
FRICTION=${FRICTION-0.35 0.5}
exe=${IBDEM_EXE:-}
if [ -z "$exe" ] && [ "${SKIP_RUNS:-0}" != 1 ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j"$(nproc)" --target ibdem >/dev/null
  exe=./build/src/app/ibdem
fi
[ -e "$SOURCE/checkpoints" ] || { echo "bed_resolution: no checkpoints in $SOURCE" >&2; exit 2; }
mkdir -p "$OUT"
common=(--set "initial.from=\"$(cd "$SOURCE" && pwd)\"" --set "time.end=$END"
        --set output.average_start=11.0 --set output.checkpoint_every=0.25)
run_one() {  # NAME EXTRA_SET...: run (or continue) one continuation
  local n=$1 dir="$OUT/$1" t0 t1
  shift
  [ -f "$dir/wall_time.txt" ] && { echo "$n: finished before"; return; }
  t0=$(date +%s)
  if [ -e "$dir/checkpoints/latest" ]; then
    OMP_NUM_THREADS=1 "$exe" run cases/paper/case_II.toml "${common[@]}" "$@" --restart "$dir" \
      > "$OUT/$n.console" 2>&1
  else
    OMP_NUM_THREADS=1 "$exe" run cases/paper/case_II.toml "${common[@]}" "$@" --out "$dir" \
      > "$OUT/$n.console" 2>&1
  fi
  t1=$(date +%s)
  printf 'wall_time_s = %s\nthreads = 1\nfinished = %s\nmachine = %s, %s cores\n' "$((t1 - t0))" \
    "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)" \
    "$(nproc)" > "$dir/wall_time.txt"
  echo "$n: $((t1 - t0)) s"
}
if [ "${SKIP_RUNS:-0}" != 1 ]; then
  run_one cpd6 &
  run_one cpd12 --set grid.cells_per_diameter=12.0 --set time.fluid_step=5.0e-4 \
    --set time.dem_substeps=25 &
  wait
  for mu in $FRICTION; do
    run_one "mu$mu" --set "particles.friction=$mu" --set "wall.friction=$mu"
  done
fi
py=/usr/bin/python3
# the source itself over its own last DRIFT s (its analysis folder left as it is)
$py scripts/analysis/settled.py "$SOURCE" --drift-window "$DRIFT" --out "$OUT/source_analysis" \
  > /dev/null
for n in cpd6 cpd12 $(for mu in $FRICTION; do echo "mu$mu"; done); do
  $py scripts/analysis/settled.py "$OUT/$n" --drift-window "$DRIFT" > /dev/null
done
$py validation/elbow_study/bed_resolution.py --source "$SOURCE" --runs "$OUT" --drift "$DRIFT" \
  --docs docs/elbow-study $(for mu in $FRICTION; do echo "mu$mu"; done)
