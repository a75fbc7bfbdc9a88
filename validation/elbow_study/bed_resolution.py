#!/usr/bin/python3
"""The elbow bed of Case II at 6 and 12 cells per diameter: the table of bed_resolution.sh.

Reads the source run (Case II, its last DRIFT s) and the two continuations RUNS/cpd6 and
RUNS/cpd12 (their last DRIFT s), each with scripts/analysis/settled.py's outputs
(settled.csv, settled_summary.csv: RUN/analysis/, the source's in RUNS/source_analysis/), its
series.csv, log.txt (the coupled step's split) and wall_time.txt. Writes
DOCS/bed_resolution.md, .csv and .png (the elbow bed's median speed and its grain count
against time, every run), and copies each continuation's small tables (case.toml,
wall_time.txt, series.csv, settled.csv, settled_summary.csv) into
DOCS/runs/bed_resolution/NAME/.

Measures (settled.py's definitions): grains in the elbow region (the bend +- 0.5 D of arc
length), mean over the window; kept fraction: of the grains in the elbow at the window's start,
those still there at its end (a resting lattice: ~1); drift: the median arc-length speed of
those kept (a resting lattice: ~0); median |v| of the elbow's grains (mean over the window's
frames); roll ratio |omega| r / |v| (1 rolling, 0 sliding), last frame; mean q6 and the
crystal-like fraction (N_b >= 6, q6 >= 0.45) of the whole elbow bed, last frame; settled grains
(|v| < 5 mm/s for 0.5 s) in the elbow, largest over the run; the fraction of the elbow grains'
wall and grain-grain contacts at the Coulomb limit (|F_t| >= 0.95 mu |F_n|: sliding) over the
window; grain-grain contacts in the whole
pipe, mean over the window; the fluid's force on the elbow's grains (outputs' fluid_force),
its component along the local centreline tangent and its magnitude, each over a grain's
buoyant weight W = (rho_s - rho_f) V g, mean over the grains and frames of the window (a grain
on the wall with friction mu = 0.25 slides when the push along the wall exceeds mu times its
load plus the uphill part of W).

Usage: bed_resolution.py --source DIR --runs DIR --drift S --docs DIR
"""
import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "scripts", "analysis"))
import ibdem_run as ir  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import docs_gen as dg  # noqa: E402


def summary(path):
    return {r[0]: r[1] for r in ir.read_csv_rows(path)}


def wall_time(run):
    p = os.path.join(run, "wall_time.txt")
    if not os.path.exists(p):
        return "", ""
    kv = dict(line.split(" = ", 1) for line in open(p).read().splitlines() if " = " in line)
    return kv.get("wall_time_s", ""), kv.get("machine", "")


def step_split(run):
    """(fluid, IB, DEM) ms per coupled step from the log's last summary line."""
    p = os.path.join(run, "log.txt")
    found = None
    if os.path.exists(p):
        for line in open(p):
            m = re.search(r"fluid ([\d.]+) ms, IB ([\d.]+) ms, DEM \(\d+ sub-steps\) ([\d.]+) ms",
                          line)
            if m:
                found = tuple(float(v) for v in m.groups())
    return found


def fluid_push(run_dir, lo, hi, t0):
    """The fluid's force on the grains in the elbow [lo, hi] (arc length) over the frames from t0:
    (mean of F . t, the component along the local centreline tangent, the flow direction; mean
    |F|), both over the buoyant weight W = (rho_s - rho_f) V g of a grain, over the frames that
    carry the fluid force (outputs from 2026-12-18 on); nan if none does."""
    run = ir.Run(run_dir)
    rho_s = float(run.case["particles"]["density"])
    rho_f = float(run.case["fluid"]["density"])
    d = run.grain_diameter
    w = (rho_s - rho_f) * np.pi / 6.0 * d ** 3 * 9.81
    axial, mag = [], []
    for fr in run.particle_frames():
        if fr.time < t0 - 1e-9 or not fr.n:
            continue
        if fr.fluid_force is None:  # written before the outputs carried it
            continue
        sarc, _, _ = run.pipe.locate(fr.x)
        m = (sarc >= lo) & (sarc <= hi)
        if not m.any():
            continue
        _, tan = run.pipe.centreline(sarc[m])
        f = fr.fluid_force[m]
        axial += list(np.einsum("ij,ij->i", f, tan) / w)
        mag += list(np.linalg.norm(f, axis=1) / w)
    if not axial:
        return np.nan, np.nan
    return float(np.mean(axial)), float(np.mean(mag))


