#!/usr/bin/python3
"""The tables of the stored benchmark rows (docs/bench/*.csv) as one generated page,
docs/bench/tables.md; docs/performance.md quotes them.

    /usr/bin/python3 scripts/bench_tables.py [--bench docs/bench]   (run by scripts/regenerate_docs.sh)

fluid_vs_pisofoam*.csv (bench/fluid/compare_pisofoam.sh): one row per code and round; the rows
of one round (same round and spin-up) ran side by side, one after the other, so each round is a
pair. Per pair: cell-updates per CPU-second and per wall-second of each code and their ratio
ibdem / pisoFoam. The headline of a file is the **median of the paired ratios** (CPU time); the
ratio of the two codes' medians pairs rounds that did not run side by side and is given only for
comparison. Rounds with a spin-up (spinup_s > 0) are listed but left out of the medians.

dem_vs_liggghts.csv (bench/dem/compare_liggghts.sh): per grain count and round, the best of the
two timed blocks of each code and their ratio.

Provenance: machine and date from the rows; threads: one (both scripts run each code on one
thread); the program version is not recorded in these CSVs.
"""
import argparse
import csv
import glob
import os
import statistics


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def fluid_section(path):
    rs = rows(path)
    name = os.path.basename(path)
    by = {}
    for r in rs:
        by.setdefault((float(r["spinup_s"]), int(r["round"])), {})[r["code"]] = r
    pairs = [(k, v) for k, v in sorted(by.items()) if "pisoFoam" in v and "ibdem" in v]
    dates = sorted(r["date"] for r in rs)
    machines = sorted({r["machine"] for r in rs})
    out = [f"## {name}", "",
           f"Rows: `docs/bench/{name}` (bench/fluid/compare_pisofoam.sh; {len(pairs)} pairs). "
           f"Machine: {'; '.join(machines)}. Dates: {dates[0]} to {dates[-1]}. Threads: 1 per "
           "code (OMP_NUM_THREADS=1; pisoFoam serial). Program version: not recorded in the "
           "rows. Cells: pisoFoam "
           f"{pairs[0][1]['pisoFoam']['cells']}, ibdem {pairs[0][1]['ibdem']['cells']}; "
           f"{pairs[0][1]['ibdem']['steps']} timed steps after the warm-up.", "",
           "| round | spin-up (s) | load (pisoFoam / ibdem) | pisoFoam cell-updates per CPU-s "
           "(s/step, p it.) | ibdem cell-updates per CPU-s (ms/step, p it.) | ratio (CPU) | "
           "ratio (wall) |",
           "|---|---|---|---|---|---|---|"]
    cpu_r, wall_r = [], []
    for (spin, rnd), v in pairs:
        p, i = v["pisoFoam"], v["ibdem"]
        rc = float(i['cpu_cell_updates_per_s']) / float(p['cpu_cell_updates_per_s'])
        rw = float(i["cell_updates_per_s"]) / float(p["cell_updates_per_s"])
        if spin == 0:
            cpu_r.append(rc)
            wall_r.append(rw)
        steps = float(p["steps"])
        out.append(f"| {rnd} | {spin:g} | {p['load1']} / {i['load1']} | "
                   f"{float(p['cpu_cell_updates_per_s']):.2e} "
                   f"({float(p['cpu_seconds']) / steps:.3f} s, {p['p_iters_per_step']}) | "
                   f"{float(i['cpu_cell_updates_per_s']):.2e} "
                   f"({1e3 * float(i['cpu_seconds']) / float(i['steps']):.1f} ms, "
                   f"{i['p_iters_per_step']}) | {rc:.2f} | {rw:.2f} |")
    if cpu_r:
        med = {c: statistics.median(float(v[c]["cpu_cell_updates_per_s"])
                                    for (s, _), v in pairs if s == 0)
               for c in ("pisoFoam", "ibdem")}
        out += ["", f"**Median of the {len(cpu_r)} paired ratios (rounds without spin-up): "
                f"{statistics.median(cpu_r):.2f} (CPU time)**, {statistics.median(wall_r):.2f} "
                f"(wall time); range {min(cpu_r):.2f}-{max(cpu_r):.2f} (CPU). The ratio of the "
                f"two medians, {med['ibdem']:.2e} / {med['pisoFoam']:.2e} = "
                f"{med['ibdem'] / med['pisoFoam']:.2f}, is not a paired figure and not the "
                "headline."]
    return out + [""]


def dem_section(path):
    rs = rows(path)
    name = os.path.basename(path)
    machines = sorted({r["machine"] for r in rs})
    dates = sorted({r["date"] for r in rs})
    out = [f"## {name}", "",
           f"Rows: `docs/bench/{name}` (bench/dem/compare_liggghts.sh). Machine: "
           f"{'; '.join(machines)}. Dates: {', '.join(dates)}. Threads: 1 per code. Program "
           "version: not recorded in the rows. Best of the two timed blocks of each run.", "",
           "| grains | round | load | ibdem particle-steps/s | LIGGGHTS 3.8 | ratio |",
           "|---|---|---|---|---|---|"]
    for r in rs:
        ib = max(float(r["ibdem_bed_ps"]), float(r["ibdem_bed_ps_repeat"]))
        lg = max(float(r["liggghts_bed_ps"]), float(r["liggghts_bed_ps_repeat"]))
        out.append(f"| {r['n']} | {r['round']} | {r['load1']} | {ib:.2e} ({1e9 / ib:.0f} ns) | "
                   f"{lg:.2e} ({1e9 / lg:.0f} ns) | {ib / lg:.2f} |")
    return out + [""]


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                    "..", "docs", "bench"))
    a = ap.parse_args()
    md = ["# Benchmark tables from the stored rows", "",
          "Generated — do not edit by hand — by `scripts/bench_tables.py` (run by "
          "`scripts/regenerate_docs.sh`) from the CSV rows in docs/bench/; docs/performance.md "
          "quotes these tables and says which of its other figures have no stored rows.", ""]
    for p in sorted(glob.glob(os.path.join(a.bench, "fluid_vs_pisofoam*.csv"))):
        md += fluid_section(p)
    for p in sorted(glob.glob(os.path.join(a.bench, "dem_vs_liggghts*.csv"))):
        md += dem_section(p)
    with open(os.path.join(a.bench, "tables.md"), "w") as f:
        f.write("\n".join(md).rstrip("\n") + "\n")


if __name__ == "__main__":
    main()
