#!/usr/bin/env bash
# Regenerate every generated documentation page from the stored outputs in the repository, with
# no simulation (docs/dev/docs.md lists the pages, their generators and their inputs):
#
#   bash scripts/regenerate_docs.sh          # in this checkout
#   IBDEM_EXE=build/src/app/ibdem bash scripts/regenerate_docs.sh   # also docs/case-file.md
#
# The outputs are deterministic (no generation dates; fixed formats), so that
# scripts/check_docs.sh can compare a regeneration with the committed pages. docs/case-file.md
# comes from the ibdem program (`ibdem show-config --doc`): it is regenerated when IBDEM_EXE, or
# build/src/app/ibdem, exists, and skipped (said so) otherwise. Needs Debian's python3 with numpy
# and matplotlib (scripts/install-deps.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
py=/usr/bin/python3
export MPLBACKEND=Agg
step() { echo "== $*"; }
quiet() {  # run quietly; show the output if it fails
  local log
  log=$(mktemp)
  if ! "$@" >"$log" 2>&1; then cat "$log"; rm -f "$log"; echo "FAILED: $*" >&2; return 1; fi
  rm -f "$log"
}

step "docs/validation/drag_sphere.md, drag_convergence.md (from their CSVs)"
quiet $py validation/drag_sphere/summarize.py --stored --docs docs/validation
quiet $py validation/drag_sphere/convergence.py --stored --docs docs/validation
step "docs/validation/ten_cate.md (from docs/validation/ten_cate/)"
quiet $py validation/ten_cate/summarize.py --docs docs/validation/ten_cate \
  --data validation/ten_cate/data --out docs/validation
step "docs/validation/settling_tube.md (from validation/settling_tube/results/)"
quiet $py validation/settling_tube/post.py --from-results --docs docs/validation \
  --data validation/settling_tube/data --results validation/settling_tube/results
step "docs/validation/elbow_flow/tables.md, summary.csv and figures (from docs/validation/elbow_flow/)"
quiet $py validation/elbow_flow/plot_elbow.py --docs docs/validation/elbow_flow
step "docs/elbow-study/bed_resolution.md (from docs/elbow-study/bed_resolution.csv, runs/)"
quiet $py validation/elbow_study/bed_resolution.py --stored --docs docs/elbow-study
step "docs/elbow-study.md (from docs/elbow-study/runs/)"
quiet $py scripts/report_elbow_study.py --stored --doc docs/elbow-study.md
step "docs/engineering/gradient_study.md (from docs/elbow-study/runs/, docs/validation/elbow_flow/)"
quiet env PYTHONPATH=python $py -m ibdem.study --docs docs/engineering
step "docs/validation/stability.md (from docs/validation/stability.csv)"
quiet $py validation/stability/summarize.py --stored docs/validation/stability.csv
step "docs/bench/tables.md (from docs/bench/*.csv)"
quiet $py scripts/bench_tables.py --bench docs/bench
exe=${IBDEM_EXE:-build/src/app/ibdem}
if [ -x "$exe" ]; then
  step "docs/case-file.md ($exe show-config --doc)"
  "$exe" show-config --doc > docs/case-file.md
else
  step "docs/case-file.md: skipped (no ibdem program at $exe; set IBDEM_EXE)"
fi
echo "regenerate_docs: done"
