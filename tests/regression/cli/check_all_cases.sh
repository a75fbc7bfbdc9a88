#!/usr/bin/env bash
# Every case file the project ships passes `ibdem check` (the rules `ibdem run` applies first),
# so that no shipped experiment stops at its start. Oracle: the exit status of each check.
set -uo pipefail
ibdem=$1
src=$2
fail=0
n=0
while IFS= read -r f; do
  n=$((n + 1))
  if ! out=$("$ibdem" check "$f" 2>&1); then
    echo "FAIL $f: $(echo "$out" | tail -n 1)"; fail=1
  fi
done < <(find "$src/cases" -name '*.toml' | sort)
echo "$n case files checked"
[ "$n" -gt 0 ] || { echo "FAIL: no case files found"; fail=1; }
exit $fail
