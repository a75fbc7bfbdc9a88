#!/usr/bin/env bash
# Bad input stops the program before it starts, with a message naming the key, the value and the
# reason, exit status 2, and nothing written or lost: an unknown key, an impossible value, a bad
# --set, and a fresh run into a folder that already holds a run (which must stay untouched).
# Oracle: exit status and message text; byte equality of the existing run's files.
set -uo pipefail
ibdem=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
expect_error() {  # expect_error NAME PATTERN ARGS...
  local name=$1 pattern=$2; shift 2
  "$ibdem" "$@" > "$work/out" 2> "$work/err"
  local rc=$?
  if [ $rc -ne 2 ] || ! grep -q -- "$pattern" "$work/err"; then
    echo "FAIL $name: rc=$rc, stderr: $(cat "$work/err")"; fail=1
  else
    echo "ok   $name: $(cat "$work/err")"
  fi
}
printf '[particles]\ndiametre = 0.006\n' > "$work/typo.toml"
expect_error unknown-key "particles.diametre" run "$work/typo.toml" --out "$work/typo"
[ -e "$work/typo" ] && { echo "FAIL: output folder created for a bad case"; fail=1; }
printf '[particles]\nrestitution = 1.5\n' > "$work/e.toml"
expect_error bad-restitution "particles.restitution = 1.5" check "$work/e.toml"
expect_error grain-too-large "particles.diameter" check "$src/cases/elbow_dem.toml" --set particles.diameter=0.03
expect_error bad-set "no.such.key" run "$src/cases/elbow_dem.toml" --set no.such.key=1 --out "$work/x"
expect_error dem-step "time" check "$src/cases/elbow_dem.toml" --set time.dem_substeps=2

"$ibdem" run "$src/cases/elbow_dem.toml" --out "$work/run" --set time.end=0.1 > /dev/null || { echo "FAIL: short run"; fail=1; }
sum_before=$(cd "$work/run" && find . -type f | sort | xargs md5sum | md5sum)
expect_error existing-run "already holds a run" run "$src/cases/elbow_dem.toml" --out "$work/run" --set time.end=0.1
sum_after=$(cd "$work/run" && find . -type f | sort | xargs md5sum | md5sum)
[ "$sum_before" = "$sum_after" ] || { echo "FAIL: the existing run was modified"; fail=1; }
exit $fail
