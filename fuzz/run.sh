#!/usr/bin/env bash
# Build a fuzzer with clang and run it (from the repository root, so that the seeds' relative
# case paths exist):
#   fuzz/run.sh [case_reader|command_line] [runs]     (default: case_reader, 100000 runs)
#   FUZZ_SECONDS=60 fuzz/run.sh command_line           (a time limit instead of a run count)
# case_reader: arbitrary bytes as a case file (seeds fuzz/seeds/, regressions fuzz/regressions/,
# replayed by tests/unit/config); command_line: arbitrary argument vectors, one argument per
# line, with their --set overrides (seeds fuzz/cli_seeds/, regressions fuzz/cli_regressions/,
# replayed by tests/unit/app). Needs clang and libclang-rt-14-dev (Debian). A crash is written
# to build-fuzz/crash-*: fix it and copy the input into the target's regressions folder.
set -euo pipefail
target=${1:-case_reader}
runs=${2:-100000}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${IBDEM_FUZZ_BUILD:-$root/build-fuzz}
case $target in
  case_reader) seeds="$root/fuzz/seeds $root/fuzz/regressions"; max_len=4096 ;;
  command_line) seeds="$root/fuzz/cli_seeds $root/fuzz/cli_regressions"; max_len=1024 ;;
  *) echo "unknown target $target (case_reader or command_line)"; exit 2 ;;
esac
mkdir -p "$build"
CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIBDEM_FUZZ=ON -DIBDEM_BENCH=OFF >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j2 --target "${target}_fuzz"
# A dictionary of the case file's tables and keys (from the generated reference), the
# sub-commands and flags, and --set forms.
dict=$build/$target.dict
{
  grep -o '^### \[[a-z_]*\]' "$root/docs/case-file.md" | sed 's/^### \(.*\)/"\1"/'
  grep -o '^| `[a-z_]*`' "$root/docs/case-file.md" | sed 's/^| `\(.*\)`/"\1 = "/'
  printf '"%s"\n' straight bend radius toward inf nan true false '[[' ']]' '{ ' ' }' '#--set '
  if [ "$target" = command_line ]; then
    printf '"%s"\n' run check show-config --set --out --restart --restart-from-last-valid \
      --overwrite --threads --doc --help --version '\x0a' '=' cases/elbow_dem.toml \
      cases/elbow_fluid.toml coupling.mode= time.end= time.fluid_step= output.every= \
      output.checkpoint_every= grid.cell_size= initial.from= inlet.schedule=
  fi
} | sort -u >"$dict"
corpus=$build/corpus_$target
mkdir -p "$corpus"
limit=(-runs="$runs")
[ -n "${FUZZ_SECONDS:-}" ] && limit=(-max_total_time="$FUZZ_SECONDS")
cd "$root"
# shellcheck disable=SC2086
"$build/fuzz/${target}_fuzz" "${limit[@]}" -max_len=$max_len -timeout=10 -dict="$dict" \
  -print_final_stats=1 -artifact_prefix="$build/" "$corpus" $seeds
