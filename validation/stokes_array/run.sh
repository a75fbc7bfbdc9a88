#!/usr/bin/env bash
# run.sh: Stokes flow through a simple cubic array of fixed spheres (Zick & Homsy 1982), the
# verification of tests/verification/coupling_stokes_array run as a case file through `ibdem run`
# (cases/verification/stokes_array/array.toml) at N cells per period (default "12 16"): for each
# N the cell size L/N, the viscosity that holds the slip number tau0 nu / h^2 = 0.06, the body
# acceleration 1e-4 nu and the sphere centres (off the cell vertex by (0.13, -0.21, 0) h) are set
# with --set; then post.py reads each run folder (traces.csv: the force on each sphere; the last
# fluid image: the mean velocity) and writes docs/validation/stokes_array.{csv,md}.
#   validation/stokes_array/run.sh                 # both runs (~5-15 min each on one core)
#   NS="16" validation/stokes_array/run.sh
# Environment: IBDEM (the program, default build/src/app/ibdem), RUNS (default runs/stokes_array).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
IBDEM="${IBDEM:-$ROOT/build/src/app/ibdem}"
RUNS="${RUNS:-$ROOT/runs/stokes_array}"
NS="${NS:-12 16}"
CASE="$ROOT/cases/verification/stokes_array/array.toml"
mkdir -p "$RUNS"
for n in $NS; do
  mapfile -t sets < <(/usr/bin/python3 "$ROOT/validation/stokes_array/post.py" --sets "$n")
  args=()
  for s in "${sets[@]}"; do args+=(--set "$s"); done
  echo "== N = $n: $IBDEM run $CASE --out $RUNS/N$n ${args[*]}"
  OMP_NUM_THREADS=1 "$IBDEM" run "$CASE" --out "$RUNS/N$n" --overwrite "${args[@]}"
done
/usr/bin/python3 "$ROOT/validation/stokes_array/post.py" --runs "$RUNS" --docs "$ROOT/docs/validation" $NS
