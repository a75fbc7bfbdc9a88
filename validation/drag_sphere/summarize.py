#!/usr/bin/python3
"""summarize.py: tables and figure of the fixed-sphere drag runs (validation/drag_sphere).

Reads <runs>/<name>/summary.txt of every run of run_all.sh and writes
  <docs>/drag_sphere.csv  one row per run (all summary fields, Brown-Lawler C_D, error);
  <docs>/drag_sphere.md   the tables: Re x resolution (C_D, Brown-Lawler, error, wall time),
                          the domain (blockage) effect and the domain-corrected column, the two
                          force models, the lattice-position sensitivity at Re = 100;
  <docs>/drag_sphere.png  C_D vs Re, log-log, with the Brown-Lawler correlation.
Reference: Brown & Lawler 2003, J. Environ. Eng. 129(3):222, eq. 19 (data/drag_correlations.csv).
Usage: summarize.py --runs build-drag/drag_runs --docs docs/validation
       summarize.py --stored --docs docs/validation   # the page from the stored drag_sphere.csv
The page is always written from drag_sphere.csv (with --runs: after writing it from the runs), so
both forms give the same page; the machine, threads and dates of the runs are kept beside it in
drag_sphere.provenance (from the runs' provenance.json where they wrote one).
"""
import argparse
import csv
import datetime
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import docs_gen as dg  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from ibdem.provenance import cpu_model, machine_with_host  # noqa: E402
RES = [1, 5, 10, 20, 50, 100, 200, 500, 700, 1000]
CPDS = [2, 4, 6]


def brown_lawler(re):
    """Brown & Lawler 2003, eq. 19 (Re < 2e5)."""
    return 24.0 / re * (1.0 + 0.150 * re**0.681) + 0.407 / (1.0 + 8710.0 / re)


def check_correlation():
    """The formula against the tabulated values of data/drag_correlations.csv."""
    with open(os.path.join(HERE, "data", "drag_correlations.csv")) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    for r in rows:
        re, cd = float(r["Re"]), float(r["BrownLawler"])
        if abs(brown_lawler(re) / cd - 1.0) > 1e-3:
            sys.exit(f"summarize.py: Brown-Lawler formula {brown_lawler(re)} != table {cd} at Re {re}")
    return rows


def read_runs(runs):
    out = {}
    for name in sorted(os.listdir(runs)):
        p = os.path.join(runs, name, "summary.txt")
        if not os.path.isfile(p):
            continue
        d = {}
        with open(p) as f:
            for line in f:
                parts = line.split(None, 1)
                if len(parts) == 2:
                    d[parts[0]] = parts[1].strip()
        for k in list(d):
            try:
                d[k] = float(d[k])
            except ValueError:
                pass
        d["name"] = name
        d["date"] = datetime.datetime.fromtimestamp(os.path.getmtime(p), datetime.timezone.utc)
        d["cd_bl"] = brown_lawler(d["re"])
        d["err"] = d["cd_mean"] / d["cd_bl"] - 1.0
        out[name] = d
    return out


def read_stored(csv_path):
    """The rows of drag_sphere.csv as read_runs gives them (numbers as float, date as datetime,
    U = Re nu / d with d = 6 mm)."""
    out = {}
    with open(csv_path, newline="") as f:
        for r in csv.DictReader(f):
            d = {}
            for k, v in r.items():
                try:
                    d[k] = float(v)
                except ValueError:
                    d[k] = v
            d["date"] = datetime.datetime.strptime(r["date"], "%Y-%m-%dT%H:%M:%SZ").replace(
                tzinfo=datetime.timezone.utc)
            d["U"] = float(f"{d['re'] * d['nu'] / 0.006:.6g}")
            d["cd_bl"] = brown_lawler(d["re"])
            d["err"] = d["cd_mean"] / d["cd_bl"] - 1.0
            out[d["name"]] = d
    return out


