#!/usr/bin/env bash
# Builds ibdem in Release (build/) and runs the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
# ctest runs one test per core; each test then uses one OpenMP thread, since oversubscribed
# OpenMP barriers (threads > cores) slow a test down by orders of magnitude. Tests that need
# several threads (determinism across thread counts) set their thread count themselves.
cd build && OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} ctest --output-on-failure -j"$(nproc)" "$@"
