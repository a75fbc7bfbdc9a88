#!/usr/bin/env bash
# The output folder of a real run opens with real readers: a short elbow run, then every .pvd
# with the .vtp files it names is read by VTK's XML readers (python3-vtk9, the readers ParaView
# uses) and every LAMMPS dump frame is parsed (tests/tools/check_vtk.py); the particle count of
# the last VTK frame must equal the `grains` column of the last row of series.csv.
# Oracle: the readers accept the files and the counts agree exactly.
set -euo pipefail
ibdem=$1
src=$2
if ! /usr/bin/python3 -c "import vtkmodules.vtkIOXML" 2>/dev/null; then
  echo "SKIP: /usr/bin/python3 cannot import vtk (apt-get install python3-vtk9)"; exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$ibdem" run "$src/cases/elbow_dem.toml" --out "$work/run" --set time.end=0.5 --set output.every=0.1 \
  --set insertion.rate=100 > "$work/log"
/usr/bin/python3 "$src/tests/tools/check_vtk.py" "$work/run" > "$work/check.log"
last_vtp=$(ls "$work/run/vtk" | grep '^particles_' | tail -n 1)
/usr/bin/python3 - "$work/run/vtk/$last_vtp" "$work/run/series.csv" <<'PY'
import csv, sys
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
r = vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()
n_vtk = r.GetOutput().GetNumberOfPoints()
rows = list(csv.DictReader(open(sys.argv[2])))
n_csv = int(rows[-1]["grains"])
print(f"last frame: {n_vtk} points in VTK, {n_csv} grains in series.csv")
assert n_vtk == n_csv and n_vtk > 0, "particle counts disagree"
names = [r.GetOutput().GetPointData().GetArrayName(i) for i in range(r.GetOutput().GetPointData().GetNumberOfArrays())]
for want in ["id", "radius", "velocity", "angular_velocity", "force", "insertion_time", "inlet_quadrant"]:
    assert want in names, f"missing point array {want}: {names}"
PY
echo "ok: $(grep -c . "$work/check.log") files read"
