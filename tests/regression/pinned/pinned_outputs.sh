#!/usr/bin/env bash
# Results do not move (issue "One coupled step"): three short cases, the DEM alone, the fluid
# alone and the resolved coupling, run on one thread; the SHA-256 of their series.csv, exits.csv
# and last particle dump (or, for the fluid, the last fluid image) must equal the pinned values
# in expected.sha256, recorded before the coupled step and the settings were restructured.
# A change of a last digit anywhere in the physics shows here. If a change is intended, say why
# in the commit and re-pin:  PIN=1 tests/regression/pinned/pinned_outputs.sh build/src/app/ibdem .
# Oracle: bit-for-bit equality with the pinned hashes.
set -uo pipefail
ibdem=$1
src=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
"$ibdem" run "$src/cases/elbow_dem.toml" --out "$work/dem" --threads 1 \
  --set time.end=0.3 --set insertion.rate=200.0 --set output.every=0.05 > /dev/null || exit 1
"$ibdem" run "$src/cases/elbow_fluid.toml" --out "$work/fluid" --threads 1 \
  --set grid.cell_size=0.002 --set time.end=0.05 --set output.every=0.01 \
  --set output.fluid_every=0.05 --set output.average_start=0.0 > /dev/null || exit 1
"$ibdem" run "$src/cases/paper/case_II.toml" --out "$work/resolved" --threads 1 \
  --set time.end=0.03 --set insertion.rate=1000.0 --set output.every=0.01 \
  --set output.fluid_every=0 --set output.average_start=inf > /dev/null || exit 1
files() {
  for r in dem resolved; do
    echo "$r/series.csv" "$r/exits.csv" "$r/dump/$(ls "$work/$r/dump" | sort | tail -n 1)"
  done
  echo fluid/series.csv "fluid/vtk/$(ls "$work/fluid/vtk" | grep '^fluid_0' | sort | tail -n 1)" \
    fluid/fluid_mean.vti
}
actual=$(cd "$work" && for f in $(files); do sha256sum "$f"; done | sed 's/dump\/particles\.[0-9]*\.txt/dump\/last/; s/vtk\/fluid_[0-9]*\.vti/vtk\/last/')
if [ "${PIN:-0}" = 1 ]; then
  echo "$actual" > "$here/expected.sha256"
  echo "pinned:"; cat "$here/expected.sha256"; exit 0
fi
if diff <(echo "$actual") "$here/expected.sha256"; then
  echo "every pinned output is bit-identical"
else
  echo "FAIL: outputs moved (< now, > pinned)"; exit 1
fi
