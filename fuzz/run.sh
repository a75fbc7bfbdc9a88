#!/usr/bin/env bash
# Build the case-file fuzzer with clang and fuzz for N seconds (default 60):
#   fuzz/run.sh [seconds]
# Needs clang and libclang-rt-14-dev (Debian). Crashes are written to build-fuzz/crash-*; fix
# them and copy the input into fuzz/regressions/ (tests/unit/config replays every file there).
set -euo pipefail
seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${IBDEM_FUZZ_BUILD:-$root/build-fuzz}
mkdir -p "$build"
CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIBDEM_FUZZ=ON -DIBDEM_BENCH=OFF >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j2 --target case_reader_fuzz
# A dictionary of the case file's tables and keys, from the generated reference.
dict=$build/case.dict
{
  grep -o '^### \[[a-z_]*\]' "$root/docs/case-file.md" | sed 's/^### \(.*\)/"\1"/'
  grep -o '^| `[a-z_]*`' "$root/docs/case-file.md" | sed 's/^| `\(.*\)`/"\1 = "/'
  printf '"%s"\n' straight bend radius toward inf nan true false '[[' ']]' '{ ' ' }' '#--set '
} | sort -u >"$dict"
corpus=$build/corpus
mkdir -p "$corpus"
"$build/fuzz/case_reader_fuzz" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
  -dict="$dict" -print_final_stats=1 -artifact_prefix="$build/" "$corpus" "$root/fuzz/seeds" \
  "$root/fuzz/regressions"
