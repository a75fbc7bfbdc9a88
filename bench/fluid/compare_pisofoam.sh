#!/usr/bin/env bash
# Fluid throughput of ibdem against OpenFOAM v1912's pisoFoam on the paper's elbow, one core
# each, measured in one sitting and alternating (pisoFoam, ibdem, pisoFoam, ibdem, ...) so that
# the load of the shared machine affects both.
#   pisoFoam: the peer case (shared/peers/openfoam-elbow: body-fitted O-grid, uniform inlet
#     U = 0.06 m/s, fixed outlet pressure, no slip, water nu = 1e-6 m2/s, dt = 1e-3 s, Euler,
#     linear, PISO with 2 correctors, the peer's fvSolution: p GAMG/DICGaussSeidel tol 1e-6
#     relTol 0.05, pFinal relTol 0, U smoothSolver/symGaussSeidel tol 1e-7), on an O-grid level
#     chosen so that its cell count is that of ibdem's elbow at h = 1 mm (Nc = 16 cells per
#     core side, Nr = 7 radial, axial 42/40/85: 117,568 cells against 117,328); serial,
#     -noFunctionObjects, no field output, the peer's malloc setting.
#   ibdem: build/bench/fluid/fluid_elbow_timing (same elbow, h = 1 mm, same U, dt, water;
#     MG-PCG to a relative residual of 1e-8), OMP_NUM_THREADS=1.
# Both start from rest, run WARM untimed steps, then STEPS timed steps. With SPINUP_S > 0 both
# start instead from a flow SPINUP_S seconds old: pisoFoam from the fields of a run of the
# peer's coarse mesh to SPINUP_S (mapFields, untimed), ibdem after SPINUP_S / dt untimed steps. pisoFoam's loop time
# is the wall time between its ExecutionTime lines after step WARM and after step WARM+STEPS
# (bench/fluid/pisofoam_timed.py stamps them as they arrive); ibdem's is a steady clock around
# its step loop. Mesh generation, start-up and mesh reading are excluded from both. Process CPU
# time of the same steps is recorded too (pisoFoam: its ExecutionTime values; ibdem:
# CLOCK_PROCESS_CPUTIME_ID): on a loaded machine it is not inflated by waiting for a core.
# Needs: the `openfoam` Debian package, the peer folder, a Release build with
# fluid_elbow_timing. Nothing in CMake or the tests depends on OpenFOAM.
# Usage: bench/fluid/compare_pisofoam.sh [PEER_DIR] [BUILD_DIR]
#   env: ROUNDS (3), WARM (300), STEPS (200), H (0.001), OF_NC (16), OF_NR (7), SPINUP_S (0),
#        OUT (docs/bench/fluid_vs_pisofoam.csv)
# Writes docs/bench/fluid_vs_pisofoam.csv and prints medians and the ratio.
set -euo pipefail
caller=$PWD  # a relative OUT is the caller's
root=$(cd "$(dirname "$0")/../.." && pwd)
peer=$(cd "${1:-$root/../shared/peers/openfoam-elbow}" && pwd)
build=$(cd "${2:-$root/build}" && pwd)
rounds=${ROUNDS:-3} warm=${WARM:-300} steps=${STEPS:-200} h=${H:-0.001} spinup=${SPINUP_S:-0}
of_nc=${OF_NC:-16} of_nr=${OF_NR:-7}
command -v pisoFoam >/dev/null || { echo "pisoFoam not found (apt-get install openfoam)"; exit 2; }
exe="$build/bench/fluid/fluid_elbow_timing"
[ -x "$exe" ] || { echo "no $exe (cmake -DIBDEM_BENCH=ON, target fluid_elbow_timing)"; exit 2; }
if [ -z "${WM_PROJECT_DIR:-}" ] || [ ! -f "$WM_PROJECT_DIR/etc/controlDict" ]; then
  WM_PROJECT_DIR="$(cd "$(dirname "$(command -v pisoFoam)")/../share/openfoam" && pwd)"
  export WM_PROJECT_DIR
