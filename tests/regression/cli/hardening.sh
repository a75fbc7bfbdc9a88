#!/usr/bin/env bash
# Hardening (issue "Hardening: no crash, no lost run"): each failure found by hostile inputs is
# refused or survived, with the exit code docs/outputs.md lists and nothing lost. Checked here:
#  1. step counts from floats: checkpoint_every = inf runs (no SIGFPE); a step count beyond 2^53
#     (fluid_step 1e-22; end 1e30 with fluid_step 1e-300) is refused by check and by run;
#  2. memory: a 5e10-cell grid and a case over IBDEM_MEMORY_LIMIT are refused (exit 4) by check
#     and by run, with both numbers, before anything is created;
#  3. --out into a non-empty folder that holds no run is refused, the user's file untouched;
#     --overwrite writes into it;
#  4. a second run or --restart on a folder a living run holds is refused (exit 5); after the
#     holder is killed, --restart goes ahead;
#  5. check refuses what run would refuse: output.every off the step grid, time.end off the step
#     grid, initial.from missing or not a checkpoint; --threads -3;
#  6. a fatal error is written to log.txt with the step, the time and the last checkpoint; a
#     damaged latest checkpoint is refused naming the newest valid one, and
#     --restart-from-last-valid continues from it;
#  7. check warns where the case lies outside the measured stability range.
# Oracle: exit codes, message text, byte equality of files that must not change.
set -uo pipefail
ibdem=$1
src=$2
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
fail=0
dem="$src/cases/elbow_dem.toml"
fluid="$src/cases/elbow_fluid.toml"
expect() {  # expect NAME RC PATTERN ARGS...: exit status RC and PATTERN in stdout+stderr
  local name=$1 want=$2 pattern=$3; shift 3
  "$ibdem" "$@" > "$work/out" 2>&1
  local rc=$?
  if [ $rc -ne "$want" ] || ! grep -q -- "$pattern" "$work/out"; then
    echo "FAIL $name: rc=$rc (want $want), output: $(tail -n 3 "$work/out")"; fail=1
  else
    echo "ok   $name (rc $rc): $(grep -m1 -- "$pattern" "$work/out" | cut -c1-160)"
  fi
}
absent() { [ -e "$1" ] && { echo "FAIL: $1 was created"; fail=1; }; return 0; }

# 1.
expect ckpt-inf 0 "finished" run "$dem" --out "$work/inf" --set time.end=0.02 --set output.checkpoint_every=inf
expect tiny-step-check 2 "2^53" check "$dem" --set time.fluid_step=1e-22
expect tiny-step-run 2 "2^53" run "$dem" --out "$work/tiny" --set time.fluid_step=1e-22
absent "$work/tiny"
expect huge-end 2 "2^53" check "$dem" --set time.end=1e30 --set time.fluid_step=1e-300

# 2.
big=(--set coupling.mode='"fluid"' --set grid.cell_size=2.5e-5 --set time.fluid_step=1e-7 --set time.end=1e-3 --set output.every=1e-3)
expect memory-check 4 "available" check "$dem" "${big[@]}"
expect memory-run 4 "available" run "$dem" --out "$work/big" "${big[@]}"
absent "$work/big"
mid=(--set coupling.mode='"fluid"' --set grid.cell_size=1e-3 --set time.end=0.01)
IBDEM_MEMORY_LIMIT=1e6 expect memory-limit-check 4 "IBDEM_MEMORY_LIMIT" check "$dem" "${mid[@]}"
IBDEM_MEMORY_LIMIT=1e6 expect memory-limit-run 4 "IBDEM_MEMORY_LIMIT" run "$dem" --out "$work/mid" "${mid[@]}"
absent "$work/mid"

# An allocation that fails during the run (address space capped below the need, the estimate
# bypassed): exit 4 and the error in log.txt. Skipped where the program cannot even start under
# the cap (a sanitizer build reserves far more address space than the cap leaves).
if (ulimit -v 150000; "$ibdem" --version > /dev/null 2>&1); then
  (ulimit -v 150000; IBDEM_MEMORY_LIMIT=1e12 "$ibdem" run "$dem" --out "$work/oom" --threads 1 \
     "${mid[@]}" > "$work/oom.out" 2>&1)
  rc=$?
  if [ $rc -ne 4 ] || ! grep -q "out of memory" "$work/oom.out" || ! grep -q "error: out of memory" "$work/oom/log.txt"; then
    echo "FAIL bad-alloc: rc=$rc $(tail -n 2 "$work/oom.out")"; fail=1
  else
    echo "ok   bad-alloc (rc 4): $(grep -m1 "out of memory" "$work/oom.out" | cut -c1-120)"
  fi
else
  echo "skip bad-alloc: the program does not start under ulimit -v 150000 (a sanitizer build)"
fi

