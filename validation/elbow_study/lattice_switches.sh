#!/usr/bin/env bash
# Issue 16, "The paper's settled lattice: which modelling choice holds it": the bed test of each
# switch alone. From one 10-s checkpoint of Case II (SOURCE, default
# runs/case_II/checkpoints/t00010.000000000; CASE its case file, default the run's own
# case.toml), continuations at U = 0.06 m/s, Gamma = 50 /s to t = END (default 13 s), started as
# validation/elbow_study/bed_resolution.sh starts them (initial.from: the grains, contact
# histories and insertion sequence of t = 10 s, the fluid velocity resampled, the pressure
# afresh), one thread each:
#   control     the default model;
#   no_torque   coupling.use_torque = false (switch b1: cfdemSolverIB hands the DEM no torque);
#   rolling     contact.rolling_friction = MU_R (default 0.1, the top of the range 0.05-0.1
#               given for nylon spheres, chosen before any run: the strongest plausible
#               resistance; LIGGGHTS' cdt, switch c), every grain-grain and grain-wall contact;
#   epsd2       the same coefficient with contact.rolling_model = "epsd2" (LIGGGHTS' spring);
#   combined    no_torque and epsd2 together (RUNS=combined: not in the default set);
#   twin        the control with fluid.poisson_tolerance = 0.9e-8 (the source's 1e-8): a
#               round-off-sized perturbation, whose divergence from the control measures the
#               spread of a chaotic bed (RUNS=twin: not in the default set).
# Then scripts/analysis/settled.py on each (elbow bed over the last DRIFT s, default 2 s) and
# the table: kept fraction, drift, the Coulomb mobilisation of the wall and grain-grain
# contacts, q6 (a resting lattice: kept >= 0.9, drift <= 0.5 mm/s), to stdout and, with DOC
# set, as a markdown table appended to that file.
#   bash validation/elbow_study/lattice_switches.sh
#   SKIP_RUNS=1 bash validation/elbow_study/lattice_switches.sh   # only the analyses and table
# Environment: IBDEM_EXE (default build-lat/src/app/ibdem), SOURCE, CASE, OUT (default
# runs/lattice_switches), END, DRIFT, MU_R, RUNS (default "control no_torque rolling epsd2"),
# DOC.
set -euo pipefail
cd "$(dirname "$0")/../.."
SOURCE=${SOURCE:-runs/case_II/checkpoints/t00010.000000000}
CASE=${CASE:-runs/case_II/case.toml}
OUT=${OUT:-runs/lattice_switches}
END=${END:-13.0}
DRIFT=${DRIFT:-2.0}
MU_R=${MU_R:-0.1}
RUNS=${RUNS:-control no_torque rolling epsd2}
exe=${IBDEM_EXE:-./build-lat/src/app/ibdem}
[ -e "$SOURCE" ] || { echo "lattice_switches: no checkpoint $SOURCE" >&2; exit 2; }
mkdir -p "$OUT"
common=(--set "initial.from=\"$(cd "$SOURCE" && pwd)\"" --set "time.end=$END"
        --set output.average_start=11.0 --set output.checkpoint_every=0.5)
extra_of() {
  case $1 in
    control) ;;
    no_torque) echo "--set coupling.use_torque=false" ;;
    rolling) echo "--set contact.rolling_friction=$MU_R" ;;
    epsd2) echo "--set contact.rolling_friction=$MU_R --set contact.rolling_model=\"epsd2\"" ;;
    twin) echo "--set fluid.poisson_tolerance=0.9e-8" ;;
    combined) echo "--set coupling.use_torque=false --set contact.rolling_friction=$MU_R" \
      "--set contact.rolling_model=\"epsd2\"" ;;
    *) echo "lattice_switches: unknown run $1" >&2; exit 2 ;;
  esac
}
run_one() {  # NAME: run (or continue) one continuation
  local n=$1 dir="$OUT/$1" t0 t1
  [ -f "$dir/wall_time.txt" ] && { echo "$n: finished before"; return; }
  # shellcheck disable=SC2046
  set -- $(extra_of "$n")
  t0=$(date +%s)
  if [ -e "$dir/checkpoints/latest" ]; then
    OMP_NUM_THREADS=1 "$exe" run "$CASE" "${common[@]}" "$@" --restart "$dir" \
      > "$OUT/$n.console" 2>&1
  else
    OMP_NUM_THREADS=1 "$exe" run "$CASE" "${common[@]}" "$@" --out "$dir" > "$OUT/$n.console" 2>&1
  fi
  t1=$(date +%s)
  printf 'wall_time_s = %s\nthreads = 1\nfinished = %s\nmachine = %s, %s cores\n' "$((t1 - t0))" \
    "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)" \
    "$(nproc)" > "$dir/wall_time.txt"
  echo "$n: $((t1 - t0)) s"
}
if [ "${SKIP_RUNS:-0}" != 1 ]; then
  for n in $RUNS; do run_one "$n" & done
  wait
fi
py=/usr/bin/python3
for n in $RUNS; do
  $py scripts/analysis/settled.py "$OUT/$n" --drift-window "$DRIFT" > /dev/null
done
$py - "$OUT" "$DRIFT" "${DOC:-}" $RUNS <<'PY'
import csv, os, re, sys
out, drift, doc, runs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
def summary(run):
    with open(os.path.join(out, run, "analysis", "settled_summary.csv")) as f:
        rows = [r for r in csv.reader(f) if len(r) >= 4]
    s = {r[0]: r[1] for r in rows}
    m = re.search(r"of the (\d+) grains", {r[0]: r[3] for r in rows}.get("elbow_kept_fraction", ""))
    s["grains_start"] = m.group(1) if m else ""
    return s
def wall(run):
    p = os.path.join(out, run, "wall_time.txt")
    kv = dict(l.split(" = ", 1) for l in open(p).read().splitlines() if " = " in l) if os.path.exists(p) else {}
    return kv.get("wall_time_s", ""), kv.get("machine", "")
def num(s, scale=1.0, fmt="{:.3g}"):
    try:
        return fmt.format(float(s) * scale)
    except ValueError:
        return s
head = ("| run | grains in the elbow (window start) | kept fraction | drift (mm/s) | "
        "wall contacts at the Coulomb limit | grain-grain contacts at the limit | "
        "median \\|F_t\\| / mu\\|F_n\\| (wall) | roll ratio (end) | median \\|v\\| (mm/s, end) | "
        "q6 (end) | crystal-like (end) | resting? | wall s |")
rows = [head, "|" + "---|" * 13]
for r in runs:
    s = summary(r)
    kept, drift_v = float(s["elbow_kept_fraction"]), float(s["elbow_drift_speed_median"])
    rest = "yes" if kept >= 0.9 and abs(drift_v) <= 5e-4 else "no"
    rows.append("| " + " | ".join([
        r, s["grains_start"], num(kept),
        num(drift_v, 1e3), num(s.get("elbow_wall_contacts_at_limit", "nan")),
        num(s.get("elbow_grain_contacts_at_limit", "nan")),
        num(s.get("elbow_wall_mobilisation_median", "nan")),
        num(s["elbow_roll_ratio_median_end"]), num(s["elbow_speed_median_end"], 1e3),
        num(s["elbow_mean_q6_end"]),
        num(s["elbow_fraction_crystal_end"]), rest, wall(r)[0]]) + " |")
text = "\n".join(rows) + "\n"
print(text)
if doc:
    with open(doc, "a") as f:
        f.write(text)
PY