fi
export MALLOC_MMAP_THRESHOLD_=268435456 MALLOC_TRIM_THRESHOLD_=268435456  # as run_case.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case_dir="$work/case"
cp -r "$peer/template" "$case_dir"
chmod -R u+w "$case_dir"
cd "$case_dir"
tend=$(/usr/bin/python3 -c "print('%.6g' % (($warm + $steps) * 1e-3))")
cat > system/caseParams <<EOP
Uin 0.06; endTime $tend; avgStart 1e9; writeInterval 1e9;
EOP
/usr/bin/python3 - "$peer/scripts" "$of_nc" "$of_nr" > system/blockMeshDict <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import elbow
elbow.LEVELS["bench"] = (int(sys.argv[2]), int(sys.argv[3])) + elbow.LEVELS["medium"][2:]
sys.stdout.write(elbow.blockmesh_dict("bench"))
PY
blockMesh > log.blockMesh 2>&1
/usr/bin/python3 "$peer/scripts/elbow.py" bend . 2>> log.blockMesh
checkMesh > log.checkMesh 2>&1
grep -q "Mesh OK" log.checkMesh || { echo "checkMesh failed"; tail -20 log.checkMesh; exit 1; }
of_cells=$(awk '$1 == "cells:" {print $2; exit}' log.checkMesh)
cp -r 0.orig 0
ib_warm=$warm
if /usr/bin/python3 -c "import sys; sys.exit(0 if $spinup > 0 else 1)"; then
  spin="$work/spin"   # the peer's coarse mesh, run from rest to SPINUP_S
  cp -r "$peer/template" "$spin"
  chmod -R u+w "$spin"
  (cd "$spin" &&
   echo "Uin 0.06; endTime $spinup; avgStart 1e9; writeInterval $spinup;" > system/caseParams &&
   /usr/bin/python3 "$peer/scripts/elbow.py" blockmesh coarse > system/blockMeshDict &&
   blockMesh > log.blockMesh 2>&1 && /usr/bin/python3 "$peer/scripts/elbow.py" bend . &&
   cp -r 0.orig 0 && echo "spin-up: pisoFoam, coarse mesh, 0 -> $spinup s ($(date -u +%T))" &&
   pisoFoam -noFunctionObjects > log.pisoFoam 2>&1)
  mapFields "$spin" -consistent -sourceTime latestTime -mapMethod cellPointInterpolate \
    > log.mapFields 2>&1 || { tail log.mapFields; exit 1; }
  rm -rf 0/phi* 0/uniform
  ib_warm=$(/usr/bin/python3 -c "print(round($spinup / 1e-3) + $warm)")
fi
out="${OUT:-$root/docs/bench/fluid_vs_pisofoam.csv}"
case "$out" in /*) ;; *) out="$caller/$out" ;; esac
mkdir -p "$(dirname "$out")"
echo "date,machine,code,cells,steps,seconds,cell_updates_per_s,round,warm,spinup_s,cpu_seconds,cpu_cell_updates_per_s,p_iters_per_step,load1" > "$out"
machine="$(nproc) cores; $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "pisoFoam: $of_cells cells (O-grid Nc=$of_nc Nr=$of_nr); ibdem: h = $h m; spin-up $spinup s, $warm warm-up + $steps timed steps, $rounds rounds"
cups() { /usr/bin/python3 -c "print('%.4e' % ($1 * $2 / $3))"; }
for round in $(seq 1 "$rounds"); do
  load=$(cut -d' ' -f1 /proc/loadavg)
  res=$(/usr/bin/python3 "$root/bench/fluid/pisofoam_timed.py" "$warm" "$steps" "log.pisoFoam.$round")
  read -r wall cpu pit _uit <<<"$res"
  echo "$(date -u +%FT%TZ),$machine,pisoFoam,$of_cells,$steps,$wall,$(cups "$of_cells" "$steps" "$wall"),$round,$warm,$spinup,$cpu,$(cups "$of_cells" "$steps" "$cpu"),$pit,$load" | tee -a "$out"
  load=$(cut -d' ' -f1 /proc/loadavg)
  res=$(OMP_NUM_THREADS=1 "$exe" "$h" "$ib_warm" "$steps" 1)
  row=$(grep '^csv,' <<<"$res")
  IFS=, read -r _ _ _ cells _ _ sec _ cu its _ _ icpu <<<"$row"
  echo "$(date -u +%FT%TZ),$machine,ibdem,$cells,$steps,$sec,$cu,$round,$ib_warm,$spinup,$icpu,$(cups "$cells" "$steps" "$icpu"),$its,$load" | tee -a "$out"
done
/usr/bin/python3 - "$out" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for key, what in (("cell_updates_per_s", "wall"), ("cpu_cell_updates_per_s", "CPU")):
    med = {}
    for code in ("pisoFoam", "ibdem"):
        r = [x for x in rows if x["code"] == code]
        med[code] = statistics.median(float(x[key]) for x in r)
        print("%-9s cells %7s  %-4s median %.4g cell-updates/s  (%s)" % (
            code, r[0]["cells"], what, med[code], ", ".join("%.4g" % float(x[key]) for x in r)))
    pairs = [float(b[key]) / float(a[key])
             for a, b in zip([x for x in rows if x["code"] == "pisoFoam"],
                             [x for x in rows if x["code"] == "ibdem"])]
    # the headline: the median of the paired (same-round) ratios; the ratio of the two medians
    # pairs rounds that did not run side by side and is printed only for comparison
    print("ratio ibdem / pisoFoam (%s time): median of the %d paired ratios %.2f; per round %s; "
          "(ratio of the medians %.2f, not the headline)" % (
              what, len(pairs), statistics.median(pairs), ", ".join("%.2f" % p for p in pairs),
              med["ibdem"] / med["pisoFoam"]))
PY