def measures(name, run, analysis, drift):
    s = summary(os.path.join(analysis, "settled_summary.csv"))
    t = ir.read_csv_table(os.path.join(analysis, "settled.csv"))
    ser = ir.read_csv_table(os.path.join(run, "series.csv"))
    t_end = t["time"][-1]
    w = t["time"] >= t_end - drift - 1e-9
    ws = ser["time"] >= t_end - drift - 1e-9
    case = ir.Run(run).case  # case.toml as the run wrote it: every key present
    split = step_split(run)
    lo, hi = (float(v) for v in s["elbow_s_range"].split(":"))
    push_axial, push_mag = fluid_push(run, lo, hi, t_end - drift)
    wall, machine = wall_time(run)
    return dict(
        run=name, cells_per_diameter=float(case["grid"]["cells_per_diameter"]),
        fluid_step=float(case["time"]["fluid_step"]),
        friction=float(case["particles"]["friction"]),
        window=f"{t_end - drift:.6g}-{t_end:.6g}",
        grains_elbow=float(np.mean(t["grains_elbow"][w])),
        kept_fraction=float(s["elbow_kept_fraction"]),
        drift_speed=float(s["elbow_drift_speed_median"]),
        speed_median=float(np.nanmean(t["elbow_speed_median"][w])),
        roll_ratio=float(s["elbow_roll_ratio_median_end"]),
        q6=float(s["elbow_mean_q6_end"]),
        crystal=float(s["elbow_fraction_crystal_end"]),
        settled_max=int(float(s["settled_elbow_max"])),
        wall_at_limit=float(s.get("elbow_wall_contacts_at_limit", "nan")),
        grain_at_limit=float(s.get("elbow_grain_contacts_at_limit", "nan")),
        contacts_gg=float(np.mean(ser["contacts_grain_grain"][ws])),
        grains_pipe=float(np.mean(ser["grains"][ws])),
        fluid_axial_over_w=push_axial, fluid_mag_over_w=push_mag,
        step_fluid_ms=split[0] if split else float("nan"),
        step_ib_ms=split[1] if split else float("nan"),
        step_dem_ms=split[2] if split else float("nan"),
        wall_s=wall, machine=machine, t=t["time"], v=t["elbow_speed_median"],
        n=t["grains_elbow"])


KEYS = ["run", "cells_per_diameter", "fluid_step", "friction", "window", "grains_elbow",
        "kept_fraction", "drift_speed", "speed_median", "roll_ratio", "q6", "crystal",
        "settled_max", "wall_at_limit", "grain_at_limit", "contacts_gg", "grains_pipe",
        "fluid_axial_over_w", "fluid_mag_over_w", "step_fluid_ms", "step_ib_ms", "step_dem_ms",
        "wall_s"]
SOURCE_ROW = "Case II itself (6 cells/d, continuous)"