# 3.
mkdir "$work/mine" && echo "my data" > "$work/mine/series.csv"
expect not-empty 2 "not empty" run "$dem" --out "$work/mine" --set time.end=0.02
[ "$(cat "$work/mine/series.csv")" = "my data" ] || { echo "FAIL: the user's file changed"; fail=1; }
[ -e "$work/mine/ibdem.lock" ] && { echo "FAIL: a refused run left its lock file"; fail=1; }
expect overwrite 0 "finished" run "$dem" --out "$work/mine" --set time.end=0.02 --overwrite
# A run killed before its first checkpoint (its provenance.json, no checkpoints) starts afresh.
rm -rf "$work/mine/checkpoints"
expect unfinished-start 0 "finished" run "$dem" --out "$work/mine" --set time.end=0.02
head -n 1 "$work/mine/series.csv" | grep -q '^time,' || { echo "FAIL: --overwrite did not write"; fail=1; }

# 4.
"$ibdem" run "$dem" --out "$work/held" --set time.end=3 --set output.checkpoint_every=0.01 \
  --threads 1 > "$work/held.log" 2>&1 &
holder=$!
for _ in $(seq 1 3000); do
  [ -s "$work/held/checkpoints/latest" ] && [ "$(cat "$work/held/checkpoints/latest")" != t00000.000000000 ] && break
  sleep 0.01
done
rows_before=$(wc -l < "$work/held/series.csv")
expect busy-run 5 "in use by another ibdem run" run "$dem" --out "$work/held" --set time.end=20
expect busy-restart 5 "in use by another ibdem run" run "$dem" --restart "$work/held" --set time.end=20
kill -0 $holder 2>/dev/null || { echo "FAIL: the holder died"; fail=1; }
[ "$(wc -l < "$work/held/series.csv")" -ge "$rows_before" ] || { echo "FAIL: rows lost"; fail=1; }
kill -9 $holder; wait $holder 2>/dev/null
expect restart-after-kill 0 "finished" run "$dem" --restart "$work/held" --set time.end=3 \
  --set output.checkpoint_every=0.01 --threads 1

# 5.
expect every-off-grid 2 "output.every" check "$dem" --set output.every=0.0015
expect end-off-grid 2 "whole number of fluid steps" check "$dem" --set time.end=0.0205
expect from-missing-check 2 "initial.from" check "$dem" --set initial.from="\"$work/nowhere\""
expect from-missing-run 2 "initial.from" run "$dem" --out "$work/from" --set initial.from="\"$work/nowhere\""
absent "$work/from"
echo "not a checkpoint" > "$work/fake.bin"
expect from-not-checkpoint 2 "initial.from" check "$dem" --set initial.from="\"$work/fake.bin\""
expect threads-negative 2 "threads" run "$dem" --out "$work/thr" --threads -3
absent "$work/thr"

# 6.
blow=(--set grid.cell_size=0.002 --set fluid.density=1.0 --set fluid.viscosity=1e-9 --set inlet.velocity=0.1
      --set time.fluid_step=0.005 --set time.end=2.0 --set output.every=0.05 --set output.fluid_every=0
      --set output.average_start=inf --set output.checkpoint_every=0.1)
expect blow-up 1 "no longer finite" run "$fluid" --out "$work/blow" --threads 1 "${blow[@]}"
grep "error: .*no longer finite.*fluid step [0-9]*, t = .*last complete checkpoint: .*state.bin.*--restart" \
  "$work/blow/log.txt" > /dev/null || { echo "FAIL: log.txt lacks the fatal error: $(tail -n 2 "$work/blow/log.txt")"; fail=1; }
expect short-run 0 "finished" run "$dem" --out "$work/ck" --set time.end=0.03 --set output.checkpoint_every=0.01
latest=$(cat "$work/ck/checkpoints/latest")
printf 'X' | dd of="$work/ck/checkpoints/$latest/state.bin" bs=1 seek=100 conv=notrunc 2> /dev/null
expect damaged-latest 1 "newest valid one is .*t00000.020000000" run "$dem" --restart "$work/ck" --set time.end=0.05 --set output.checkpoint_every=0.01
expect last-valid 0 "finished" run "$dem" --restart "$work/ck" --set time.end=0.05 --set output.checkpoint_every=0.01 --restart-from-last-valid
grep -q "newest valid one" "$work/ck/log.txt" || { echo "FAIL: the fallback is not in log.txt"; fail=1; }

# 7.
expect warn-reynolds 0 "warning\|Warnings" check "$fluid" --set fluid.viscosity=1e-9 --set fluid.density=1.0 --set inlet.velocity=0.1 --set time.fluid_step=0.0025
expect warn-light-grains 0 "Warnings" check "$src/cases/paper/case_II.toml" --set particles.density=100.0
expect no-warning-paper 0 "valid" check "$src/cases/paper/case_II.toml"
grep -q "Warnings" "$work/out" && { echo "FAIL: the paper's case warns"; fail=1; }
exit $fail