def domain_factors(runs):
    """{Re: (C_D(large domain) / C_D(main domain), cpd)} at the same Re and resolution, the
    finest resolution that has both runs; runs maps run names (main_c6_re100, domain_c4_re20)
    to rows with cd_mean."""
    factor = {}
    for re in RES:
        for cpd in (6, 4, 2):
            big, small = runs.get(f"domain_c{cpd}_re{re}"), runs.get(f"main_c{cpd}_re{re}")
            if big and small:
                factor[re] = (float(big["cd_mean"]) / float(small["cd_mean"]), cpd)
                break
    return factor


def fmt_pct(x):
    return f"{100.0 * x:+.1f} %"


def machine():
    return machine_with_host("colon")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs")
    ap.add_argument("--stored", action="store_true",
                    help="no runs: the page from the stored DOCS/drag_sphere.csv")
    ap.add_argument("--docs", required=True)
    a = ap.parse_args()
    if not (a.runs or a.stored):
        ap.error("--runs DIR or --stored")
    check_correlation()
    csv_path = os.path.join(a.docs, "drag_sphere.csv")
    prov_path = os.path.join(a.docs, "drag_sphere.provenance")
    if not a.stored:
        write_csv(a.runs, a.docs, csv_path, prov_path)
    runs = read_stored(csv_path)
    prov = dg.read_kv(prov_path)
    render(a, runs, prov)


def write_csv(runs_dir, docs, csv_path, prov_path):
    runs = read_runs(runs_dir)
    if not runs:
        sys.exit("summarize.py: no runs in " + runs_dir)
    os.makedirs(docs, exist_ok=True)
    # ---- CSV: one row per run
    keys = ["name", "group", "re", "cpd", "model", "width", "up", "down", "offset_x", "offset_y",
            "offset_z", "nx", "ny", "nz", "h", "nu", "cfl", "steps", "t_U_d", "stop", "avg",
            "cd_mean", "cd_min", "cd_max", "cd_std", "cd_bl", "err", "cl_y_mean", "cl_z_mean",
            "internal_u_x", "wall_s", "us_per_cell_step", "poisson_iter_mean", "date"]
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys)
        for d in runs.values():
            w.writerow([d["date"].strftime("%Y-%m-%dT%H:%M:%SZ") if k == "date" else
                        (f"{d[k]:.6g}" if isinstance(d.get(k), float) else d.get(k, ""))
                        for k in keys])
    dates = sorted(d["date"] for d in runs.values())
    dg.write_kv(prov_path, dg.results_provenance(
        [os.path.join(runs_dir, n) for n in runs], machine() + " (the machine that summarized)",
        f"{dates[0]:%Y-%m-%d %H:%M} to {dates[-1]:%Y-%m-%d %H:%M} UTC (summary.txt times)"))