def main():
    ap = argparse.ArgumentParser(description="The bed-resolution table and page. With --runs: "
                                 "measure the run folders, store their small tables under "
                                 "DOCS/runs/bed_resolution/ and write the page; with --stored: "
                                 "write the page from the stored DOCS/bed_resolution.csv and "
                                 "DOCS/runs/ alone (no run folders; the figure is kept as it is: "
                                 "it needs the source run's settled.csv, which is not stored).")
    ap.add_argument("--source")
    ap.add_argument("--runs")
    ap.add_argument("--stored", action="store_true")
    ap.add_argument("--drift", type=float, default=2.0)
    ap.add_argument("--docs", required=True)
    ap.add_argument("extra", nargs="*", help="more runs in RUNS (e.g. mu0.35), each a row")
    a = ap.parse_args()
    if not a.stored and not (a.source and a.runs):
        ap.error("--source and --runs, or --stored")
    archive = os.path.join(a.docs, "runs", "bed_resolution")
    if a.stored:
        rows = dg.read_rows(os.path.join(a.docs, "bed_resolution.csv"))
        for r in rows:
            t0, t1 = (float(v) for v in str(r["window"]).split("-"))
            r["window_s"] = f"{t1 - t0:g}"
    else:
        rows = [measures(SOURCE_ROW, a.source, os.path.join(a.runs, "source_analysis"), a.drift)]
        for n in ["cpd6", "cpd12"] + a.extra:
            d = os.path.join(a.runs, n)
            if os.path.exists(os.path.join(d, "analysis", "settled_summary.csv")):
                rows.append(measures(n, d, os.path.join(d, "analysis"), a.drift))
        # the small tables of each continuation, kept in git (the run folders are not)
        import shutil
        for n in ["cpd6", "cpd12"] + a.extra:
            src = os.path.join(a.runs, n)
            dst = os.path.join(archive, n)
            if not os.path.isdir(src):
                continue
            os.makedirs(dst, exist_ok=True)
            for f in ("case.toml", "wall_time.txt", "series.csv", "provenance.json",
                      os.path.join("analysis", "settled.csv"),
                      os.path.join("analysis", "settled_summary.csv")):
                if os.path.isfile(os.path.join(src, f)):
                    shutil.copyfile(os.path.join(src, f), os.path.join(dst, os.path.basename(f)))
        os.makedirs(a.docs, exist_ok=True)
        ir.write_csv(os.path.join(a.docs, "bed_resolution.csv"), KEYS,
                     [[r[k] for k in KEYS] for r in rows])
        plot_rows = rows
        rows = dg.read_rows(os.path.join(a.docs, "bed_resolution.csv"))  # the page: as stored
        for r in rows:
            r["window_s"] = f"{a.drift:g}"
    # provenance of each row's run: the stored run folder (the source: Case II's archive)
    prov_dirs = {SOURCE_ROW: os.path.join(a.docs, "runs", "case_II")}
    for r in rows:
        prov_dirs.setdefault(r["run"], os.path.join(archive, r["run"]))
    drift = rows[-1]["window_s"]
    md = ["# The elbow bed of Case II under grid refinement", "",
          "Generated (do not edit by hand) by `validation/elbow_study/bed_resolution.sh` from the "
          "runs, or from the stored table `docs/elbow-study/bed_resolution.csv` by "
          "`scripts/regenerate_docs.sh` (`validation/elbow_study/bed_resolution.py --stored "
          "--docs docs/elbow-study`); each run's machine, threads and program below, its load in "
          "its wall_time.txt. "
          "Both continuations start from the 10-s checkpoint of Case II (`initial.from`: the "
          "same grains, contact histories and insertion sequence; the fluid velocity "
          "resampled, the pressure afresh) and run at U = 0.06 m/s, Gamma = 50 /s; measures "
          f"over the last {drift} s of each run (settled.py; definitions in "
          "validation/elbow_study/bed_resolution.py). A resting lattice (the paper's) has kept "
          "fraction ~1 and drift ~0.", "",
          "| run | cells/d | dt (s) | friction | window (s) | grains in the elbow | kept fraction | drift "
          "(m/s) | median \\|v\\| (m/s) | roll ratio | q6 | crystal-like | settled (max) | "
          "wall / grain contacts at the Coulomb limit | "
          "contacts g-g | fluid force along the pipe / W | \\|fluid force\\| / W | "
          "fluid / IB / DEM ms per step | wall s |",
          "|" + "---|" * 19]
    for r in rows:
        md.append(
            f"| {r['run']} | {r['cells_per_diameter']:g} | {r['fluid_step']:g} | "
            f"{r['friction']:g} | {r['window']} "
            f"| {r['grains_elbow']:.1f} | {r['kept_fraction']:.2f} | {r['drift_speed']:.4f} | "
            f"{r['speed_median']:.4f} | {r['roll_ratio']:.2f} | {r['q6']:.3f} | "
            f"{r['crystal']:.2f} | {int(r['settled_max'])} | "
            f"{r['wall_at_limit']:.2f} / {r['grain_at_limit']:.2f} | {r['contacts_gg']:.0f} | "
            f"{r['fluid_axial_over_w']:.3f} | {r['fluid_mag_over_w']:.3f} | "
            f"{r['step_fluid_ms']:.0f} / {r['step_ib_ms']:.0f} / {r['step_dem_ms']:.1f} | "
            f"{dg.f(r['wall_s'], 0)} |")
    md += ["", "Provenance of each run (its stored folder under docs/elbow-study/runs/: "
           "provenance.json where the run wrote one, else its wall_time.txt):", "",
           "| run | " + dg.PROVENANCE_HEADER[2:], "|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['run']} | " + dg.provenance_cells(dg.provenance(prov_dirs[r['run']]))
                  + " |")
    md += ["", "![bed](bed_resolution.png)"]
    byname = {r["run"]: r for r in rows}
    drag_csv = os.path.join(ROOT, "docs", "validation", "drag_convergence.csv")
    names = dict(rows=rows, src=byname.get(SOURCE_ROW), c6=byname.get("cpd6"),
                 c12=byname.get("cpd12"), mu35=byname.get("mu0.35"), mu5=byname.get("mu0.5"),
                 drag=dg.read_rows(drag_csv) if os.path.exists(drag_csv) else [])
    template = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                            "bed_resolution_discussion.md.in")
    if os.path.exists(template) and all(names[k] for k in ("src", "c6", "c12", "mu35", "mu5")):
        md += ["", dg.render(template, names).rstrip()]
    with open(os.path.join(a.docs, "bed_resolution.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))
    if a.stored:
        return
    rows = plot_rows

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
    for r, style in zip(rows, ("0.5", "b-", "r-", "g--", "m--", "c--")):
        ax[0].plot(r["t"], r["v"], style, lw=0.9, label=r["run"])
        ax[1].plot(r["t"], r["n"], style, lw=0.9, label=r["run"])
    ax[0].axhline(0.005, color="k", lw=0.5, ls="--")
    ax[0].set_ylabel("median |v| in the elbow (m/s)")
    ax[1].set_ylabel("grains in the elbow")
    ax[1].set_xlabel("t (s)")
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.docs, "bed_resolution.png"), dpi=120, metadata={"Software": None})
    plt.close(fig)


if __name__ == "__main__":
    main()
