#!/usr/bin/env bash
# The paper's elbow study (Schnorr Filho, Lima & Franklin, Powder Technol. 2022, §4), one
# command: runs the case files of cases/paper/ (the nine cases of Table 3, the Gamma_max runs of
# Fig. 8 and the mitigation run of Fig. 14) into runs/paper/NAME/, then the analyses of each
# finished run (scripts/analysis/analyze_run.py) and the report (docs/elbow-study.md).
#
#   bash validation/elbow_study/run_study.sh [--jobs N] [--out DIR] [NAME ...]
#
# NAME is a case file's stem (case_II, gamma_max_U0.06, mitigation); none = all of them.
# --jobs N runs N cases at once, each on one thread (default 1 job on all cores; --threads T sets
# the threads of each run). A run that was stopped continues from its last checkpoint; a finished
# run (wall_time.txt written) is skipped, unless its case file now sets a later time.end: then it
# is continued to that end. The mitigation run is Case II for 10 s and then the
# rising inflow: when case_II has finished, mitigation continues a copy of it from its 10-s
# checkpoint (the two cases are the same until t = 10 s) instead of repeating those 10 s.
# Each run's wall time (seconds of the call that finished it; "restarted" says whether that call
# continued an earlier one) and the machine go to RUN/wall_time.txt.
set -euo pipefail
cd "$(dirname "$0")/../.."
jobs=1
out=runs/paper
threads=
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    -h|--help) sed -n 2,13p "$0"; exit 0 ;;
    *) names+=("$1"); shift ;;
  esac
done
if [ ${#names[@]} -eq 0 ]; then
  # Case II first: the mitigation run (last) continues it.
  names=(case_II case_I case_III case_IV case_V case_VI case_VII case_VIII case_IX)
  for f in cases/paper/gamma_max_*.toml; do names+=("$(basename "$f" .toml)"); done
  names+=(mitigation)
fi
for n in "${names[@]}"; do
  [ -f "cases/paper/$n.toml" ] || { echo "run_study: no case file cases/paper/$n.toml" >&2; exit 2; }
done
# IBDEM_EXE: an ibdem binary to use instead of building build/ (e.g. a copy, so that a rebuild
# during a long study does not change the program half-way).
exe=${IBDEM_EXE:-}
if [ -z "$exe" ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j"$(nproc)" --target ibdem >/dev/null
  exe=./build/src/app/ibdem
fi
mkdir -p "$out"
if [ -z "$threads" ]; then
  threads=$(nproc)
  [ "$jobs" -gt 1 ] && threads=1
fi

run_one() {  # NAME: run (or continue) one case, then analyse it
  local n=$1 dir="$out/$1" t0 t1 restarted=no before=0 from=""
  if [ -f "$dir/wall_time.txt" ]; then
    # finished; but if its case file now asks for a later end (time.end), continue it from its
    # last checkpoint to that end (a restart may change time.end), adding the earlier wall time
    local want have
    want=$(sed -n 's/^end *= *\([0-9.eE+-]*\).*/\1/p' "cases/paper/$n.toml" | head -1)
    have=$(sed -n 's/^end *= *\([0-9.eE+-]*\).*/\1/p' "$dir/case.toml" | head -1)
    if [ -n "$want" ] && [ -n "$have" ] &&
      awk -v w="$want" -v h="$have" 'BEGIN { exit !(w > h + 1e-9) }'; then
      before=$(sed -n 's/^wall_time_s = //p' "$dir/wall_time.txt")
      from="its own run to t = $have s"
      mv "$dir/wall_time.txt" "$dir/wall_time.before_t$have.txt"
    else
      echo "$n: finished before, skipped"
      return 0
    fi
  fi
  if [ "$n" = mitigation ] && [ ! -d "$dir" ] && [ -f "$out/case_II/wall_time.txt" ]; then
    mkdir -p "$dir"  # Case II's outputs and checkpoints up to t = 10 s, then the rising inflow
    (cd "$out/case_II" && tar cf - --exclude=./analysis --exclude=./wall_time.txt .) |
      (cd "$dir" && tar xf -)
    before=$(sed -n 's/^wall_time_s = //p' "$out/case_II/wall_time.txt")
    from="case_II at t = 10 s"
  fi
  local where=(--out "$dir")
  if [ -f "$dir/checkpoints/latest" ]; then restarted=yes; where=(--restart "$dir"); fi
  t0=$(date +%s)
  "$exe" run "cases/paper/$n.toml" "${where[@]}" --threads "$threads" >"$out/$n.console" 2>&1 ||
    { echo "$n: FAILED (see $out/$n.console)"; return 1; }
  t1=$(date +%s)
  {
    echo "wall_time_s = $((before + t1 - t0))"
    echo "restarted = $restarted"
    [ -n "$from" ] && echo "continued_from = $from (its $before s included)"
    echo "threads = $threads"
    echo "finished = $(date -u +%Y-%m-%dT%H:%M:%SZ)"
    echo "machine = $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores"
    echo "program = $exe (md5 $(md5sum "$exe" | cut -c1-12))"
  } >"$dir/wall_time.txt"
  /usr/bin/python3 scripts/analysis/analyze_run.py "$dir" >"$dir/analysis.console" 2>&1 ||
    echo "$n: analysis failed (see $dir/analysis.console)"
  echo "$n: done in $((before + t1 - t0)) s"
}
export -f run_one
export out threads exe
printf '%s\n' "${names[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one "$@"' _ {}
# the repository's report for the study's own folder; another --out gets its report inside it
doc=docs/elbow-study.md
[ "$(cd "$out" && pwd)" = "$(pwd)/runs/paper" ] || doc="$out/elbow-study.md"
/usr/bin/python3 scripts/report_elbow_study.py --runs "$out" --doc "$doc"
