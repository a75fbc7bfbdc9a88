#!/usr/bin/env bash
# run_mutations.sh: the mutation check of the central kernels (docs/dev/testing.md, "Mutation
# check"). Applies each deliberate error of tests/mutation/mutations.txt, one at a time, to a
# temporary copy of the committed tree (git archive; the work tree is never touched), builds only
# the test executables that line names, runs them and records which tests fail. A mutation that
# no test catches is a hole in the tests. Not in CI (each mutation rebuilds the libraries that
# include the mutated file: about 1-3 min per mutation on one core).
#
#   tests/mutation/run_mutations.sh                 # all mutations, table on stdout
#   ONLY='^(H1|S3)$' tests/mutation/run_mutations.sh  # some of them (regex on the id)
# Environment: REV (tree to test, default HEAD), WORK (scratch folder, default
# /tmp/ibdem-mutation), LIST (default tests/mutation/mutations.txt), JOBS (build jobs, default 1),
# FIRST=1 (stop at the first test executable that catches a mutation: faster, a shorter table).
# Uses ccache when installed (the restored tree then rebuilds from the cache).
# Exit status: 0 if every mutation was caught, 1 if one survived, 2 if the unmutated tree fails.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
LIST="${LIST:-$ROOT/tests/mutation/mutations.txt}"
WORK="${WORK:-/tmp/ibdem-mutation}"
REV="${REV:-HEAD}"
JOBS="${JOBS:-1}"
ONLY="${ONLY:-.}"
FIRST="${FIRST:-0}"
TREE="$WORK/tree" BUILD="$WORK/build" LOGS="$WORK/logs"
PY=/usr/bin/python3

rm -rf "$TREE" "$LOGS"
mkdir -p "$TREE" "$LOGS"
REV_ID=$(git -C "$ROOT" rev-parse --short "$REV")  # the tree tested (HEAD may move meanwhile)
git -C "$ROOT" archive "$REV_ID" | tar -x -C "$TREE"
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$TREE" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DIBDEM_BENCH=OFF "${launcher[@]}" \
  > "$LOGS/configure.log"

# The list: id, file, old, new, test executables, description (tab-separated).
ids=() files=() olds=() news=() targets=() whats=()
while IFS=$'\t' read -r id file old new tgt what; do
  [[ -z "$id" || "$id" == \#* ]] && continue
  [[ "$id" =~ $ONLY ]] || continue
  ids+=("$id") files+=("$file") olds+=("$old") news+=("$new") targets+=("$tgt") whats+=("$what")
done < "$LIST"
all_targets=$(printf '%s\n' "${targets[@]}" | tr ' ' '\n' | sort -u | tr '\n' ' ')

build() {  # targets... ; log in $LOGS/build.log
  cmake --build "$BUILD" -j"$JOBS" --target "$@" >> "$LOGS/build.log" 2>&1
}
# Builds and runs the executables one after the other; prints the failed tests (Suite.Name, or
# EXE:crash / EXE:timeout / EXE:build-error). FIRST=1: stop at the first executable that fails.
run_tests() {  # log-prefix, executables...
  local tag=$1
  shift
  local exe failed=()
  for exe in "$@"; do
    if [[ "$tag" != baseline ]] && ! build "$exe"; then
      failed+=("$exe:build-error")
      [[ "$FIRST" == 1 ]] && break
      continue
    fi
    local log="$LOGS/$tag.$exe.log" rc=0
    OMP_NUM_THREADS=1 timeout 900 "$BUILD/tests/$exe" > "$log" 2>&1 || rc=$?
    if ((rc != 0)); then
      local names
      names=$(sed -n 's/^\[  FAILED  \] \([A-Za-z0-9_/]*\.[A-Za-z0-9_./]*\).*/\1/p' "$log" |
        sort -u | tr '\n' ' ')
      if [[ -n "$names" ]]; then
        failed+=("$names")
      elif ((rc == 124)); then
        failed+=("$exe:timeout")
      else
        failed+=("$exe:crash(rc=$rc)")
      fi
      [[ "$FIRST" == 1 ]] && break
    fi
  done
  echo "${failed[*]:-}"
}

echo "== $(date -u '+%F %T') UTC: baseline build of $REV_ID ($all_targets)"
# shellcheck disable=SC2086
build $all_targets || { echo "baseline build failed: $LOGS/build.log"; exit 2; }
# shellcheck disable=SC2086
base=$(run_tests baseline $all_targets)
if [[ -n "$base" ]]; then
  echo "the unmutated tree fails: $base (logs in $LOGS)"
  exit 2
fi

results="$WORK/results.md"
{
  echo "| id | mutation | file | caught by |"
  echo "|---|---|---|---|"
} > "$results"
survived=0
for k in "${!ids[@]}"; do
  id=${ids[$k]} file=${files[$k]}
  start=$(date +%s)
  cp -p "$TREE/$file" "$WORK/original"
  $PY - "$TREE/$file" "${olds[$k]}" "${news[$k]}" << 'EOF'
import sys
path, old, new = sys.argv[1], sys.argv[2].replace("\\n", "\n"), sys.argv[3].replace("\\n", "\n")
text = open(path).read()
if text.count(old) != 1:
    sys.exit("stale mutation: %d occurrences of the old text in %s" % (text.count(old), path))
open(path, "w").write(text.replace(old, new))
EOF
  # shellcheck disable=SC2086
  caught=$(run_tests "$id" ${targets[$k]})
  cp -p "$WORK/original" "$TREE/$file"
  touch "$TREE/$file"  # newer than the mutant's objects: the next build recompiles them
  if [[ -z "$caught" ]]; then
    caught="**SURVIVED**"
    survived=$((survived + 1))
  fi
  printf '| %s | %s | `%s` | %s |\n' "$id" "${whats[$k]}" "$file" "$caught" >> "$results"
  echo "$id ($(($(date +%s) - start)) s): ${whats[$k]} -> $caught"
done
echo
echo "== $(date -u '+%F %T') UTC, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)," \
  "$(nproc) CPUs, tree $REV_ID"
cat "$results"
((survived == 0)) || { echo "$survived mutation(s) survived"; exit 1; }