def render(a, runs, prov):
    def get(prefix, cpd, re):
        return runs.get(f"{prefix}_c{cpd}_re{re}")

    factor = domain_factors(runs)

    L = []
    L.append("# Drag of a fixed sphere, 1 <= Re <= 1000 (resolved coupling, validation 2)\n")
    L.append("Generated — do not edit by hand — by `validation/drag_sphere/summarize.py` from "
             "the runs of `validation/drag_sphere/run_all.sh` (one command; runs.txt lists every "
             "case), or from the stored table `docs/validation/drag_sphere.csv` alone by "
             "`scripts/regenerate_docs.sh` (`summarize.py --stored --docs docs/validation`). "
             "Paper §3.1.2 (Schnorr Filho et al. 2022, \"Drag coefficient of a fixed sphere\"); "
             "reference: Brown & Lawler 2003, J. Environ. Eng. 129(3):222, eq. 19, "
             "C_D = 24/Re (1 + 0.150 Re^0.681) + 0.407/(1 + 8710/Re) "
             "(validation/drag_sphere/data/drag_correlations.csv).\n")
    any_main = next(d for d in runs.values() if d["name"].startswith("main_"))
    W, up, down = any_main["width"], any_main["up"], any_main["down"]
    blockage = math.pi / 4.0 / W**2
    L.append("## Set-up\n")
    L.append(f"- Sphere d = 6 mm held fixed (Body with v = omega = 0 every step), rho_f = 1000 kg/m3, "
             f"inflow U = {any_main['U']:g} m/s; Re = U d / nu set by the viscosity.")
    L.append(f"- Box: inflow face x = 0 (uniform U), outflow face (zero-gradient velocity, fixed "
             f"pressure) {up + down:g} d downstream of it, sphere centre {up:g} d from the inflow "
             f"and {down:g} d from the outflow; periodic side faces, W = {W:g} d "
             f"({W * 6:g} mm) in y and z, so the flow sees a square array of spheres of pitch "
             f"W: blockage pi d^2 / (4 W^2) = {100 * blockage:.2f} % of the cross-section.")
    L.append("- Grid h = d / cpd for cpd = 2, 4, 6 cells per diameter (cpd = 2: r = h, the "
             "smallest the IB kernels allow); centre on a cell vertex (offset 0) unless stated.")
    L.append("- Step: CFL-adaptive, Courant number (sum over components) 0.5, and nu dt / h^2 <= "
             "0.08 (AB2 explicit diffusion needs < 1/12), which sets dt below Re ~ 3 cpd (17 at "
             "cpd 6). Impulsive start from u = U.")
    L.append("- Steady runs stop when (max - min)/mean of C_D over the last 3 d/U is below 5e-4 "
             "(after 10 d/U); C_D is the mean of that window. Re >= 500: a transverse initial "
             "noise of 5 % of U seeds the wake instability, 100 d/U, C_D the time average of "
             "the last 60 d/U (about 12 periods of vortex shedding at St ~ 0.2); a run whose C_D "
             "varies by < 5e-4 over its last 10 d/U is reported as steady, over that window.")
    L.append("- Force: ForceModel::forcing (forcing reaction + internal-fluid term, Kempe & "
             "Froehlich 2012) unless stated; C_D = F_x / (1/2 rho U^2 pi d^2/4).")
    dates = sorted(d["date"] for d in runs.values())
    L.append(f"- Machine: {prov.get('machine', dg.NOT_RECORDED)}; one OpenMP thread per run "
             f"(run_all.sh); the 2 cores were shared with "
             f"other engineers' jobs (load average 4-9), so wall times are upper bounds. Runs "
             f"from {dates[0]:%Y-%m-%d %H:%M} to {dates[-1]:%H:%M} UTC (each run's time in the "
             f"CSV's date column). {dg.provenance_line(prov)}\n")

    L.append("## C_D against Brown & Lawler (forcing model, main domain)\n")
    L.append("| Re | C_D BL | C_D cpd 2 | err | wall s | C_D cpd 4 | err | wall s | C_D cpd 6 | err | "
             "wall s | domain factor | cpd 6 x factor | err |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for re in RES:
        row = [f"{re}", f"{brown_lawler(re):.4f}"]
        for cpd in CPDS:
            d = get("main", cpd, re)
            if d:
                mark = {"steady": "", "t_end": "\\*"}.get(d["stop"], f" ({d['stop']})")
                row += [f"{d['cd_mean']:.4f}{mark}", fmt_pct(d["err"]), f"{d['wall_s']:.0f}"]
            else:
                row += ["-", "-", "-"]
        d6 = get("main", 6, re)
        if re in factor:
            fct, fc = factor[re]
            row.append(f"{fct:.4f} (cpd {fc})")
            if d6:
                c = d6["cd_mean"] * fct
                row += [f"{c:.4f}", fmt_pct(c / brown_lawler(re) - 1.0)]
            else:
                row += ["-", "-"]
        else:
            row += ["-", "-", "-"]
        L.append("| " + " | ".join(row) + " |")
    ok = [re for re in RES if 5 <= re <= 700 and get("main", 6, re)]
    if ok:
        worst = max(ok, key=lambda r: abs(get("main", 6, r)["err"]))
        inside = [r for r in ok if abs(get("main", 6, r)["err"]) <= 0.05]
        L.append(f"\nGoal (within 5 % for 5 <= Re <= 700 at cpd 6): met at Re = "
                 f"{', '.join(map(str, inside)) or 'none'} of {', '.join(map(str, ok))}; "
                 f"largest error {fmt_pct(get('main', 6, worst)['err'])} at Re = {worst}.")
    L.append("\\* not steady: the run stopped at its end time (100 d/U) without a steady state "
             "(vortex shedding); its C_D is the time average of the last 60 d/U, not a converged "
             "value.")
    L.append("\"domain factor\" = C_D(W = 16 d, 8 d upstream, 12 d downstream) / C_D(main domain) "
             "at the same Re and the resolution named (the blockage and inlet/outlet effect of the "
             "main domain); the corrected column applies it to cpd 6, reported separately.\n")

    unsteady = [d for d in runs.values()
                if (d["name"].startswith("main_") or d["name"].startswith("sym_")) and d["re"] >= 500]
    if unsteady:
        L.append("Unsteady runs (time average of the last 60 d/U): C_D min / max / std and mean lift:\n")
        L.append("main: seeded by a transverse initial noise of 5 % of U; sym: no noise (the "
                 "set-up is exactly symmetric about the sphere, so the wake stays axisymmetric "
                 "and the run stops when C_D settles).\n")
        L.append("| run | stop | t U/d | C_D mean | min | max | std | C_L,y | C_L,z |")
        L.append("|---|---|---|---|---|---|---|---|---|")
        for d in sorted(unsteady, key=lambda d: (d["cpd"], d["re"], d["name"])):
            L.append(f"| {d['name']} | {d['stop']} | {d['t_U_d']:.0f} | {d['cd_mean']:.4f} | "
                     f"{d['cd_min']:.4f} | {d['cd_max']:.4f} | {d['cd_std']:.4f} | "
                     f"{d['cl_y_mean']:+.4f} | {d['cl_z_mean']:+.4f} |")
        L.append("")

    for re in (20, 100):
        conv = [get("main", c, re) for c in CPDS] + [runs.get(f"conv_c8_re{re}")]
        conv = [d for d in conv if d]
        if len(conv) < 4:
            continue
        L.append(f"## Resolution trend at Re = {re}\n")
        L.append("| cpd | h mm | C_D | err vs BL | steps | wall s |")
        L.append("|---|---|---|---|---|---|")
        for d in conv:
            L.append(f"| {d['cpd']:g} | {1e3 * d['h']:.3f} | {d['cd_mean']:.4f} | {fmt_pct(d['err'])} | "
                     f"{d['steps']:.0f} | {d['wall_s']:.0f} |")
        L.append("")

    dts = [d for d in runs.values() if d["name"].startswith("dt_")]
    if dts:
        L.append("## Step size (Courant number 0.5 vs 0.25)\n")
        L.append("| Re | cpd | C_D (0.5) | C_D (0.25) | change |")
        L.append("|---|---|---|---|---|")
        for d in sorted(dts, key=lambda d: (d["cpd"], d["re"])):
            m = get("main", int(d["cpd"]), int(d["re"]))
            if m:
                L.append(f"| {d['re']:g} | {d['cpd']:g} | {m['cd_mean']:.4f} | {d['cd_mean']:.4f} | "
                         f"{fmt_pct(d['cd_mean'] / m['cd_mean'] - 1.0)} |")
        L.append("")

    dom = [d for d in runs.values() if d["name"].startswith("domain_")]
    if dom:
        L.append("## Domain (blockage) effect\n")
        L.append("| Re | cpd | C_D main (W 8 d, 4 d + 8 d) | C_D large (W 16 d, 8 d + 12 d) | "
                 "factor | wall s (large) |")
        L.append("|---|---|---|---|---|---|")
        for d in sorted(dom, key=lambda d: (d["cpd"], d["re"])):
            m = get("main", int(d["cpd"]), int(d["re"]))
            if m:
                L.append(f"| {d['re']:g} | {d['cpd']:g} | {m['cd_mean']:.4f} | {d['cd_mean']:.4f} | "
                         f"{d['cd_mean'] / m['cd_mean']:.4f} | {d['wall_s']:.0f} |")
        L.append("")

    mod = [d for d in runs.values() if d["name"].startswith("paper_")]
    if mod:
        L.append("## Force models: ForceModel::forcing vs ForceModel::paper\n")
        L.append("Same runs but for the force evaluation (the flow is the same: the model only "
                 "changes what is summed).\n")
        L.append("| Re | cpd | C_D BL | forcing | err | paper | err | paper / forcing |")
        L.append("|---|---|---|---|---|---|---|---|")
        for d in sorted(mod, key=lambda d: (d["cpd"], d["re"])):
            m = get("main", int(d["cpd"]), int(d["re"]))
            mf = f"{m['cd_mean']:.4f} | {fmt_pct(m['err'])}" if m else "- | -"
            ratio = f"{d['cd_mean'] / m['cd_mean']:.3f}" if m else "-"
            L.append(f"| {d['re']:g} | {d['cpd']:g} | {d['cd_bl']:.4f} | {mf} | {d['cd_mean']:.4f} | "
                     f"{fmt_pct(d['err'])} | {ratio} |")
        L.append("")

    off = [d for d in runs.values() if d["name"].startswith("offset_")]
    for re in sorted({int(d["re"]) for d in off}, key=lambda r: (r != 100, r)):
        base = get("main", 6, re)
        if not base:
            continue
        L.append(f"## Lattice-position sensitivity (Re = {re}, cpd 6)\n")
        L.append("Sphere centre shifted from the cell vertex by (dx, dy) h (dz = 0).\n")
        L.append("| dx / h | dy / h | C_D | vs offset 0 | err vs BL | C_L,y |")
        L.append("|---|---|---|---|---|---|")
        allc = [base] + sorted([d for d in off if int(d["re"]) == re],
                               key=lambda d: (d["offset_x"], d["offset_y"]))
        for d in allc:
            L.append(f"| {d['offset_x']:g} | {d['offset_y']:g} | {d['cd_mean']:.4f} | "
                     f"{fmt_pct(d['cd_mean'] / base['cd_mean'] - 1.0)} | {fmt_pct(d['err'])} | "
                     f"{d['cl_y_mean']:+.4f} |")
        cs = [d["cd_mean"] for d in allc]
        L.append(f"\nSpread (max - min) / mean = {100 * (max(cs) - min(cs)) / (sum(cs) / len(cs)):.2f} %"
                 f" over {len(cs)} positions.\n")

    # observations: hand-written, numbers from the runs (template observations.md.in)
    L.append(dg.render(os.path.join(HERE, "observations.md.in"),
                       dict(runs=runs, get=get, factor=factor, RES=RES)).rstrip("\n") + "\n")

    with open(os.path.join(a.docs, "drag_sphere.md"), "w") as f:
        f.write("\n".join(L) + "\n")

    # ---- figure
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    rr = [10 ** (i / 50.0) for i in range(0, 151)]
    ax.plot(rr, [brown_lawler(r) for r in rr], "k-", label="Brown & Lawler 2003")
    style = {2: ("s", "tab:red"), 4: ("^", "tab:orange"), 6: ("o", "tab:blue")}
    for cpd in CPDS:
        pts = [(re, get("main", cpd, re)["cd_mean"]) for re in RES if get("main", cpd, re)]
        if pts:
            m, c = style[cpd]
            ax.plot(*zip(*pts), m, color=c, mfc="none", label=f"{cpd} cells / d (forcing)")
    c8 = [(d["re"], d["cd_mean"]) for d in runs.values() if d["name"].startswith("conv_c8")]
    if c8:
        ax.plot(*zip(*sorted(c8)), "D", color="tab:cyan", mfc="none", label="8 cells / d (forcing)")
    pp = [(d["re"], d["cd_mean"]) for d in mod if d["cpd"] == 6]
    if pp:
        ax.plot(*zip(*sorted(pp)), "x", color="tab:green", label="6 cells / d (paper force form)")
    cor = [(re, get("main", 6, re)["cd_mean"] * factor[re][0]) for re in RES
           if re in factor and get("main", 6, re)]
    if cor:
        ax.plot(*zip(*cor), "+", color="tab:purple", ms=9, label="6 cells / d x domain factor")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("Re = U d / nu")
    ax.set_ylabel("C_D")
    ax.set_title(f"Fixed sphere, W = {W:g} d periodic ({100 * blockage:.1f} % blockage)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.docs, "drag_sphere.png"), dpi=120, metadata={"Software": None})
    print("wrote", os.path.join(a.docs, "drag_sphere.md"), "(.csv, .png)")


if __name__ == "__main__":
    main()
