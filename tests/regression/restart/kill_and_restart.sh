#!/usr/bin/env bash
# Restart equals an uninterrupted run (DESIGN §6): run a small elbow case to the end; run it
# again, kill it with SIGKILL as soon as a checkpoint after t = 0 is complete, restart it with
# --restart, and require the final checkpoint (the whole DEM state, insertion counters and RNG
# included), series.csv, exits.csv, the .pvd series and the last particle VTK file to be
# byte-identical to the uninterrupted run's. Oracle: bit-for-bit equality; no tolerance.
set -euo pipefail
ibdem=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/case.toml" <<'TOML'
title = "restart test"
[insertion]
rate = 200.0
[time]
end = 0.6
[output]
every = 0.05
checkpoint_every = 0.1
TOML
"$ibdem" run "$work/case.toml" --out "$work/a" > "$work/a.log"

"$ibdem" run "$work/case.toml" --out "$work/b" > "$work/b.log" &
pid=$!
for _ in $(seq 1 6000); do
  latest=$(cat "$work/b/checkpoints/latest" 2>/dev/null || true)
  if [ -n "$latest" ] && [ "$latest" != "t00000.000000000" ]; then break; fi
  sleep 0.01
done
kill -9 "$pid" 2>/dev/null || { echo "FAIL: the run ended before it could be killed"; exit 1; }
wait "$pid" 2>/dev/null || true
echo "killed after checkpoint $(cat "$work/b/checkpoints/latest")"
"$ibdem" run "$work/case.toml" --restart "$work/b" > "$work/b2.log"

fail=0
final=$(cat "$work/a/checkpoints/latest")
for f in "checkpoints/$final/state.bin" series.csv exits.csv wall_wear.csv particles.pvd contacts.pvd \
         "vtk/$(ls "$work/a/vtk" | grep particles | tail -n 1)"; do
  if cmp -s "$work/a/$f" "$work/b/$f"; then echo "identical: $f"; else echo "DIFFERENT: $f"; fail=1; fi
done
if ls "$work"/b/*.tmp "$work"/b/*/*.tmp >/dev/null 2>&1; then echo "FAIL: .tmp files left"; fail=1; fi
exit $fail
