#!/usr/bin/env bash
# run.sh: the measured stability range behind `ibdem check`'s warnings (app/preflight.cpp,
# stability_warnings) in one command; writes docs/validation/stability.{csv,md}.
#   1. the fluid step: water alone through the paper's elbow (cases/elbow_fluid.toml), h = 1 mm,
#      U = 0.1 m/s, density 1 kg/m3 and the viscosity set to give the cell Peclet number
#      Pe_h = U h / nu in {1e2, 1e3, 1e4, 1e6}; fixed steps at the Courant number
#      C = 2 U dt / h in {0.1, 0.2, 0.3, 0.4, 0.5}, and the adaptive step (fluid.cfl = 0.3) at
#      dt = 2.5 ms; 400 fluid steps from rest each; stable = finished with finite fields;
#   2. the coupling: the paper's Case II (cases/paper/case_II.toml), 0.3 s (300 fluid steps),
#      grains of 100, 300 and 500 kg/m3 (rho_s / rho_f = 0.1, 0.3, 0.5), and at 0.1 with the
#      internal-fluid term off and with half the fluid step.
# One thread per run, one run at a time: about 40 min on one core of the 2-core machine.
# Environment: IBDEM (the binary, default build/src/app/ibdem), RUNS (run folders, default
# build/stability_runs), SKIP_RUNS=1 (only write the tables from RUNS).
set -uo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
IBDEM="${IBDEM:-$ROOT/build/src/app/ibdem}"
RUNS="${RUNS:-$ROOT/build/stability_runs}"
CSV="$ROOT/docs/validation/stability.csv"
mkdir -p "$RUNS"
py() { /usr/bin/python3 -c "print($1)"; }

fluid_run() {  # name pe courant|adaptive
  local name=$1 pe=$2 co=$3 u=0.1 h=0.001 dt extra=()
  local nu; nu=$(py "$u*$h/$pe")
  if [ "$co" = adaptive ]; then dt=0.0025; extra=(--set fluid.step_control='"adaptive"');
  else dt=$(py "$co*$h/(2*$u)"); fi
  local end; end=$(py "400*$dt")
  rm -rf "$RUNS/$name"
  OMP_NUM_THREADS=1 "$IBDEM" run "$ROOT/cases/elbow_fluid.toml" --out "$RUNS/$name" \
    --set inlet.velocity=$u --set fluid.viscosity="$nu" --set fluid.density=1.0 \
    --set time.fluid_step="$dt" --set time.end="$end" --set output.every="$end" \
    --set output.fluid_every=0 --set output.average_start=inf --set output.checkpoint_every="$end" \
    "${extra[@]}" > "$RUNS/$name.log" 2>&1
}

coupled_run() {  # name density [--set ...]
  local name=$1 rho=$2; shift 2
  rm -rf "$RUNS/$name"
  OMP_NUM_THREADS=1 "$IBDEM" run "$ROOT/cases/paper/case_II.toml" --out "$RUNS/$name" \
    --set time.end=0.3 --set output.every=0.01 --set output.checkpoint_every=0.3 \
    --set output.fluid_every=0 --set particles.density="$rho" "$@" > "$RUNS/$name.log" 2>&1
}

if [[ "${SKIP_RUNS:-0}" != 1 ]]; then
  for pe in 100 1000 10000 1000000; do
    for co in 0.1 0.2 0.3 0.4 0.5 adaptive; do fluid_run "fluid_pe${pe}_c${co}" $pe $co; done
  done
  coupled_run coupled_rho100 100.0
  coupled_run coupled_rho300 300.0
  coupled_run coupled_rho500 500.0
  coupled_run coupled_rho100_nointernal 100.0 --set coupling.internal_fluid=false
  coupled_run coupled_rho100_halfstep 100.0 --set time.fluid_step=0.0005 --set time.dem_substeps=25
fi
/usr/bin/python3 "$ROOT/validation/stability/summarize.py" "$RUNS" "$CSV"
