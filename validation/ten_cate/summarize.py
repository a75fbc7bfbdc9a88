#!/usr/bin/python3
"""summarize.py: the ten Cate (2002) settling-sphere report, docs/validation/ten_cate.md and .csv,
and the figures ten_cate_velocity.png and ten_cate_height.png, from the run summaries and thinned
series that run_all.sh copies into docs/validation/ten_cate/, beside the experiment and the
paper's Table 2 (validation/ten_cate/data/).

Grid convergence: Roache's grid convergence index (Roache 1998, "Verification and Validation in
Computational Science and Engineering") in the form of Celik et al. (2008), J. Fluids Eng. 130,
078001, "Procedure for estimation and reporting of uncertainty due to discretization in CFD
applications", which allows a refinement ratio that is not constant: h1 < h2 < h3 (6, 4.5 and 3
cells per diameter), r21 = h2/h1 = 6/4.5, r32 = h3/h2 = 4.5/3,
  eps21 = f2 - f1, eps32 = f3 - f2, s = sign(eps32/eps21),
  p = |ln|eps32/eps21| + q(p)| / ln r21,  q(p) = ln((r21^p - s)/(r32^p - s))   (fixed point),
  f* = (r21^p f1 - f2)/(r21^p - 1),
  GCI21 = 1.25 |(f1 - f2)/f1| / (r21^p - 1),  GCI32 = 1.25 |(f2 - f3)/f2| / (r32^p - 1),
  R = GCI32 / (r21^p GCI21)   (Roache's asymptotic-range check; 1 in the asymptotic range).
With a constant ratio q = 0 and this is Roache's three-grid procedure.

Usage: summarize.py --docs docs/validation/ten_cate --data validation/ten_cate/data
                    --out docs/validation
"""
import argparse
import csv
import glob
import json
import math
import os

import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "scripts"))
import docs_gen as dg  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from ibdem.provenance import cpu_model, machine_with_host  # noqa: E402
from ibdem.reader import read_csv_table  # noqa: E402

CASES = ["E1", "E2", "E3", "E4"]
NS = [6.0, 4.5, 3.0]  # h1 (finest), h2, h3


def read_kv(path):
    d = {}
    with open(path) as f:
        for line in f:
            parts = line.rstrip("\n").split(" ", 1)
            if len(parts) == 2:
                d[parts[0]] = parts[1]
    return d


def read_series(path):
    return read_csv_table(path)  # the package's reader (python/ibdem)


def read_table(path):
    rows = []
    with open(path) as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    for row in csv.DictReader(lines):
        rows.append(row)
    return {r["case"]: r for r in rows}


def gci(f1, f2, f3, r21, r32):
    """Celik et al. (2008) three-grid procedure (module docstring); returns a dict."""
    e21, e32 = f2 - f1, f3 - f2
    out = {"p": float("nan"), "f_star": float("nan"), "GCI21": float("nan"),
           "GCI32": float("nan"), "R": float("nan"), "s": float("nan"), "note": ""}
    if e21 == 0.0 or e32 == 0.0:
        out["note"] = "eps21 or eps32 is 0: p undefined"
        return out
    s = math.copysign(1.0, e32 / e21)
    ratio = abs(e32 / e21)
    p = abs(math.log(ratio)) / math.log(r21)
    converged = False
    for _ in range(500):
        arg = (r21 ** p - s) / (r32 ** p - s)
        if arg <= 0.0:
            break
        p_new = abs(math.log(ratio) + math.log(arg)) / math.log(r21)
        if abs(p_new - p) < 1e-12:
            p = p_new
            converged = True
            break
        p = 0.5 * p + 0.5 * p_new  # damped fixed point
    if not converged:
        out["note"] = "fixed point for p did not converge"
    a21, a32 = r21 ** p, r32 ** p
    out["s"] = s
    out["p"] = p
    out["f_star"] = (a21 * f1 - f2) / (a21 - 1.0)
    out["GCI21"] = 1.25 * abs((f1 - f2) / f1) / (a21 - 1.0)
    out["GCI32"] = 1.25 * abs((f2 - f3) / f2) / (a32 - 1.0)
    out["R"] = out["GCI32"] / (a21 * out["GCI21"])
    notes = [out["note"]] if out["note"] else []
    arg = (a21 - s) / (a32 - s)
    if arg > 0.0 and math.log(ratio) + math.log(arg) < 0.0:
        # the |.| of the p equation was taken on its negative side: the differences do not
        # shrink as an asymptotic series would (|eps21| too large for any positive order)
        notes.append("not in the asymptotic range: abs(eps32/eps21) = %.2f is below %.2f = "
                     "ln r32/ln r21, the least ratio a positive order gives; p solves the "
                     "abs() form of the equation on its wrong side and is no order"
                     % (ratio, math.log(r32) / math.log(r21)))
    if s < 0:
        notes.append("oscillatory (s = -1)")
    out["note"] = "; ".join(notes)
    return out


