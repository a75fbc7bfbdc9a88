#!/usr/bin/env bash
# initial.from: a fresh run that starts from another run's checkpoint (app/simulation.hpp,
# start_from). A resolved source run of the elbow (D/h = 10, grains inserted) to t = 0.13 s; then
#  same grid, from the source's folder (its latest checkpoint): the new run starts at t = 0.13 s
#    with the source's grains, so its first particle dump is byte-identical to the source's dump
#    at that step (positions, velocities, spins, forces, insertion times and quadrants), its
#    series starts at 0.13 s, and it runs on;
#  a finer grid (h halved), from the source's checkpoint folder of t = 0.12 s: the fluid is
#    resampled (log line); one output (10 steps) later its
#    kinetic energy is the source's at that time within 10 % (a field lost or shifted by a cell
#    would be far off; at t0 itself the trilinear resampling loses some, 9 % here, and the flux
#    through the outlet is short until the first projection), then it runs, and --restart
#    continues it;
#  other materials (wall.friction) accepted; rejected, with the key named and no checkpoint
#    written: other grains (particles.density), an end not after the start, a folder with no
#    checkpoint.
# Oracles: byte equality of the dumps, the 10 % bound, the rules' messages and exit codes.
set -euo pipefail
ibdem=$1
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
base='[coupling]
mode = "resolved"
[insertion]
rate = 200.0
[time]
fluid_step = 1.0e-3
[output]
every = 0.01
checkpoint_every = 0.04'
printf 'title = "source"\n%s\n[grid]\ncell_size = 0.00254\n' "${base/\[time\]/[time]
end = 0.13}" > "$work/src.toml"
"$ibdem" run "$work/src.toml" --out "$work/src" > "$work/src.log"

# same grid
printf 'title = "same grid"\n%s\n[grid]\ncell_size = 0.00254\n[initial]\nfrom = "%s"\n' \
  "${base/\[time\]/[time]
end = 0.14}" "$work/src" > "$work/same.toml"
"$ibdem" run "$work/same.toml" --out "$work/same" > "$work/same.log"
if cmp -s "$work/src/dump/particles.130.txt" "$work/same/dump/particles.130.txt"; then
  echo "same grid: first dump identical to the source's at t = 0.13 s"
else
  echo "FAIL: the first dump differs from the source's"; fail=1
fi
first=$(sed -n 2p "$work/same/series.csv" | cut -d, -f1)
last=$(tail -n 1 "$work/same/series.csv" | cut -d, -f1)
if [ "$first" = "0.13" ] && [ "$last" = "0.14" ]; then echo "same grid: series from 0.13 to 0.14 s"
else echo "FAIL: series runs from $first to $last"; fail=1; fi

# finer grid, then a restart of it
printf 'title = "finer"\n%s\n[grid]\ncell_size = 0.00127\n[initial]\nfrom = "%s"\n' \
  "${base/\[time\]/[time]
end = 0.13}" "$work/src/checkpoints/t00000.120000000" > "$work/fine.toml"
"$ibdem" run "$work/fine.toml" --out "$work/fine" > "$work/fine.log"
if grep -q "resampled from h = 0.00254 m onto h = 0.00127 m" "$work/fine/log.txt"; then
  echo "finer grid: fluid resampled"
else echo "FAIL: no resampling line in the log"; cat "$work/fine/log.txt"; fail=1; fi
col() { head -n 1 "$1" | tr , '\n' | grep -n "^$2\$" | cut -d: -f1; }
k=$(col "$work/src/series.csv" fluid_kinetic_energy)
e_src=$(awk -F, -v k="$k" '$1 == "0.13" { print $k }' "$work/src/series.csv")
e_new=$(awk -F, -v k="$k" '$1 == "0.13" { print $k }' "$work/fine/series.csv")
if awk -v a="$e_src" -v b="$e_new" 'BEGIN { r = b / a; exit !(r > 0.9 && r < 1.1) }'; then
  echo "finer grid: fluid kinetic energy at 0.13 s $e_new J against the source's $e_src J"
else echo "FAIL: fluid kinetic energy at 0.13 s $e_new J, the source's $e_src J"; fail=1; fi
sed 's/^end = 0.13/end = 0.135/' "$work/fine.toml" > "$work/fine2.toml"
if "$ibdem" run "$work/fine2.toml" --restart "$work/fine" > "$work/fine2.log" 2>&1 &&
   [ "$(tail -n 1 "$work/fine/series.csv" | cut -d, -f1)" = "0.135" ]; then
  echo "finer grid: --restart continues it to 0.135 s"
else echo "FAIL: the restart of the started run failed"; cat "$work/fine2.log"; fail=1; fi

printf '%s\n[wall]\nfriction = 0.5\n' "$(sed 's/^end = 0.14/end = 0.135/' "$work/same.toml")" \
  > "$work/wall.toml"
if "$ibdem" run "$work/wall.toml" --out "$work/wall" > "$work/wall.log" 2>&1; then
  echo "accepted as it should: another wall friction"
else echo "FAIL: another wall friction was rejected"; cat "$work/wall.log"; fail=1; fi

reject() {  # NAME FILE PATTERN: exit non-zero, the pattern in the message, no checkpoint written
  if "$ibdem" run "$2" --out "$work/$1" > "$work/$1.log" 2>&1; then
    echo "FAIL ($1): accepted"; fail=1
  elif ! grep -q "$3" "$work/$1.log"; then
    echo "FAIL ($1): message without '$3':"; cat "$work/$1.log"; fail=1
  elif [ -e "$work/$1/checkpoints" ]; then
    echo "FAIL ($1): a checkpoint was written"; fail=1
  else echo "rejected as it should: $1"; fi
}
printf '%s\n[particles]\ndensity = 1100.0\n' "$(cat "$work/same.toml")" > "$work/dens.toml"
reject other_grains "$work/dens.toml" "particles.density"
sed 's/^end = 0.14/end = 0.11/' "$work/same.toml" > "$work/early.toml"
reject end_not_after_start "$work/early.toml" "time.end"
sed "s|^from = .*|from = \"$work/nothing\"|" "$work/same.toml" > "$work/none.toml"
reject no_checkpoint "$work/none.toml" "initial.from"
exit $fail
