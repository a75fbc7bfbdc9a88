#!/usr/bin/env bash
# run_convergence.sh: does the fixed-sphere drag converge to Brown & Lawler under refinement?
# The product's forcing (coupling.forcing_time = tau0 = 1 ms, whose effective sphere does not
# depend on the time step) at 6 and 12 cells per diameter for Re = 5, 10, 20, 50, 100, 200, 500
# and 700, and at 16 for Re = 100 (Re >= 500 shed vortices and reach no steady state: they run
# 40 d/U and average the last 10 d/U, about two shedding periods); the main domain of
# run_all.sh (W = 8 d periodic, 4 d + 8 d): cases/validation/drag_sphere/sphere.toml with the
# --set of runs.txt's rules (its header): fluid.viscosity = rho U d / Re, the outer step
# min(2 h/U, 0.08 h^2/nu) and the keys that are whole numbers of it (where the viscous bound
# sets the driver's step, that step exactly, one sub-step each; elsewhere about 6 equal
# sub-steps, each at or below the stable step, fill 2 h/U: no driver step record exists for
# these runs, and the product's forcing hardly depends on the step), the steady stop on
# grain0.fluid_fx (window 3 d/U, tolerance 5e-4, from 10 d/U; none for Re >= 500). post.py
# writes each run's summary.txt; convergence.py writes docs/validation/drag_convergence.{md,csv}:
# C_D, its error against Brown & Lawler, the same after run_all.sh's domain factors
# (docs/validation/drag_sphere.csv), and at Re = 100 the observed order and the extrapolated C_D
# of the 6 / 12 / 16 series. One thread a run, about 90 min on one core of the 2-core VM.
#
#   validation/drag_sphere/run_convergence.sh                  # run, tabulate
#   SKIP_RUNS=1 validation/drag_sphere/run_convergence.sh      # only tabulate
# Environment: IBDEM (default build/src/app/ibdem), RUNS (default build/drag_convergence), DOCS.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
IBDEM="${IBDEM:-$ROOT/build/src/app/ibdem}"
RUNS="${RUNS:-$ROOT/build/drag_convergence}"
DOCS="${DOCS:-$ROOT/docs/validation}"
CASE="$ROOT/cases/validation/drag_sphere/sphere.toml"
PY=/usr/bin/python3

# the --set of Re, cells per diameter, end (d/U), steady test (0: none)
sets_of() {
  $PY - "$@" <<'PYEOF'
import math, sys
re_, cpd, t_end, steady = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
D, U, RHO = 6e-3, 0.1, 1000.0
T, h = D / U, D / cpd
mu = RHO * U * D / re_
F = min(2.0 * h / U, 0.08 * h * h / (mu / RHO))
n = math.ceil(t_end * T / F - 1e-9)
s = [("grid.cells_per_diameter", cpd), ("fluid.viscosity", mu), ("coupling.forcing_time", 0.001),
     ("time.end", n * F), ("time.fluid_step", F), ("time.dem_substeps", math.ceil(F / 5e-5 - 1e-9)),
     ("output.every", F), ("output.trace_every", F),
     ("output.checkpoint_every", round(1.2 / F) * F)]
s += [("stop.after", 7 * T), ("stop.steady_window", 3 * T)] if steady == "1" else [("stop.steady", '""')]
print(" ".join("%s=%s" % (k, v if isinstance(v, str) else repr(v)) for k, v in s))
PYEOF
}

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
    if [[ $re -ge 500 ]]; then s=$(sets_of "$re" "$cpd" 40 0); avg=10
    else s=$(sets_of "$re" "$cpd" 80 1); avg=3; fi
    args=()
    for kv in $s; do args+=(--set "$kv"); done
    rm -rf "$out"
    OMP_NUM_THREADS=1 "$IBDEM" run "$CASE" --out "$out" "${args[@]}" > "$out.log" 2>&1
    $PY "$ROOT/validation/drag_sphere/post.py" "$out" --avg "$avg"
  done
fi
$PY "$ROOT/validation/drag_sphere/convergence.py" --runs "$RUNS" --docs "$DOCS"
