#!/usr/bin/env bash
# run_convergence.sh: does the fixed-sphere drag converge to Brown & Lawler under refinement?
# The product's forcing (coupling.forcing_time = tau0 = 1 ms, whose effective sphere does not
# depend on the time step) at 6 and 12 cells per diameter for Re = 5, 10, 20, 50, 100, 200, 500
# and 700, and at 16 for Re = 100 (Re >= 500 shed vortices and reach no steady state: they run
# 40 d/U and average the last 10 d/U, about two shedding periods); the main domain of run_all.sh (W = 8 d periodic, 4 d + 8 d). convergence.py
# writes docs/validation/drag_convergence.{md,csv}: C_D, its error against Brown & Lawler, the
# same after run_all.sh's domain factors (docs/validation/drag_sphere.csv), and at Re = 100 the
# observed order and the extrapolated C_D of the 6 / 12 / 16 series. One thread a run, about
# 90 min on one core of the 2-core VM.
#
#   validation/drag_sphere/run_convergence.sh            # build, run, tabulate
#   SKIP_BUILD=1 SKIP_RUNS=1 validation/drag_sphere/run_convergence.sh   # only tabulate
# Environment: BUILD (default build-drag), RUNS (default $BUILD/drag_convergence), DRAG_SPHERE.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
BUILD="${BUILD:-$ROOT/build-drag}"
RUNS="${RUNS:-$BUILD/drag_convergence}"
DRAG_SPHERE="${DRAG_SPHERE:-$BUILD/validation/drag_sphere/drag_sphere}"
DOCS="${DOCS:-$ROOT/docs/validation}"

if [[ "${SKIP_BUILD:-0}" != 1 ]]; then
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DIBDEM_BENCH=OFF > /dev/null
  cmake --build "$BUILD" -j2 --target drag_sphere
fi
runs=()
for cpd in 6 12; do for re in 5 10 20 50 100 200 500 700; do runs+=("$cpd $re"); done; done
runs+=("16 100")
if [[ "${SKIP_RUNS:-0}" != 1 ]]; then
  mkdir -p "$RUNS"
  for r in "${runs[@]}"; do
    read -r cpd re <<< "$r"
    out="$RUNS/c${cpd}_re${re}"
    [[ -f "$out/summary.txt" ]] && { echo "c${cpd}_re${re}: done before"; continue; }
    echo "c${cpd}_re${re} ..."
    stop=(--t_end 80 --avg 3)
    [[ $re -ge 500 ]] && stop=(--t_end 40 --avg 10)
    OMP_NUM_THREADS=1 "$DRAG_SPHERE" --re "$re" --cpd "$cpd" "${stop[@]}" --t_min 10 --window 3 \
      --tol 5e-4 --forcing_time 0.001 --out "$out" > "$out.log" 2>&1
    tail -1 "$out.log"
  done
fi
/usr/bin/python3 "$ROOT/validation/drag_sphere/convergence.py" --runs "$RUNS" --docs "$DOCS"