def nstr(n):
    return ("%g" % n)


def forcing_times(runs):
    """The forcing relaxation times of the runs, in words (older runs did not record it)."""
    rec = sorted({r["options"]["forcing_time"] for r in runs.values()
                  if "forcing_time" in r["options"]})
    old = [k for k, r in runs.items() if "forcing_time" not in r["options"]]
    txt = ", ".join("%s s" % t for t in rec) + " (%d runs)" % (len(runs) - len(old))
    if old:
        dts = sorted({r["options"]["dt"] for k, r in runs.items() if k in old})
        txt += ("; not recorded by the %d older runs (dt = %s s), made with the plain form "
                "(forcing_time = 0), which at dt = 1 ms is the same forcing as tau0 = 1 ms"
                % (len(old), ", ".join(dts)))
    return txt


def discussion_names(runs, exp, paper, run, umax):
    """The names the discussion template (discussion.md.in) may use."""
    def name(c, n, dt=None):
        return "%s_N%s%s" % (c, nstr(n), "" if dt is None or dt == default_dt(c, n)
                             else "_dt%s" % nstr(dt))

    def default_dt(c, n):
        r = run(c, n)
        return float(r["options"]["dt"]) if r else None

    def S(c, n, key, dt=None):
        return float(runs[name(c, n, dt)]["summary"][key])

    def O(c, n, key, dt=None):
        return float(runs[name(c, n, dt)]["options"][key])

    def u(c, n, dt=None):
        return S(c, n, "u_max", dt)

    def eu(c, n, dt=None):
        return u(c, n, dt) / exp[c]["u_max_exp"] - 1.0

    def ei(c, n, dt=None):
        return u(c, n, dt) / exp[c]["u_inf"] - 1.0

    def paper_err(c):
        return abs(float(paper[c]["f1"])) / exp[c]["u_max_exp"] - 1.0

    dts = sorted({float(r["options"]["dt"]) for k, r in runs.items()
                  if r["options"]["case"] == "E4" and float(r["options"]["cells_per_diameter"])
                  == 6.0}, reverse=True)

    def halving(c, n):
        """Change of u_max / u_max,exp per halving of dt between successive steps of DTS."""
        out = []
        for a_, b_ in zip(dts[:-1], dts[1:]):
            out.append((eu(c, n, a_) - eu(c, n, b_)) / math.log2(a_ / b_))
        return out

    def gci_of(c):
        return gci(umax(c, 6), umax(c, 4.5), umax(c, 3), 6.0 / 4.5, 4.5 / 3.0)

    def vstop(c, n):
        r = runs[name(c, n)]
        return abs(float(r["series"]["v_z"][-1])) / float(r["summary"]["u_max"])

    dig = {c: max(abs(p[1]) for p in exp[c]["digitized_velocity_t_s_vz_mps"]) for c in CASES}
    worst = max(CASES, key=lambda c: abs(dig[c] / exp[c]["u_max_exp"] - 1))
    met = [c for c in CASES if abs(eu(c, 6)) <= 0.02]
    return dict(CASES=CASES, S=S, O=O, u=u, eu=eu, ei=ei, paper_err=paper_err, DTS=dts,
                halving=halving, GCI=gci_of, EXP=exp, vstop=vstop, DIG=dig, WORST=worst,
                met=met, missed=[c for c in CASES if c not in met],
                G1263=gci(umax("E4", 12), umax("E4", 6), umax("E4", 3), 2.0, 2.0))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--docs", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()

    exp = json.load(open(os.path.join(a.data, "ten_cate_2002.json")))["cases"]
    paper = read_table(os.path.join(a.data, "schnorr_filho_2022_table2.csv"))

    def read_runs(folder):
        out = {}
        for path in sorted(glob.glob(os.path.join(folder, "summary_*.txt"))):
            name = os.path.basename(path)[len("summary_"):-4]
            s = read_kv(path)
            opt = read_kv(os.path.join(folder, "options_%s.txt" % name))
            ser_path = os.path.join(folder, "series_%s.csv" % name)
            out[name] = {"summary": s, "options": opt,
                         "series": read_series(ser_path) if os.path.exists(ser_path) else None}
        return out

    runs = read_runs(a.docs)
    # the runs the product's forcing changed, as made with the plain form (plain_forcing/README.md)
    plain = read_runs(os.path.join(a.docs, "plain_forcing"))

    def run(case, n, suffix=""):
        return runs.get("%s_N%s%s" % (case, nstr(n), suffix))

    def umax(case, n, suffix=""):
        r = run(case, n, suffix)
        return float(r["summary"]["u_max"]) if r else float("nan")

    r21, r32 = 6.0 / 4.5, 4.5 / 3.0
    md = []
    rows_csv = []
    md.append("# Validation: one sphere settling in a closed box (ten Cate et al. 2002, E1-E4)")
    md.append("")
    md.append("Generated by `validation/ten_cate/summarize.py` (run by "
              "`validation/ten_cate/run_all.sh`); do not edit by hand. The paper's §3.1 "
              "(Schnorr Filho et al. 2022, Tables 1-2) repeated with ibdem's resolved coupling.")
    md.append("")
    md.append("## Set-up")
    md.append("")
    md.append("- Box 100 x 100 x 160 mm, no-slip walls on all six faces (fluid) and six DEM "
              "planes; sphere d = 15 mm, rho_s = 1120 kg/m3, released from rest at the centre "
              "of the cross-section with a 120 mm gap between its bottom and the floor "
              "(h/d = 8); fluid at rest; g = 9.81 m/s2. Fluid of each case: ten Cate Table 1 "
              "(rho_f, mu_f below). No lubrication model, no time shift of the start.")
    md.append("- Uniform MAC grid, h = d/N. For N = 3, 4.5, 6 and 12 the box is a whole number "
              "of cells (20x20x32, 30x30x48, 40x40x64, 80x80x128 = 12,800 ... 819,200 cells, "
              "the paper's counts for 3-6), so no rounding of the box and no change of "
              "blockage (sphere / box cross-section 0.0177). The paper's CFDEM meshes were the "
              "same uniform grids plus dynamic refinement at the sphere surface; here there is "
              "none.")
    md.append("- Coupling: direct forcing with the sphere's volume fractions, the force as the "
              "forcing reaction plus the rate of change of the internal fluid momentum "
              "(Kempe & Froehlich 2012), `coupling::ForceModel::forcing`; gravity and buoyancy "
              "in the DEM. Forcing relaxation time tau0 (`coupling.forcing_time`, the driver's "
              "`--forcing_time`; equal to the plain volume-fraction forcing at dt = tau0): %s."
              % forcing_times(runs))
    dts = sorted({(r["options"]["case"], r["options"]["cells_per_diameter"], r["options"]["dt"],
                   r["options"]["cfl_u_inf"], r["options"]["diffusion_number"],
                   r["options"]["dem_substeps"]) for n_, r in runs.items() if "_dt" not in n_})
    md.append("- Time step: fixed, dt = min(1e-3 s, 0.2 h/u_inf, 0.06 h^2/nu) (Courant number "
              "on u_inf at most 0.2; AB2 diffusion needs nu dt/h^2 < 1/12); DEM sub-steps of "
              "at most 1e-5 s (the paper's DEM step; the paper's CFD step was 1e-4 s). Per run:")
    md.append("")
    md.append("| case | N | dt (s) | u_inf dt/h | nu dt/h^2 | DEM sub-steps |")
    md.append("|---|---|---|---|---|---|")
    for c, n, dt, cf, dn, sub in dts:
        md.append("| %s | %s | %.3g | %.3f | %.4f | %s |" % (c, n, float(dt), float(cf),
                                                          float(dn), sub))
    md.append("")
    md.append("- Stop: gap below 0.1 d, or 1.5 x the time the experiment ends.")
    md.append("")

    # --- GCI table ---
    md.append("## Grid convergence of the maximum settling velocity (Roache's GCI)")
    md.append("")
    md.append("f = u_max = max |v_z| over the run (the paper's \"terminal velocity\" of Table 2 "
              "is this maximum: its f1 are -5.3, -1.4, -2.2, -2.9 % from the measured u_max). "
              "f1: 6 cells/d (h1, finest), f2: 4.5, f3: 3 (coarsest). The refinement ratios "
              "r21 = 6/4.5 = 1.333 and r32 = 4.5/3 = 1.5 differ, so p comes from the general "
              "procedure of Celik et al. (2008) (fixed point with q(p) = ln((r21^p - s)/"
              "(r32^p - s))), f* = (r21^p f1 - f2)/(r21^p - 1), GCI21 = 1.25 |f1 - f2|/|f1| / "
              "(r21^p - 1), GCI32 = 1.25 |f2 - f3|/|f2| / (r32^p - 1), R = GCI32 / (r21^p "
              "GCI21) (1 in the asymptotic range). Magnitudes in m/s (the paper prints them "
              "negative, downward).")
    md.append("")
    gci_notes = []
    md.append("| case | | f1 | f2 | f3 | p | f* | GCI21 | GCI32 | R | measured u_max | u_inf |")
    md.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for c in CASES:
        f1, f2, f3 = umax(c, 6), umax(c, 4.5), umax(c, 3)
        g = gci(f1, f2, f3, r21, r32) if not any(map(math.isnan, (f1, f2, f3))) else None
        um, ui = exp[c]["u_max_exp"], exp[c]["u_inf"]
        if g:
            mark = " (see note)" if g["note"] else ""
            md.append("| %s | ibdem | %.4f | %.4f | %.4f | %.2f%s | %.4f | %.2f%% | %.2f%% | %.3f |"
                      " %.4f | %.3f |" % (c, f1, f2, f3, g["p"], mark, g["f_star"],
                                          100 * g["GCI21"], 100 * g["GCI32"], g["R"], um, ui))
            if g["note"]:
                gci_notes.append("%s (ibdem, 6/4.5/3): %s" % (c, g["note"]))
            rows_csv.append({"case": c, "source": "ibdem", "f1": f1, "f2": f2, "f3": f3,
                             "p": g["p"], "f_star": g["f_star"], "GCI21": g["GCI21"],
                             "GCI32": g["GCI32"], "R": g["R"], "u_max_exp": um, "u_inf": ui})
        else:
            md.append("| %s | ibdem | %s | %s | %s | - | - | - | - | - | %.4f | %.3f |"
                      % (c, *("%.4f" % f if not math.isnan(f) else "n/a" for f in (f1, f2, f3)),
                         um, ui))
        pp = paper[c]
        md.append("| %s | paper (CFDEM) | %.4f | %.4f | %.4f | %s | %.4f | %s%% | %s%% | %s | | |"
                  % (c, abs(float(pp["f1"])), abs(float(pp["f2"])), abs(float(pp["f3"])),
                     pp["p"], abs(float(pp["f_star"])), pp["GCI21_percent"],
                     pp["GCI32_percent"], pp["R"]))
        gp = gci(abs(float(pp["f1"])), abs(float(pp["f2"])), abs(float(pp["f3"])), r21, r32)
        if not math.isnan(gp["p"]):
            md.append("| %s | paper's f, recomputed here | | | | %.2f | %.4f | %.2f%% | %.2f%% |"
                      " %.3f | | |" % (c, gp["p"], gp["f_star"], 100 * gp["GCI21"],
                                       100 * gp["GCI32"], gp["R"]))
        else:
            md.append("| %s | paper's f, recomputed here | | | | - | - | - | - | - | | |" % c)
            gci_notes.append("%s (paper's f): %s" % (c, gp["note"]))
        rows_csv.append({"case": c, "source": "paper_table2", "f1": abs(float(pp["f1"])),
                         "f2": abs(float(pp["f2"])), "f3": abs(float(pp["f3"])),
                         "p": float(pp["p"]), "f_star": abs(float(pp["f_star"])),
                         "GCI21": float(pp["GCI21_percent"]) / 100,
                         "GCI32": float(pp["GCI32_percent"]) / 100, "R": float(pp["R"]),
                         "u_max_exp": um, "u_inf": ui})
    f12, f6, f3_ = umax("E4", 12), umax("E4", 6), umax("E4", 3)
    if not any(map(math.isnan, (f12, f6, f3_))):
        g = gci(f12, f6, f3_, 2.0, 2.0)
        mark = " (see note)" if g["note"] else ""
        md.append("| E4 | ibdem, N = 12, 6, 3 (r21 = r32 = 2) | %.4f | %.4f | %.4f | %.2f%s | %.4f"
                  " | %.2f%% | %.2f%% | %.3f | %.4f | %.3f |"
                  % (f12, f6, f3_, g["p"], mark, g["f_star"], 100 * g["GCI21"],
                     100 * g["GCI32"], g["R"], exp["E4"]["u_max_exp"], exp["E4"]["u_inf"]))
        if g["note"]:
            gci_notes.append("E4 (ibdem, 12/6/3): %s" % g["note"])
        rows_csv.append({"case": "E4", "source": "ibdem_N12_6_3", "f1": f12, "f2": f6,
                         "f3": f3_, "p": g["p"], "f_star": g["f_star"], "GCI21": g["GCI21"],
                         "GCI32": g["GCI32"], "R": g["R"], "u_max_exp": exp["E4"]["u_max_exp"],
                         "u_inf": exp["E4"]["u_inf"]})
    md.append("")
    for note in gci_notes:
        md.append("- %s" % note)
    md.append("")
    md.append("The paper's rows recomputed from its own (4-digit) f1-f3 with the procedure above "
              "reproduce its p, f*, GCI and R for E2-E4 to the rounding of the f's, so the "
              "paper used this non-constant-ratio form. Note: when p solves the three-grid "
              "equation (monotone convergence, s = 1), R = GCI32/(r21^p GCI21) equals f1/f2 "
              "identically (substitute |eps32/eps21| = r21^p (r32^p - 1)/(r21^p - 1)), so "
              "R close to 1 only restates that f1 and f2 are close; it is not an independent "
              "test of the asymptotic range. The paper's E1 (f1 = f2 to 4 digits) has no "
              "defined p.")
    md.append("")

    # --- errors of u_max ---
    md.append("## Error of u_max against the experiment")
    md.append("")
    md.append("100 (u_max - u_max,exp)/u_max,exp with the measured u_max (ten Cate Table 2: "
              "0.0360, 0.0572, 0.0873, 0.1222 m/s), and against u_inf (ten Cate Table 1: "
              "0.038, 0.060, 0.091, 0.128 m/s). Goal: |error| <= 2 % of u_max at 6 cells/d. "
              "Paper (CFDEM, 6 cells/d + surface refinement): -5.3, -1.4, -2.2, -2.9 %.")
    md.append("")
    ns_all = [3.0, 4.5, 6.0, 12.0]
    hdr = "| case | " + " | ".join("N = %s vs u_max" % nstr(n) for n in ns_all) + \
          " | " + " | ".join("N = %s vs u_inf" % nstr(n) for n in ns_all) + \
          " | paper f1 vs u_max | goal (N = 6) |"
    md.append(hdr)
    md.append("|" + "---|" * (2 * len(ns_all) + 3))
    err_rows = []
    for c in CASES:
        um, ui = exp[c]["u_max_exp"], exp[c]["u_inf"]
        cells = [c]
        e_um, e_ui = [], []
        for n in ns_all:
            u = umax(c, n)
            e_um.append(100 * (u - um) / um if not math.isnan(u) else float("nan"))
            e_ui.append(100 * (u - ui) / ui if not math.isnan(u) else float("nan"))
        fmt = lambda e: ("%+.2f%%" % e) if not math.isnan(e) else "-"  # noqa: E731
        cells += [fmt(e) for e in e_um] + [fmt(e) for e in e_ui]
        pe = 100 * (abs(float(paper[c]["f1"])) - um) / um
        cells.append("%+.1f%%" % pe)
        e6 = e_um[2]
        cells.append("-" if math.isnan(e6) else ("met" if abs(e6) <= 2.0 else
                                                  "missed by %.2f points" % (abs(e6) - 2.0)))
        md.append("| " + " | ".join(cells) + " |")
        for n, eu, ei in zip(ns_all, e_um, e_ui):
            if not math.isnan(eu):
                err_rows.append((c, n, umax(c, n), um, ui, eu, ei))
    md.append("")

    # --- times to the floor ---
    md.append("## Times to reach h/d = 1 and 0.5 (s)")
    md.append("")
    md.append("Simulated (t = 0 at release) against the digitised experimental curves "
              "(whose time origin is uncertain by a few 0.01 s: waLBerla shifts the start gap "
              "by 0.25 d to match them; no shift here).")
    md.append("")
    md.append("| case | exp t(h/d=1) | " + " | ".join("N = %s" % nstr(n) for n in ns_all)
              + " | exp t(h/d=0.5) | " + " | ".join("N = %s" % nstr(n) for n in ns_all) + " |")
    md.append("|" + "---|" * (2 * len(ns_all) + 3))
    for c in CASES:
        cells = [c, "%.3f" % exp[c]["t_gap_1d_digitized"]]
        for key in ("t_gap_1d",):
            for n in ns_all:
                r = run(c, n)
                cells.append("%.3f" % float(r["summary"][key]) if r else "-")
        cells.append("%.3f" % exp[c]["t_gap_0p5d_digitized"])
        for n in ns_all:
            r = run(c, n)
            cells.append("%.3f" % float(r["summary"]["t_gap_0p5d"]) if r else "-")
        md.append("| " + " | ".join(cells) + " |")
    md.append("")

    # --- mean settling speed from the gap curves ---
    md.append("Mean settling speed while 2 < h/d < 6 (m/s), from a straight-line fit of the "
              "gap against time, experiment (digitised gap curve) and simulation; and the "
              "maximum |v_z| of the digitised velocity curve. Compare the simulation with the "
              "gap-curve column (same window). The experiment's own columns differ by 5-8 %: "
              "for E3-E4 the window includes part of the acceleration, but E1-E2 are steady "
              "there, so the digitised gap and velocity curves are not consistent to better "
              "than ~5 % (and the E2 velocity curve's peak, 0.0597 m/s, is 4 % above ten "
              "Cate's tabulated u_max, 0.0572).")
    md.append("")
    md.append("| case | exp, gap curve | exp, velocity curve max | "
              + " | ".join("N = %s" % nstr(n) for n in ns_all) + " |")
    md.append("|" + "---|" * (len(ns_all) + 3))

    def mean_speed(t, hd):
        t, hd = np.asarray(t), np.asarray(hd)
        m = (hd > 2.0) & (hd < 6.0)
        if m.sum() < 3:
            return float("nan")
        return -np.polyfit(t[m], hd[m], 1)[0] * 0.015

    for c in CASES:
        e = np.array(exp[c]["digitized_gap_t_s_h_over_d"])
        cells = [c, "%.4f" % mean_speed(e[:, 0], e[:, 1]), "%.4f" % exp[c]["u_max_digitized"]]
        for n in ns_all:
            r = run(c, n)
            if r and r["series"] is not None:
                cells.append("%.4f" % mean_speed(r["series"]["t"], r["series"]["h_over_d"]))
            else:
                cells.append("-")
        md.append("| " + " | ".join(cells) + " |")
    md.append("")

    # --- time-step sensitivity ---
    dt_runs = [(k, r) for k, r in runs.items() if "_dt" in k]
    if dt_runs:
        md.append("## Time-step sensitivity")
        md.append("")
        md.append("| run | dt (s) | u_max (m/s) | same case and N at the default dt | change |"
                  " vs measured u_max |")
        md.append("|---|---|---|---|---|---|")
        for k, r in sorted(dt_runs):
            c = r["options"]["case"]
            n = float(r["options"]["cells_per_diameter"])
            u = float(r["summary"]["u_max"])
            base = run(c, n)
            if base:
                ub = float(base["summary"]["u_max"])
                um = exp[c]["u_max_exp"]
                md.append("| %s | %.3g | %.5f | %.5f (dt %.3g) | %+.2f%% | %+.2f%% |"
                          % (k, float(r["options"]["dt"]), u, ub,
                             float(base["options"]["dt"]), 100 * (u - ub) / ub,
                             100 * (u - um) / um))
        md.append("")
        md.append("Every run of a case that has time-step runs, by the Courant number on u_inf "
                  "(u_inf dt/h, the distance the sphere moves per step in cells):")
        md.append("")
        md.append("| case | N | dt (s) | u_inf dt/h | u_max (m/s) | vs measured u_max |")
        md.append("|---|---|---|---|---|---|")
        dt_cases = sorted({r["options"]["case"] for _, r in dt_runs})
        for c in dt_cases:
            rr = [r for r in runs.values() if r["options"]["case"] == c]
            rr.sort(key=lambda r: (float(r["options"]["cells_per_diameter"]),
                                   float(r["options"]["dt"])))
            for r in rr:
                u = float(r["summary"]["u_max"])
                um = exp[c]["u_max_exp"]
                md.append("| %s | %s | %.3g | %.4f | %.5f | %+.2f%% |"
                          % (c, r["options"]["cells_per_diameter"], float(r["options"]["dt"]),
                             float(r["options"]["cfl_u_inf"]), u, 100 * (u - um) / um))
        md.append("")

    # --- discussion: a hand-written template whose numbers come from the runs and the data
    # (validation/ten_cate/discussion.md.in; scripts/docs_gen.py) ---
    disc = os.path.join(os.path.dirname(os.path.abspath(__file__)), "discussion.md.in")
    if os.path.exists(disc):
        names = discussion_names(runs, exp, paper, run, umax)

        def plain_u(c, n, dt):
            """u_max of the plain-form run of case c, N = n, step dt (plain_forcing/)."""
            return float(plain["%s_N%s_dt%s" % (c, nstr(n), nstr(dt))]["summary"]["u_max"])

        names["PU"] = plain_u
        md.append(dg.render(disc, names).rstrip("\n"))
        md.append("")

    # --- wall times ---
    md.append("## Runs: wall time and cost")
    md.append("")
    cpu = cpu_model("unknown CPU")
    # the machine of the runs: DOCS/provenance.txt (run_all.sh writes it on the machine of the
    # runs; recovered for the runs of 2026-12-13), the runs' provenance.json where copied
    prov = dg.read_kv(os.path.join(a.docs, "provenance.txt"))
    pjs = sorted(glob.glob(os.path.join(a.docs, "provenance_*.json")))
    if pjs:  # the drivers' own records (copied by run_all.sh) name the program version
        vs = set()
        for pj in pjs:
            with open(pj) as f:
                vs.add(str(json.load(f).get("version", dg.NOT_RECORDED)))
        prov["version"] = "; ".join(sorted(vs)) + " (%d of %d runs' provenance.json)" % (
            len(pjs), len(runs))
    del cpu
    md.append("Machine: %s (shared with other jobs: the wall times are upper bounds), one OpenMP "
              "thread per run (each run's threads in its summary). %s Regenerate this page from "
              "the stored runs: `scripts/regenerate_docs.sh` (`validation/ten_cate/summarize.py "
              "--docs docs/validation/ten_cate --data validation/ten_cate/data --out "
              "docs/validation`)." % (prov.get("machine", dg.NOT_RECORDED),
                                      dg.provenance_line(prov)))
    md.append("")
    md.append("| run | cells | steps | t_final (s) | stop | final h/d | u_max (m/s) | "
              "MG-PCG it/step | wall (s) | fluid (s) | coupling (s) | Mcell-updates/s | "
              "date |")
    md.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for k, r in sorted(runs.items(), key=lambda kv: (kv[1]["options"]["case"],
                                                     float(kv[1]["options"]["cells_per_diameter"]),
                                                     kv[0])):
        s = r["summary"]
        md.append("| %s | %s | %s | %.3f | %s | %.3f | %.5f | %.1f | %.0f | %.0f | %.1f | %.2f | "
                  "%s |" % (k, s["cells"], s["steps"], float(s["t_final"]), s["stop_reason"],
                            float(s["h_over_d_final"]), float(s["u_max"]),
                            float(s["poisson_iterations_mean"]), float(s["wall_s_total"]),
                            float(s["wall_s_fluid"]),
                            float(s["wall_s_fractions"]) + float(s["wall_s_forcing"]) +
                            float(s["wall_s_dem"]), float(s["cell_updates_per_s"]) / 1e6,
                            s["date"]))
    md.append("")
    md.append("Figures: `ten_cate_velocity.png` (v_z(t)) and `ten_cate_height.png` (h/d(t)), "
              "simulated at every resolution against the digitised experiment; "
              "`ten_cate_dt.png` (u_max against the time step). Data: "
              "`ten_cate.csv` (the GCI table), `ten_cate/` (summaries, options, series thinned "
              "to ~600 rows).")
    md.append("")

    # --- csv ---
    with open(os.path.join(a.out, "ten_cate.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["table", "case", "source_or_N", "f1_or_u_max", "f2", "f3", "p", "f_star",
                    "GCI21", "GCI32", "R", "u_max_exp", "u_inf", "err_vs_u_max_percent",
                    "err_vs_u_inf_percent"])
        for r in rows_csv:
            w.writerow(["gci", r["case"], r["source"], "%.6f" % r["f1"], "%.6f" % r["f2"],
                        "%.6f" % r["f3"], "%.4f" % r["p"], "%.6f" % r["f_star"],
                        "%.6f" % r["GCI21"], "%.6f" % r["GCI32"], "%.4f" % r["R"],
                        r["u_max_exp"], r["u_inf"], "", ""])
        for c, n, u, um, ui, eu, ei in err_rows:
            w.writerow(["u_max", c, nstr(n), "%.6f" % u, "", "", "", "", "", "", "", um, ui,
                        "%.3f" % eu, "%.3f" % ei])

    # --- figures ---
    styles = {3.0: ":", 4.5: "--", 6.0: "-", 12.0: "-."}
    ncolors = {3.0: "tab:blue", 4.5: "tab:orange", 6.0: "tab:red", 12.0: "tab:purple"}
    for kind, col, ekey, ylabel, fname in (
            ("velocity", "v_z", "digitized_velocity_t_s_vz_mps", "v_z (m/s)",
             "ten_cate_velocity.png"),
            ("height", "h_over_d", "digitized_gap_t_s_h_over_d", "h/d (gap / diameter)",
             "ten_cate_height.png")):
        fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
        for c, ax in zip(CASES, axes.flat):
            e = np.array(exp[c][ekey])
            ax.plot(e[:, 0], e[:, 1], "o", color="k", ms=4, mfc="none",
                    label="experiment (digitised)")
            for n in ns_all:
                r = run(c, n)
                if not r or r["series"] is None:
                    continue
                s = r["series"]
                ax.plot(s["t"], s[col], styles[n], color=ncolors[n], lw=1.3,
                        label="ibdem, %s cells/d" % nstr(n))
            if kind == "velocity":
                ax.axhline(-exp[c]["u_max_exp"], color="0.5", lw=0.8, ls="--",
                           label="measured u_max")
            ax.set_xlabel("t (s)")
            ax.set_ylabel(ylabel)
            ax.grid(alpha=0.3)
            ax.set_title("%s (Re = %s)" % (c, exp[c]["Re_paper"]))
            ax.legend(fontsize=7, loc="best")
        fig.suptitle("ten Cate et al. (2002) E1-E4: %s" % ("settling velocity" if kind ==
                                                            "velocity" else
                                                            "gap over diameter"))
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, fname), dpi=130, metadata={"Software": None})
        plt.close(fig)

    # u_max against the step, per resolution (the time-step runs and the default runs)
    pts = {}
    for k, r in runs.items():
        c, n = r["options"]["case"], float(r["options"]["cells_per_diameter"])
        pts.setdefault((c, n), []).append((float(r["options"]["dt"]),
                                           float(r["summary"]["u_max"])))
    scan = {key: sorted(v) for key, v in pts.items() if len(v) > 1}
    if scan:
        fig, ax = plt.subplots(figsize=(6.5, 4.5))
        for (c, n), v in sorted(scan.items()):
            v = np.array(v)
            um = exp[c]["u_max_exp"]
            ax.semilogx(v[:, 0], 100 * (v[:, 1] - um) / um, "o-", color=ncolors.get(n, "k"),
                        label="%s, %s cells/d" % (c, nstr(n)))
        ax.axhspan(-2, 2, color="0.85", label="goal: within 2 % of measured u_max")
        ax.set_xlabel("fluid time step dt (s)")
        ax.set_ylabel("u_max error vs measured u_max (%)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
        ax.set_title("u_max against the time step (forcing_time = 1 ms)")
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "ten_cate_dt.png"), dpi=130, metadata={"Software": None})
        plt.close(fig)

    with open(os.path.join(a.out, "ten_cate.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("wrote %s" % os.path.join(a.out, "ten_cate.md"))


if __name__ == "__main__":
    main()
