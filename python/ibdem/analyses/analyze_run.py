"""Run every analysis of scripts/analysis/ on a finished ibdem run (docs/analysis.md).

    scripts/analysis/analyze_run.py RUN_DIR [--out DIR] [--only NAME,NAME...]

Reads RUN_DIR's outputs (docs/outputs.md; nothing is re-run) and writes, for each analysis,
DIR/<analysis>.csv and DIR/<analysis>.png (plus <analysis>_summary.csv and other tables the
analysis documents), default DIR = RUN_DIR/analysis. Also writes DIR/summary.csv (every scalar
result: analysis, quantity, value, unit, definition) and DIR/index.csv (analysis, status
ok/skipped/failed, seconds, message); with --only, the rows of the other analyses already in
those two tables are kept. An analysis whose inputs the run lacks (fluid_velocity in
a DEM-only run) is skipped; the exit status is 1 if any analysis failed, else 0.
"""
import argparse
import os
import sys
import time
import traceback

from ibdem import reader as ir
from ibdem.analyses import fluid_velocity
from ibdem.analyses import force_network
from ibdem.analyses import region_speeds
from ibdem.analyses import settled
from ibdem.analyses import snapshots
from ibdem.analyses import steady_state
from ibdem.analyses import trajectories
from ibdem.analyses import void_fraction

ANALYSES = [steady_state, region_speeds, snapshots, void_fraction, fluid_velocity,
            force_network, trajectories, settled]


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--out", help="output folder (default RUN_DIR/analysis)")
    ap.add_argument("--only", help="comma-separated analysis names (default: all)")
    args = ap.parse_args()
    out = args.out or os.path.join(args.run_dir, "analysis")
    os.makedirs(out, exist_ok=True)
    run = ir.Run(args.run_dir)
    wanted = args.only.split(",") if args.only else [m.NAME for m in ANALYSES]
    unknown = set(wanted) - {m.NAME for m in ANALYSES}
    if unknown:
        ap.error(f"unknown analyses: {', '.join(sorted(unknown))}")
    index, summary = [], []
    failed = False
    for mod in ANALYSES:
        if mod.NAME not in wanted:
            continue
        t0 = time.time()
        try:
            items = mod.run(run, out) or []
            summary += [(mod.NAME, *it) for it in items]
            status, msg = "ok", ""
        except ir.Skip as e:
            status, msg = "skipped", str(e)
        except Exception as e:  # report and go on with the others
            traceback.print_exc()
            status, msg, failed = "failed", f"{type(e).__name__}: {e}", True
        dt = time.time() - t0
        index.append((mod.NAME, status, round(dt, 3), msg))
        print(f"{mod.NAME:16s} {status:8s} {dt:6.2f} s {msg}")
    if args.only:  # keep the rows of the analyses not re-run (the tables are cumulative)
        done = {m.NAME for m in ANALYSES if m.NAME in wanted}
        for name, rows, width in (("summary.csv", summary, 5), ("index.csv", index, 4)):
            old = os.path.join(out, name)
            if os.path.exists(old):
                kept = [tuple(r) for r in ir.read_csv_rows(old) if r and r[0] not in done]
                rows[:0] = [r for r in kept if len(r) == width]
    ir.write_csv(os.path.join(out, "summary.csv"),
                 ["analysis", "quantity", "value", "unit", "definition"], summary)
    ir.write_csv(os.path.join(out, "index.csv"), ["analysis", "status", "seconds", "message"],
                 index)
    print(f"outputs in {out}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
