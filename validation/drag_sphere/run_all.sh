#!/usr/bin/env bash
# run_all.sh: the fixed-sphere drag results of docs/validation/drag_sphere.md in one command —
# runs every case of runs.txt with `ibdem run cases/validation/drag_sphere/sphere.toml --set ...`
# one after the other on one thread (a run whose summary.txt exists is skipped, so an
# interrupted run_all.sh resumes), post.py writes each run's summary.txt (C_D from traces.csv),
# then summarize.py writes docs/validation/drag_sphere.{md,csv,png}.
#
#   validation/drag_sphere/run_all.sh                         # run, summarize (about 1.5 h)
#   ONLY='^main main_c2' validation/drag_sphere/run_all.sh    # only the runs.txt lines matching
#   SKIP_RUNS=1 validation/drag_sphere/run_all.sh             # only summarize the run folders
# Environment: IBDEM (the program, default build/src/app/ibdem), RUNS (run folders, default
# build/drag_runs), ONLY (extended regex on the runs.txt lines, default all), DOCS (default
# docs/validation).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
IBDEM="${IBDEM:-$ROOT/build/src/app/ibdem}"
RUNS="${RUNS:-$ROOT/build/drag_runs}"
ONLY="${ONLY:-.}"
DOCS="${DOCS:-$ROOT/docs/validation}"
CASE="$ROOT/cases/validation/drag_sphere/sphere.toml"
PY=/usr/bin/python3

if [[ "${SKIP_RUNS:-0}" != 1 ]]; then
  mkdir -p "$RUNS"
  grep -E -- "$ONLY" "$ROOT/validation/drag_sphere/runs.txt" | grep -v '^# ' |
    while read -r group name avg sets; do
      OUT="$RUNS/$name"
      if [[ -f "$OUT/summary.txt" ]]; then continue; fi
      args=()
      for kv in $sets; do args+=(--set "$kv"); done
      echo "== $(date -u +%H:%M:%S) $group $name: $sets"
      rm -rf "$OUT"
      if OMP_NUM_THREADS=1 "$IBDEM" run "$CASE" --out "$OUT" "${args[@]}" \
          > "$RUNS/$name.log" 2>&1; then
        $PY "$ROOT/validation/drag_sphere/post.py" "$OUT" --avg "$avg" --group "$group"
      else
        echo "   FAILED (see $RUNS/$name.log)"; tail -n 2 "$RUNS/$name.log"
      fi
    done
fi

$PY "$ROOT/validation/drag_sphere/summarize.py" --runs "$RUNS" --docs "$DOCS"
