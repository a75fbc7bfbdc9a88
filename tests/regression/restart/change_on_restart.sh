#!/usr/bin/env bash
# What a restart may change: time.end, the title, the step control (fluid.step_control, fluid.cfl) and the
# inlet schedule after the checkpoint's time (the paper's mitigation run continues Case II at
# t = 10 s with a rising inflow). Anything else, or
# a schedule that differs before the checkpoint, stops with the "different case" message, a
# non-zero status and the run folder untouched (case.toml and the checkpoints byte-identical).
# Oracle: the rule itself (exit status, message, cmp of the folder's files).
set -euo pipefail
ibdem=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
base='title = "restart rules"
[insertion]
rate = 100.0
[output]
every = 0.05
checkpoint_every = 0.1'
printf '%s\n[time]\nend = 0.2\n' "$base" > "$work/a.toml"
"$ibdem" run "$work/a.toml" --out "$work/run" > "$work/a.log"
fail=0
# (log.txt records the refused attempt; ibdem.lock holds the pid of the last claimant.)
snapshot() { (cd "$work/run" && find . -type f ! -name log.txt ! -name ibdem.lock -print0 | sort -z | xargs -0 md5sum); }
before=$(snapshot)
reject() {  # NAME FILE: the restart must fail with the message and leave the folder as it was
  if "$ibdem" run "$2" --restart "$work/run" > "$work/$1.log" 2>&1; then
    echo "FAIL ($1): restart accepted"; fail=1
  elif ! grep -q "different case" "$work/$1.log"; then
    echo "FAIL ($1): no 'different case' message:"; cat "$work/$1.log"; fail=1
  elif [ "$(snapshot)" != "$before" ]; then
    echo "FAIL ($1): the run folder changed"; fail=1
  else
    echo "rejected as it should: $1"
  fi
}
printf '%s\n[time]\nend = 0.3\n' "${base/rate = 100.0/rate = 50.0}" > "$work/rate.toml"
reject other_rate "$work/rate.toml"
printf '%s\n[time]\nend = 0.3\n[inlet]\nschedule = [[0.0, 0.06], [0.1, 0.08]]\n' "$base" \
  > "$work/early.toml"
reject schedule_before_checkpoint "$work/early.toml"
# accepted: the same inflow (0.06 m/s) up to t = 0.2 s, then rising; adaptive steps from now on
printf '%s\n[time]\nend = 0.3\n[inlet]\nschedule = [[0.0, 0.06], [0.2, 0.06], [0.3, 0.1]]\n[fluid]\nstep_control = "adaptive"\ncfl = 0.4\n' \
  "${base/restart rules/restart rules, continued}" > "$work/later.toml"
if "$ibdem" run "$work/later.toml" --restart "$work/run" > "$work/later.log" 2>&1 &&
   grep -q "inlet schedule changes after t = 0.2" "$work/run/log.txt" &&
   grep -q "step control changes to adaptive" "$work/run/log.txt" &&
   grep -q "^end = 0.3" "$work/run/case.toml" && grep -q "0.3, 0.1" "$work/run/case.toml"; then
  echo "accepted as it should: schedule changing after the checkpoint"
else
  echo "FAIL: the later schedule change was not accepted"; cat "$work/later.log"; fail=1
fi
exit $fail
