#!/usr/bin/env bash
# Check that every generated documentation page regenerates from the stored outputs: copy this
# checkout's tracked files into a temporary folder, run scripts/regenerate_docs.sh there, and
# compare the regenerated docs/ (and the other folders the generators write) with this
# checkout's. Fails (exit 1) with the differences when a committed page, table or stored derived
# CSV differs. PNG figures are regenerated but not compared: their bytes depend on the
# matplotlib and FreeType versions; the tables and pages they illustrate are compared.
# docs/case-file.md is compared when an ibdem program is found (IBDEM_EXE, default
# build/src/app/ibdem, as scripts/test.sh builds it); otherwise it is skipped, said so.
#
#   bash scripts/check_docs.sh        # about 20 s
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# the tracked files as they are in this checkout (deleted ones left out)
git ls-files -z | while IFS= read -r -d '' f; do [ -e "$f" ] && printf '%s\0' "$f"; done |
  tar --null -T - -cf - | tar -xf - -C "$tmp"
exe=${IBDEM_EXE:-$root/build/src/app/ibdem}
case "$exe" in /*) ;; *) exe="$root/$exe" ;; esac
IBDEM_EXE=$exe bash "$tmp/scripts/regenerate_docs.sh"
status=0
for d in docs validation/settling_tube/results; do
  if ! diff -r -x '*.png' -x '__pycache__' "$root/$d" "$tmp/$d" > "$tmp/diff.txt" 2>&1; then
    # untracked files of this checkout (not copied) are no difference of the committed pages
    grep -v "^Only in $root/" "$tmp/diff.txt" > "$tmp/diff2.txt" || true
    if [ -s "$tmp/diff2.txt" ]; then
      sed "s|$tmp/||g; s|$root/||g" "$tmp/diff2.txt"
      status=1
    fi
  fi
done
if [ $status -ne 0 ]; then
  echo "check_docs: the pages above differ from a regeneration from the stored outputs;" >&2
  echo "  run 'bash scripts/regenerate_docs.sh' and commit the result (or fix the generator)." >&2
  exit 1
fi
[ -x "$exe" ] || echo "check_docs: docs/case-file.md not checked (no ibdem program at $exe)"
echo "check_docs: every generated page matches its regeneration (PNGs not compared)"
