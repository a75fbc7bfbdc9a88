#!/usr/bin/python3
"""The table of run_convergence.sh: the fixed-sphere drag under refinement.

Reads <runs>/<name>/summary.txt of run_convergence.sh's runs (c6_re100, c12_re20, ...) and the
domain factors of run_all.sh's recorded runs (<docs>/drag_sphere.csv: C_D(W 16 d, 8 d + 12 d) /
C_D(main) at the same Re, summarize.domain_factors), and writes <docs>/drag_convergence.csv and
.md: C_D, its error against Brown & Lawler (2003, eq. 19), the same after the domain factor,
and at Re = 100 the observed order and extrapolated C_D of the 6 / 12 / 16 series.
Usage: convergence.py --runs DIR --docs DIR
       convergence.py --stored --docs DIR   # the page from the stored drag_convergence.csv
The page is always written from drag_convergence.csv (with --runs: after writing it), so both
forms give the same page; machine, threads and dates of the runs in drag_convergence.provenance.
Runs that stopped at t_end (Re >= 500: vortex shedding, no steady state) are marked as not
steady: their C_D is a mean over the last 10 d/U of 40 d/U, not a converged value.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from summarize import brown_lawler, check_correlation, domain_factors, machine, read_runs  # noqa
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "scripts"))
import docs_gen as dg  # noqa: E402


def order_fit(c6, c12, c16):
    """C_D(h) = C + A h^p through h = 1, 1/2, 3/8 (units of d/6): (p, C) by bisection on p, or
    None where the three are not monotone in a way such a curve can fit."""
    g = lambda p: (1 - 0.5 ** p) / (0.5 ** p - 0.375 ** p)  # noqa: E731
    target = (c6 - c12) / (c12 - c16)
    lo, hi = 0.05, 4.0
    if (g(lo) - target) * (g(hi) - target) >= 0:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if (g(lo) - target) * (g(mid) - target) <= 0:
            hi = mid
        else:
            lo = mid
    p = 0.5 * (lo + hi)
    return p, c6 - (c6 - c12) / (1 - 0.5 ** p)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs")
    ap.add_argument("--stored", action="store_true")
    ap.add_argument("--docs", required=True)
    a = ap.parse_args()
    if not (a.runs or a.stored):
        ap.error("--runs DIR or --stored")
    check_correlation()
    with open(os.path.join(a.docs, "drag_sphere.csv")) as f:
        factor = {re: fc[0] for re, fc in
                  domain_factors({r["name"]: r for r in csv.DictReader(f)}).items()}
    csv_path = os.path.join(a.docs, "drag_convergence.csv")
    prov_path = os.path.join(a.docs, "drag_convergence.provenance")
    if not a.stored:
        write_csv(a.runs, factor, csv_path, prov_path)
    rows = dg.read_rows(csv_path)
    for r in rows:
        for k in ("re", "cpd", "steps"):
            r[k] = int(r[k])
    render(a, rows, factor, dg.read_kv(prov_path))


def write_csv(runs_dir, factor, csv_path, prov_path):
    rows = []
    runs = read_runs(runs_dir)
    for d in runs.values():
        re = int(d["re"])
        rows.append(dict(re=re, cpd=int(d["cpd"]), forcing_time=d.get("forcing_time", ""),
                         cd=d["cd_mean"], cd_bl=d["cd_bl"], err=d["err"],
                         err_domain=d["cd_mean"] * factor.get(re, math.nan) / d["cd_bl"] - 1,
                         steps=int(d["steps"]), stop=d["stop"], wall_s=d["wall_s"]))
    if not rows:
        sys.exit("convergence.py: no runs in " + runs_dir)
    rows.sort(key=lambda r: (r["re"], r["cpd"]))
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    dates = sorted(d["date"] for d in runs.values())
    dg.write_kv(prov_path, dg.results_provenance(
        [os.path.join(runs_dir, n) for n in runs], machine() + " (the machine that summarized)",
        f"{dates[0]:%Y-%m-%d} to {dates[-1]:%Y-%m-%d} (summary.txt times)"))


def render(a, rows, factor, prov):
    md = ["# Fixed-sphere drag under refinement (resolved coupling, validation 2)", "",
          "Generated — do not edit by hand — by `validation/drag_sphere/run_convergence.sh` "
          "from the runs, or from the stored `docs/validation/drag_convergence.csv` by "
          "`scripts/regenerate_docs.sh` (`convergence.py --stored --docs docs/validation`). "
          + dg.provenance_line(prov)
          + " The product's forcing: `--forcing_time 0.001` (tau0 = 1 ms, "
          "docs/theory/coupling.md step 4); main domain of docs/validation/drag_sphere.md "
          "(W = 8 d periodic, 4 d up, 8 d down, blockage 1.23 %); CFL-adaptive step (Courant 0.5); "
          "steady stop as there (stop = steady; Re >= 500 shed vortices: 40 d/U, C_D the mean of "
          "the last 10 d/U, stop = t_end). Reference: Brown & Lawler 2003, eq. 19. \"domain-corrected\" "
          "multiplies by that page's factor C_D(W 16 d, 8 d + 12 d) / C_D(main) at the same Re. "
          "**Not steady** (stop = t_end): the run never reached a steady state (vortex "
          "shedding); its C_D is the mean of its last 10 d/U, not a converged value, and is "
          "to be quoted as such.",
          "",
          "| Re | cells/d | C_D | Brown & Lawler | error | domain-corrected error | steps | stop "
          "| state | wall s |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        state = "steady" if r["stop"] == "steady" else "**not steady** (mean of the last 10 d/U)"
        md.append(f"| {r['re']:g} | {r['cpd']:g} | {r['cd']:.4f} | {r['cd_bl']:.4f} | "
                  f"{100 * r['err']:+.1f} % | {100 * r['err_domain']:+.1f} % | {r['steps']} | "
                  f"{r['stop']} | {state} | {r['wall_s']:.0f} |")
    s = {r["cpd"]: r["cd"] for r in rows if r["re"] == 100}
    fit = order_fit(s[6], s[12], s[16]) if all(c in s for c in (6, 12, 16)) else None
    if fit:
        p, c = fit
        bl = brown_lawler(100)
        md += ["", f"Re = 100, cells/d 6 / 12 / 16: observed order p = {p:.2f} (fit of "
               f"C_D = C + A h^p through the three), extrapolated C_D = {c:.4f} "
               f"({100 * (c / bl - 1):+.1f} % against Brown & Lawler, "
               f"{100 * (c * factor[100] / bl - 1):+.1f} % domain-corrected)."]
    with open(os.path.join(a.docs, "drag_convergence.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
