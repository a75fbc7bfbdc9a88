#!/usr/bin/env bash
# The output folder of a real run opens with real readers: a short elbow run, then every .pvd
# with the .vtp files it names is read by VTK's XML readers (python3-vtk9, the readers ParaView
# uses) and every LAMMPS dump frame is parsed (tests/tools/check_vtk.py); the particle count of
# the last VTK frame must equal the `grains` column of the last row of series.csv.
# Then a short fluid run (coupling.mode = "fluid", D/h = 10): every .pvd and .vti opens with
# VTK's readers; the inflow flux equals U pi D^2 / 4 (the solver scales the inflow faces to it)
# and the outflow flux equals it to the Poisson tolerance (mass conservation); the image's
# fluid cells number what the log reports; the y = 0 slice is the mean of the two cell layers
# either side of y = 0 (the elbow's box is centred on y = 0); the time-averaged fluid fraction
# is exactly 1 in the fluid (no grains).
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
for want in ["id", "radius", "velocity", "angular_velocity", "force", "insertion_time", "inlet_quadrant",
             "fluid_force", "fluid_torque"]:
    assert want in names, f"missing point array {want}: {names}"
PY
echo "ok: $(grep -c . "$work/check.log") files read"

export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
"$ibdem" run "$src/cases/elbow_dem.toml" --out "$work/fluid" --set coupling.mode=fluid \
  --set grid.cell_size=0.00254 --set time.end=0.1 --set output.every=0.05 \
  --set output.fluid_every=0.05 --set output.average_start=0.05 > "$work/fluid.log"
/usr/bin/python3 "$src/tests/tools/check_vtk.py" "$work/fluid" "$work/fluid/fluid_mean.vti" \
  "$work/fluid/fluid_mean_y0.vti" > "$work/check_fluid.log"
/usr/bin/python3 - "$work/fluid" <<'PY'
import csv, math, re, sys
import numpy as np
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy
run = sys.argv[1]
def read(name):
    r = vtkXMLImageDataReader(); r.SetFileName(f"{run}/{name}"); r.Update()
    d = r.GetOutput()
    nx, ny, nz = (n - 1 for n in d.GetDimensions())
    cd = d.GetCellData()
    arr = {cd.GetArrayName(i): vtk_to_numpy(cd.GetArray(i)) for i in range(cd.GetNumberOfArrays())}
    return d, (nx, ny, nz), arr
rows = list(csv.DictReader(open(f"{run}/series.csv")))
q_exact = 0.06 * math.pi * 0.0254 ** 2 / 4
for r in rows:
    q_in, q_out = float(r["flow_rate_inlet"]), float(r["flow_rate_outlet"])
    assert abs(q_in - q_exact) <= 1e-12 * q_exact, f"inflow {q_in} != {q_exact}"
    if float(r["time"]) > 0:
        assert abs(q_out - q_in) <= 1e-6 * q_in, f"outflow {q_out} != inflow {q_in}"
        assert int(r["poisson_iterations"]) > 0 and float(r["pressure_drop"]) > 0
fluid_cells = int(re.search(r"(\d+) fluid cells", open(f"{run}/log.txt").read()).group(1))
d, (nx, ny, nz), box = read("vtk/fluid_000000100.vti")
ff = box["fluid_fraction"]
assert set(np.unique(ff)) <= {0.0, 1.0} and int(ff.sum()) == fluid_cells, (ff.sum(), fluid_cells)
s, (sx, sy, sz), y0 = read("vtk/fluid_y0_000000100.vti")
h = d.GetSpacing()[1]
assert (sx, sy, sz) == (nx, 1, nz) and abs(s.GetOrigin()[1] + 0.5 * h) < 1e-15, s.GetOrigin()
for name in ("velocity", "pressure", "fluid_fraction"):
    a = box[name].reshape((nz, ny, nx, -1))
    want = 0.5 * (a[:, ny // 2 - 1] + a[:, ny // 2])
    got = y0[name].reshape((nz, nx, -1))
    assert np.allclose(got, want, rtol=0, atol=1e-15), name
_, _, mean = read("fluid_mean.vti")
assert np.array_equal(mean["mean_fluid_fraction"], ff), "mean fluid fraction != fluid fraction"
print(f"fluid: {fluid_cells} fluid cells, {len(rows)} rows, fluxes and slice agree")
PY
echo "ok: $(grep -c . "$work/check_fluid.log") fluid files read"
