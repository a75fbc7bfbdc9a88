#!/usr/bin/env bash
# The main job: install, build, and run the paper's elbow case with its defaults.
# Until the fluid solver is coupled, this is the DEM-only elbow case (cases/elbow_dem.toml):
# grains poured into the paper's elbow under buoyancy-reduced gravity, no water flow.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target ibdem
out=${1:-runs/elbow_dem}
./build/src/app/ibdem run cases/elbow_dem.toml --out "$out"
echo "Outputs in $out: series.csv, exits.csv, particles.pvd and contacts.pvd (ParaView),"
echo "dump/ (OVITO), log.txt, case.toml (the resolved case), checkpoints/."
