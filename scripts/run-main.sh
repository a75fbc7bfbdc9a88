#!/usr/bin/env bash
# The main job: install, build, and run the paper's elbow with its defaults — Case II of its
# Table 3 (cases/paper/case_II.toml: U = 0.06 m/s, 50 grains/s, 10 s, resolved coupling) — then
# the analyses of the finished run (scripts/analysis/, docs/analysis.md).
# Usage: bash scripts/run-main.sh [OUT_DIR [CASE]]   (default runs/case_II cases/paper/case_II.toml)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target ibdem
out=${1:-runs/case_II}
case=${2:-cases/paper/case_II.toml}
if [ -d "$out/checkpoints" ]; then
  ./build/src/app/ibdem run "$case" --restart "$out"  # continue a stopped run
else
  ./build/src/app/ibdem run "$case" --out "$out"
fi
/usr/bin/python3 scripts/analysis/analyze_run.py "$out"
echo "Outputs in $out: series.csv, exits.csv, particles.pvd, contacts.pvd, fluid.pvd, fluid_y0.pvd"
echo "(ParaView), dump/ (OVITO), analysis/ (CSV + PNG), log.txt, case.toml, checkpoints/."
