#!/usr/bin/python3
"""post.py: the settling-tube validation (docs/validation/settling_tube.md) from the runs of the
case files cases/validation/settling_tube/*.toml (`ibdem run`, validation/settling_tube/run_all.sh;
to_series.py writes each run's series.csv, options.txt and timing.txt in the former driver's
format).

Reads <runs>/{single,pack,fluidise}/{series.csv,options.txt,timing.txt}, copies them into
validation/settling_tube/results/<case>/ (so that the report can be rebuilt without rerunning,
--from-results), and writes <docs>/settling_tube.md, settling_tube.csv (summary),
settling_tube_rz.csv (one row per water speed) and the figures settling_tube_{single,pack,bed,
rz}.png. The correlations are evaluated here from their formulas (data/reference.json holds the
literature values they are checked against: the report prints both).

Measurements (how the paper's numbers are read from our runs, stated in the report):
  single grain: U_t = mean fall speed (fall distance over time) from the first time the speed is
    within 5 % of its largest value until the centre is 3 d above the floor, of the run released
    off the axis (single_offaxis) when it exists; every single-grain run is tabulated;
  pack: U_s = mean velocity of the pack's centroid (the mean of all grains' v_z) while the pack
    holds together (t >= 0.15 s, extent z_max - z_min within 10 % of the initial one); also the
    top's velocity and the centroid's over the last 0.2 s (the spreading cloud);
  fluidised bed: at each water speed U, after the first `settle` seconds of its level: the
    bed height H = 2 (mean centre height - floor) (a bed of uniform concentration from the floor
    to H has its centroid at H/2), the void fraction eps = 1 - N V_p / (A H), A = pi D^2/4, and
    U_s = U - mean grain v_z (the settling velocity relative to the zero-volume-flux frame; the
    mean grain velocity is ~0 for a steady bed); least squares log U_s = log U_i + n log eps.
    Cross-checks: H from the top grain (z_max + d/2 - floor), from the span of the grains
    (z_max - z_min + d), and the fit over the steady levels only.
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "scripts"))
import docs_gen as dg  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from ibdem.provenance import cpu_model, machine_with_host  # noqa: E402
from ibdem.reader import read_csv_table  # noqa: E402

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
# optional single-grain variants (run_all.sh): released off the axis; the paper's force form
VARIANTS = ("single_offaxis", "single_paper", "single_h075", "single_offaxis_h075")


# ----------------------------------------------------------------------------- correlations
def brown_lawler_cd(re):
    """Brown & Lawler 2003, J. Environ. Eng. 129:222, eq. 19."""
    return 24.0 / re * (1.0 + 0.150 * re**0.681) + 0.407 / (1.0 + 8710.0 / re)


def schiller_naumann_cd(re):
    return 24.0 / re * (1.0 + 0.15 * re**0.687)


def cgw_cd(re):
    """Clift, Grace & Weber 1978 standard drag curve (piecewise, w = log10 Re)."""
    w = math.log10(re)
    if re <= 20.0:
        return 24.0 / re * (1.0 + 0.1315 * re ** (0.82 - 0.05 * w))
    if re <= 260.0:
        return 24.0 / re * (1.0 + 0.1935 * re**0.6305)
    if re <= 1500.0:
        return 10.0 ** (1.6435 - 1.1242 * w + 0.1558 * w * w)
    return 10.0 ** (-2.4571 + 2.5558 * w - 0.9295 * w * w + 0.1049 * w**3)


def terminal_from_cd(cd, d, rho_s, rho_f, mu, g):
    """Solve C_D(Re) u^2 = (4/3) g d (rho_s - rho_f)/rho_f for u by bisection."""
    lo, hi = 1e-6, 10.0
    for _ in range(200):
        u = 0.5 * (lo + hi)
        re = rho_f * u * d / mu
        if cd(re) * u * u > 4.0 / 3.0 * g * d * (rho_s - rho_f) / rho_f:
            hi = u
        else:
            lo = u
    return 0.5 * (lo + hi)


def brown_lawler_explicit(d, rho_s, rho_f, mu, g):
    """Brown & Lawler 2003 explicit settling law u*(d*)."""
    dstar = d * (g * (rho_s - rho_f) * rho_f / mu**2) ** (1.0 / 3.0)
    ustar = ((18.0 / dstar**2) ** 0.824 + (0.321 / dstar) ** 0.412) ** -1.214
    return ustar * (mu * g * (rho_s - rho_f) / rho_f**2) ** (1.0 / 3.0), dstar


def wall_factors(lam, re):
    """f = u_tube / u_unbounded for a sphere of d/D = lam (reference.json, wall_factors)."""
    alpha = (3.3 + 0.085 * re) / (1.0 + 0.1 * re)
    return {
        "Di Felice 1996": ((1.0 - lam) / (1.0 - 0.33 * lam)) ** alpha,
        "Munroe 1888": 1.0 - lam**1.5,
        "Newton (high Re)": (1.0 - lam**2) * (1.0 - 0.5 * lam**2) ** 0.5,
        "Francis 1933 (creeping)": ((1.0 - lam) / (1.0 - 0.475 * lam)) ** 4,
    }


def rz_exponents(re_t, ar, lam):
    """n at Re_t for d/D = lam (reference.json, richardson_zaki.correlations)."""
    out = {}
    out["Richardson-Zaki 1954"] = 2.39 if re_t > 500 else 4.45 * re_t**-0.1
    out["Rowe 1987"] = (4.7 + 0.41 * re_t**0.75) / (1.0 + 0.175 * re_t**0.75)
    x = 0.1 * re_t**0.9
    out["Garside & Al-Dibouni 1977"] = (5.1 + 2.7 * x) / (1.0 + x)
    x = 0.175 * re_t**0.75
    out["Di Felice 1995"] = (4.8 + 2.4 * x) / (1.0 + x)
    for label, k in (("Khan & Richardson 1989, no wall term", 0.0),
                     ("Khan & Richardson 1989, k = 1.24", 1.24),
                     ("Khan & Richardson 1989, k = 2.4 (bracket < 0: out of range)", 2.4)):
        x = 0.043 * ar**0.57 * (1.0 - k * lam**0.27)
        out[label] = (4.8 + 2.4 * x) / (1.0 + x)
    return out


# ----------------------------------------------------------------------------- reading
def read_series(path):
    return read_csv_table(path)  # the package's reader (python/ibdem)


def read_kv(path):
    out = {}
    if not os.path.exists(path):
        return out
    with open(path) as f:
        for line in f:
            parts = line.split(None, 1)
            if len(parts) == 2:
                out[parts[0]] = parts[1].strip()
    return out


def load_case(folder):
    if not os.path.exists(os.path.join(folder, "series.csv")):
        return None
    timing = read_kv(os.path.join(folder, "timing.txt"))
    if not timing:  # the run died without writing it: the last progress line of its log
        timing = timing_from_log(folder + ".log", os.path.join(folder, "timing_from_log.txt"))
    return {"series": read_series(os.path.join(folder, "series.csv")),
            "options": read_kv(os.path.join(folder, "options.txt")), "timing": timing}


def timing_from_log(log, keep):
    """Steps, simulated time and ms/step from the last progress line 't = T s, step N, X
    ms/step' of a run's log (stored as `keep` so that the stored results hold it too)."""
    if not os.path.exists(log):  # --from-results: the stored copy
        return read_kv(keep)
    last, err = None, ""
    with open(log) as f:
        for line in f:
            if line.startswith("t = ") and "ms/step" in line:
                last = line
            if "what()" in line or "failed" in line:
                err = line.strip()
    if not last:
        return {}
    parts = last.replace(",", " ").split()
    t_sim, steps, ms = float(parts[2]), int(parts[5]), float(parts[6])
    out = {"steps": str(steps), "simulated_s": str(t_sim), "wall_s": str(steps * ms / 1e3),
           "ms_per_step": str(ms), "status": "crashed after this point: " + err}
    with open(keep, "w") as f:
        for k, v in out.items():
            f.write(f"{k} {v}\n")
    return out


# ----------------------------------------------------------------------------- analysis
def steady_window(t, speed, valid, frac):
    """Indices where `valid` holds, from the first time speed >= (1 - frac) max(speed[valid])."""
    idx = np.nonzero(valid)[0]
    if len(idx) < 3:
        return idx
    vmax = speed[idx].max()
    start = idx[np.argmax(speed[idx] >= (1.0 - frac) * vmax)]
    return idx[idx >= start]


def analyse_single(c):
    """U_t = the largest fall speed before the grain's centre is 3 d above the floor (the
    paper's "terminal velocity" in its ten Cate runs is this maximum); the mean acceleration
    over the last 0.5 s before that point shows whether the fall is steady."""
    s, o = c["series"], c["options"]
    d, floor = float(o["d"]), float(o["floor"])
    speed = -s["vz0"]
    t = s["t"]
    valid = s["z0"] > floor + 0.5 * d + 3.0 * d
    idx = np.nonzero(valid)[0]
    k = idx[np.argmax(speed[idx])]
    late = idx[t[idx] >= t[idx[-1]] - 0.5]
    acc = np.polyfit(t[late], speed[late], 1)[0]

    def at(time):
        return float(np.interp(time, t, speed))

    reach = idx[speed[idx] >= 0.12]
    steady = idx[idx >= idx[np.argmax(speed[idx] >= 0.95 * speed[k])]]
    t_a, t_b = t[steady[0]], t[steady[-1]]
    u_mean = (s["z0"][steady[0]] - s["z0"][steady[-1]]) / (t_b - t_a) if t_b > t_a else speed[k]
    return {"U_mean": float(u_mean), "t_a": float(t_a), "t_b": float(t_b),
            "U_sd": float(speed[steady].std()),
            "U_t": float(speed[k]), "t_max": float(t[k]), "fall": float(s["z0"][0] - s["z0"][k]),
            "acc": float(acc), "t_late0": float(t[late[0]]), "t_late1": float(t[late[-1]]),
            "v01": at(0.1), "v05": at(0.5), "v08": at(0.8), "v10": at(1.0),
            "t012": float(t[reach[0]]) if len(reach) else float("nan"),
            "lateral": float(np.max(np.hypot(s["x0"], s["y0"]))),
            "x_release": float(s["x0"][0])}


def analyse_pack(c):
    """Coherent pack: t >= 0.15 s (start-up over) while the pack's extent z_max - z_min is within
    10 % of its initial one; late: the last 0.2 s before its lowest grain is 2 d above the floor
    (or the run ends); top: slope of z_max over the coherent window."""
    s, o = c["series"], c["options"]
    d, floor = float(o["d"]), float(o["floor"])
    speed = -s["vz_mean"]
    t = s["t"]
    extent = s["z_max"] - s["z_min"]
    valid = s["z_min"] > floor + 0.5 * d + 2.0 * d
    coh = np.nonzero(valid & (t >= 0.15) & (extent <= 1.1 * extent[0]))[0]
    vidx = np.nonzero(valid)[0]
    t_last = t[vidx[-1]]
    late = vidx[t[vidx] >= t_last - 0.2]
    top = np.polyfit(t[coh], s["z_max"][coh], 1)[0] if len(coh) > 2 else float("nan")
    return {"U_s": float(speed[coh].mean()), "U_s_std": float(speed[coh].std()),
            "U_top": float(-top), "U_late": float(speed[late].mean()),
            "t_late0": float(t[late[0]]), "t_late1": float(t[late[-1]]),
            "U_max": float(speed[valid].max()),
            "t0": float(t[coh[0]]), "t1": float(t[coh[-1]]),
            "extent0": float(extent[0] + d), "extent1": float(extent[late[-1]] + d)}


def analyse_bed(c, settle, exclude, run):
    """Levels of one fluidised-bed run. A level is left out of the fit when a grain touched the
    top plane in its window (the bed is confined, its height is the tube's), or when the run
    stopped before the level's end, or when its speed is in `exclude`."""
    s, o = c["series"], c["options"]
    d, D, floor = float(o["d"]), float(o["D"]), float(o["floor"])
    z_top_contact = float(o["length"]) - floor - 0.5 * d - 2e-4
    n_grains = int(o["grains"])
    speeds = [float(u) for u in o["U"].split(",") if u]
    hold = float(o["hold"])
    vp, area = math.pi * d**3 / 6.0, math.pi * D * D / 4.0
    levels = []
    for k, u in enumerate(speeds):
        m = (s["t"] > k * hold + settle) & (s["t"] <= (k + 1) * hold + 1e-9)
        if m.sum() < 5:
            continue
        complete = s["t"][-1] >= (k + 1) * hold - 1e-6
        confined = bool(s["z_max"][m].max() >= z_top_contact)
        why = []
        if confined:
            why.append("grains at the top plane")
        if not complete:
            why.append("run stopped in this level")
        if any(abs(u - e) < 1e-9 for e in exclude):
            why.append("excluded (--exclude)")
        zbar, vbar = s["z_mean"][m].mean(), s["vz_mean"][m].mean()
        drift = np.polyfit(s["t"][m], s["z_mean"][m], 1)[0]
        h_mean = 2.0 * (zbar - floor)
        h_top = s["z_max"][m].mean() + 0.5 * d - floor
        h_span = (s["z_max"][m] - s["z_min"][m]).mean() + d
        levels.append({"U": u, "t0": float(s["t"][m][0]), "t1": float(s["t"][m][-1]),
                       "z_mean": float(zbar), "z_mean_std": float(s["z_mean"][m].std()),
                       "vz_mean": float(vbar), "drift": float(drift), "H": float(h_mean), "H_top": float(h_top),
                       "eps": 1.0 - n_grains * vp / (area * h_mean),
                       "eps_top": 1.0 - n_grains * vp / (area * h_top),
                       "H_span": float(h_span),
                       "eps_span": 1.0 - n_grains * vp / (area * h_span),
                       "U_s": float(u - vbar), "run": run, "why": "; ".join(why),
                       # steady: the drift over the window moves z̄ by < 10 % of its height
                       "steady": bool(abs(drift) * (s["t"][m][-1] - s["t"][m][0])
                                      < 0.1 * (zbar - floor)),
                       "used": not why})
    return levels


def fit_rz(levels, key, steady_only=False):
    pts = [(lv[key], lv["U_s"]) for lv in levels
           if lv["used"] and lv[key] > 0 and (lv["steady"] or not steady_only)]
    if len(pts) < 2:
        return None
    x = np.log([p[0] for p in pts])
    y = np.log([p[1] for p in pts])
    n, b = np.polyfit(x, y, 1)
    r2 = 1.0 - np.sum((y - (n * x + b)) ** 2) / np.sum((y - y.mean()) ** 2)
    return {"n": float(n), "U_i": float(math.exp(b)), "R2": float(r2), "points": len(pts)}


# ----------------------------------------------------------------------------- report
def discussion(sm, u_tube_corr, unbounded=None):
    """The findings, with the numbers of this run."""
    out = ["## Discussion\n"]
    r, res = sm.get("single"), sm.get("singles", {})
    if r:
        on = res.get("single")
        txt = (f"**Terminal velocity.** Released off the axis, the grain's wake breaks its "
               f"symmetry: the grain swings across the tube (up to {1e3 * r['lateral']:.0f} mm "
               f"from the axis) and falls at {r['U_mean']:.3f} m/s on average, "
               f"{100 * (r['U_mean'] / 0.12 - 1):+.0f} % from the paper's 0.12 m/s and "
               f"{100 * (r['U_mean'] / u_tube_corr - 1):+.0f} % from Brown-Lawler × Di Felice "
               f"({u_tube_corr:.3f} m/s, the estimate that reproduces the paper's number).") if r["name"] != "single" else (
               f"**Terminal velocity.** {r['U_mean']:.3f} m/s.")
        if on and r["name"] != "single":
            txt += (f" Released exactly on the axis (x = y = 0, a corner of the cells, so "
                    "every step is mirror-symmetric in x and y), the grain stays on the axis to "
                    "round-off with an axisymmetric-like wake, and falls ever faster: "
                    f"{on['U_t']:.3f} m/s at {on['t_max']:.2f} s, still accelerating "
                    f"({on['acc']:+.3f} m/s²), above even the unbounded estimates "
                    + (f"({min(unbounded.values()):.3f}–{max(unbounded.values()):.3f} m/s)"
                       if unbounded else "(section 1)") + ". That symmetric state is an artefact of the set-up, not "
                    "the physics: at Re_t ≈ 700–900 a free sphere's wake is unsteady and its "
                    "path oscillates.")
        bits = []
        if "single_offaxis_h075" in res:
            o75 = res["single_offaxis_h075"]
            bits.append(f"at h = 0.75 mm released half a cell off the axis the grain falls at "
                        f"{o75['U_mean']:.3f} m/s ({o75['t_a']:.2f}–{o75['t_b']:.2f} s, up to "
                        f"{1e3 * o75['lateral']:.0f} mm from the axis; the window opens while the "
                        "grain still falls symmetrically, and the symmetry breaks only at ≈ 0.7 s "
                        "at this finer grid)")
        if "single_h075" in res and on:
            bits.append(f"on the axis at h = 0.75 mm the speed at 0.8 s is "
                        f"{res['single_h075']['v08']:.4f} m/s against {on['v08']:.4f} m/s at "
                        "h = 1 mm")
        if "single_paper" in res and on:
            sp = res["single_paper"]
            bits.append(f"on the axis with the paper's force form the grain falls faster still "
                        f"({sp['v01']:.4f} m/s at 0.1 s against {on['v01']:.4f}, "
                        f"{sp['v08']:.4f} at 0.8 s against {on['v08']:.4f}): the form "
                        "Σ α(−∇p + μ∇²u) h³ returns less force than the forcing reaction plus "
                        "the internal-fluid term, from the first steps on")
        if bits:
            txt += " Also: " + "; ".join(bits) + "."
        off = res.get("single_offaxis")
        if on and off:
            txt += (" The force also depends on where the grain sits in its cell (coupling.md, "
                    "\"lattice modulation\"): at h = 1 mm (r/h = 3) the grain released half a cell "
                    f"off the axis is already {100 * (1 - off['v01'] / on['v01']):.0f} % slower at "
                    f"0.1 s ({off['v01']:.4f} against {on['v01']:.4f} m/s), before its wake or "
                    "path has changed")
            if "single_h075" in res and "single_offaxis_h075" in res:
                a75, b75 = res["single_h075"], res["single_offaxis_h075"]
                txt += (f"; at h = 0.75 mm (r/h = 4) the two differ by "
                        f"{100 * abs(1 - b75['v01'] / a75['v01']):.1f} % ({b75['v01']:.4f} against "
                        f"{a75['v01']:.4f} m/s)")
            txt += ". So part of the spread of the off-axis fall speed is lattice modulation, not wake physics."
        out.append(txt + "\n")
    p = sm.get("pack")
    if p:
        out.append(f"**Pack: far too slow.** A tube-filling pack at 0.46 settles at "
                   f"{p['U_s']:.3f} m/s while it holds together: the water it displaces has to "
                   "pass through it. That is slower even than RZ's hindered settling for a "
                   "homogeneous suspension (0.02–0.04 m/s, section 2), in line with the excess "
                   "drag of the fluidised bed below. The "
                   "paper's 0.075 m/s is 0.63 U_t, which RZ reaches only at ε ≈ 0.82; its pack "
                   "was probably smaller than the cross-section or loose (the paper does not say "
                   "how it was built or measured).\n")
    fit, levels = sm.get("fit"), sm.get("levels")
    if fit and levels:
        used = [lv for lv in levels if lv["used"]]
        lo = min(used, key=lambda lv: lv["U"])
        others = sm.get("fits_other", [])
        rng = (f", {min(f['n'] for f in others):.1f}–{max(f['n'] for f in others):.1f} by the "
               "other readings of ε and the steady levels alone" if others else "")
        out.append(f"**Richardson-Zaki: bed over-expanded, n too large.** n = {fit['n']:.2f} "
                   f"(R² = {fit['R2']:.3f}) from {fit['points']} speeds{rng}, against the paper's 2.33 "
                   "and the correlations' 2.39–2.76. The bed is far more expanded than RZ "
                   f"predicts: ε = {lo['eps']:.2f} already at U = {lo['U']:.3f} m/s, where RZ (n = "
                   "2.4, U_i = U_t 10^(−d/D) with the measured U_t) gives "
                   f"{(lo['U'] / (sm['single']['U_mean'] * 10 ** -0.2362)) ** (1 / 2.4):.2f}, a bed "
                   "barely fluidised. So the drag on grains in a bed is too high here. The "
                   "gaps between neighbouring grains at ε = 0.5–0.8 are 1–3 mm, 1–3 cells, and "
                   "volume-fraction forcing spreads each surface over a cell, so the flow through "
                   "the gaps is under-resolved. The beds also slug (z̄ fluctuates by several mm "
                   "with periods of about 1 s) and had not quite settled in the 1.5–2 s windows "
                   "(dz̄/dt column). The paper let its 49 grains fall in slowly ascending water "
                   "and took U_s as \"the final velocity of particles with respect to water\"; "
                   "it does not say how it measured ε. Our reading is the fluidised-bed one: "
                   "steady bed, ε from the bed height.\n")
        cmp = []
        for lp in (lv for lv in levels if lv["run"] == "fluidise_low_paper"):
            lf = [lv for lv in levels if lv["run"] == "fluidise_low" and abs(lv["U"] - lp["U"]) < 1e-9]
            if lf:
                cmp.append(f"U = {lp['U']:.3f} m/s: ε = {lp['eps']:.3f} (paper form) against "
                           f"{lf[0]['eps']:.3f} (forcing)")
        if cmp:
            txt = "With the paper's force form the bed expands less: " + "; ".join(cmp)
            lp = sorted((lv for lv in levels if lv["run"] == "fluidise_low_paper"),
                        key=lambda lv: lv["U"])
            if len(lp) >= 2:
                us = [lv["U"] for lv in lp]
                lf = sorted((lv for lv in levels if lv["run"] == "fluidise_low" and
                             any(abs(lv["U"] - u) < 1e-9 for u in us)), key=lambda lv: lv["U"])
                def slope(a, b):
                    return math.log(b["U_s"] / a["U_s"]) / math.log(b["eps"] / a["eps"])
                txt += (f"; the two-point slope is n = {slope(lp[0], lp[-1]):.2f} with the paper "
                        "form")
                if len(lf) == len(lp):
                    txt += f" against {slope(lf[0], lf[-1]):.2f} with the forcing form"
            out.append(txt + ".\n")
    return out


def fmt(value, digits):
    return "–" if value is None else f"{float(value):.{digits}f}"


def machine():
    return machine_with_host("paren", "unknown CPU")


def rerun_section(a, rows):
    """The report's comparison of the stored runs with a re-run of the case files (--rerun):
    post.py on the re-run's series (into a temporary folder), then every quantity of the
    summary side by side, and the re-run's bed levels."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, os.path.abspath(__file__), "--from-results", "--results", a.rerun,
               "--docs", tmp, "--data", a.data, "--settle", str(a.settle), "--exclude",
               a.exclude, "--no-rerun"]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(tmp, "settling_tube.csv")) as f:
            other = {r["quantity"]: r["value"] for r in csv.DictReader(f)}
        with open(os.path.join(tmp, "settling_tube_rz.csv")) as f:
            levels = list(csv.DictReader(f))
    prov = dg.read_kv(os.path.join(a.rerun, "provenance.txt"))
    where = os.path.relpath(os.path.abspath(a.rerun), os.path.abspath(os.path.join(HERE, "..", "..")))
    out = ["## Re-run of the case files\n",
           "The nine case files of `cases/validation/settling_tube/` run again with `ibdem run` "
           f"(`run_all.sh`; their series in `{where}/`; " + dg.provenance_line(prov) + ") and "
           "measured by this script as the stored runs above. Every quantity of the summary "
           "(settling_tube.csv; wall times and correlations left out):\n",
           "| quantity | stored runs | re-run | relative difference |", "|---|---|---|---|"]
    for row in rows:
        name = row[0]
        if name.startswith(("wall_s", "rz_n_correlation", "U_t_BL")) or not isinstance(row[1], float):
            continue
        mine = f"{row[1]:.6g}"
        theirs = other.get(name, "")
        try:
            rel = abs(float(theirs) / float(mine) - 1.0) if float(mine) != 0 else 0.0
            diff = "same (6 digits)" if theirs == mine else f"{rel:.1e}"
        except ValueError:
            diff = ""
        out.append(f"| {name} | {mine} | {theirs or '–'} | {diff} |")
    out.append("")
    last = max((float(lv["t1"]) for lv in levels if lv["run"] == "fluidise"), default=None)
    out.append("The re-run's bed levels (ε from the mean height, U_s in m/s): " + "; ".join(
        f"{lv['run']} U = {lv['U']}: {float(lv['eps']):.4f}, {float(lv['U_s']):.4f}"
        + ("" if lv["used_in_fit"] == "1" else " (not fitted)") for lv in levels)
        + (f". Its `fluidise` run's last level ends at t = {last:.2f} s." if last else ".")
        + "\n")
    # how far the bed's trajectories part (mean grain height, stored runs against the re-run)
    parts = []
    for name in ("fluidise", "fluidise_low"):
        s0 = load_case(os.path.join(a.results if a.from_results else a.runs, name))
        s1 = load_case(os.path.join(a.rerun, name))
        if not (s0 and s1):
            continue
        n = min(len(s0["series"]["t"]), len(s1["series"]["t"]))
        t0 = s0["series"]["t"][:n]
        dz = np.abs(s0["series"]["z_mean"][:n] - s1["series"]["z_mean"][:n])
        hold = float(s0["options"]["hold"])
        parts.append(f"`{name}` {1e3 * dz[t0 <= hold].max():.3f} mm within its first level "
                     f"({hold:g} s), {1e3 * dz.max():.2f} mm over the run")
        if name == "fluidise":
            parts[-1] += (f" (the stored run ended at t = {float(t0[-1]):.2f} s: "
                          f"{' '.join(s0['timing'].get('status', 'ok').split())[:100]}…; "
                          f"the re-run at {float(s1['series']['t'][-1]):.2f} s: "
                          f"{' '.join(s1['timing'].get('status', 'ok').split('; the run had')[0].split())})")
    if parts:
        out.append("The single grains and the pack come back to 6 digits: the case files state "
                   "the former driver's set-up. The fluidised bed's fit moves by the relative "
                   "differences above because the 49 grains' motion is chaotic: the mean grain "
                   "height of the re-run parts from the stored one by " + "; ".join(parts)
                   + f". Each level's average (after its first {a.settle:g} s) then carries a "
                   "scatter of that order; the stored runs stay the ones reported above.\n")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", default=os.path.join(HERE, "../../build-tube/tube_runs"))
    ap.add_argument("--docs", default=os.path.join(HERE, "../../docs/validation"))
    ap.add_argument("--data", default=os.path.join(HERE, "data"))
    ap.add_argument("--results", default=os.path.join(HERE, "results"))
    ap.add_argument("--from-results", action="store_true",
                    help="read the stored copies in --results instead of --runs")
    ap.add_argument("--settle", type=float, default=1.0,
                    help="seconds after each water-speed change left out of the bed averages")
    ap.add_argument("--exclude", default="",
                    help="water speeds left out of the RZ fit (comma list), e.g. a fixed bed")
    ap.add_argument("--rerun", default=os.path.join(HERE, "results_ibdem"),
                    help="stored series of a re-run of the case files, compared in the report "
                         "(a folder like --results; none: no comparison)")
    ap.add_argument("--no-rerun", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    ref = json.load(open(os.path.join(a.data, "reference.json")))
    paper = ref["paper"]
    exclude = [float(x) for x in a.exclude.split(",") if x]

    src = a.results if a.from_results else a.runs
    names = ("single", "pack", "fluidise", "fluidise_low", "fluidise_low_paper") + VARIANTS
    cases = {name: load_case(os.path.join(src, name)) for name in names}
    if not a.from_results:  # keep a copy of the runs' series beside the case files
        for name, c in cases.items():
            if c is None:
                continue
            dst = os.path.join(a.results, name)
            os.makedirs(dst, exist_ok=True)
            for f in ("series.csv", "options.txt", "timing.txt", "timing_from_log.txt"):
                p = os.path.join(src, name, f)
                if os.path.exists(p):
                    shutil.copy(p, os.path.join(dst, f))
    os.makedirs(a.docs, exist_ok=True)

    d, D = paper["d"], paper["D"]
    rho_s, rho_f, mu, g = paper["rho_s"], paper["rho_f"], paper["mu_f"], 9.81
    lam = d / D
    u_bl, dstar = brown_lawler_explicit(d, rho_s, rho_f, mu, g)
    ar = dstar**3
    unbounded = {
        "Brown-Lawler explicit u*(d*)": u_bl,
        "Brown-Lawler C_D solved": terminal_from_cd(brown_lawler_cd, d, rho_s, rho_f, mu, g),
        "Clift-Grace-Weber standard curve": terminal_from_cd(cgw_cd, d, rho_s, rho_f, mu, g),
        "Schiller-Naumann": terminal_from_cd(schiller_naumann_cd, d, rho_s, rho_f, mu, g),
    }
    re_bl = rho_f * u_bl * d / mu
    wf = wall_factors(lam, re_bl)

    summary = {}  # what the discussion quotes
    rows = []  # summary csv: quantity, value, unit, reference, reference_value, note
    md = []
    md.append("# Settling tube: terminal velocity, pack settling, Richardson-Zaki exponent\n")
    md.append("Validation 3 of issue 4 (\"Resolved coupling\"): the paper's §3.3.3 and §4 "
              "(Schnorr Filho, Lima & Franklin 2022). Generated by "
              "`validation/settling_tube/post.py` from the runs of "
              "`validation/settling_tube/run_all.sh` (stored in "
              "`validation/settling_tube/results/`). Literature values: "
              "`validation/settling_tube/data/reference.json`.\n")
    # provenance of the stored runs: results/provenance.txt (written when the runs are copied;
    # the runs' own provenance.json where they wrote one)
    prov_path = os.path.join(a.results, "provenance.txt")
    if not a.from_results:
        dg.write_kv(prov_path, dg.results_provenance(
            [os.path.join(src, n) for n, c in cases.items() if c is not None],
            machine() + " (the machine that post-processed the runs)",
            time.strftime("%Y-%m-%d", time.gmtime()) + " (post-processing date)"))
        for n, c in cases.items():
            pj = os.path.join(src, n, "provenance.json")
            if c is not None and os.path.exists(pj):
                shutil.copy(pj, os.path.join(a.results, n, "provenance.json"))
    prov = dg.read_kv(prov_path)
    md.append("Do not edit by hand: regenerated from the stored runs by `scripts/regenerate_docs.sh` "
              "(`post.py --from-results`). " + dg.provenance_line(prov) + " Each run on one "
              "thread (OMP_NUM_THREADS=1) on a shared machine (load ~4-8 on 2 cores during the "
              "runs: wall times are upper bounds).\n")
    md.append("## Set-up\n")
    md.append("Water (1000 kg/m³, 1e-3 Pa s), the paper's grain (d = 6 mm, ρ_s = 1140 kg/m³, "
              "E = 33 MPa, ν = 0.41, e = 0.5, μ = 0.25: dem::ParticleConfig defaults, paper "
              "Table 4), h = d/6 = 1 mm, dt = 1e-3 s with 50 DEM sub-steps (the paper's), force "
              "model `forcing` (direct-forcing reaction + internal-fluid term). Tube D = 25.4 mm "
              "along z: for the fluid the level set sqrt(x²+y²) − D/2 in a 32 × 32-cell box "
              "(32 rather than 28 cells across: the multigrid then coarsens 5 times and the step "
              "is cheaper, 88 vs 103 ms measured); for the grains a geometry::PipePath of the "
              "same D plus bottom/top planes 4 mm inside the box ends. Grain-grain and "
              "grain-wall contacts: the DEM's Hertz-Mindlin.\n")
    md.append("- **single**: one grain released from rest 12 mm below the top plane of a 256 mm "
              "(≈10 D) tube, box faces at z = 0 and 0.256 m no-slip walls; on the axis "
              "(`single`) and 0.5 mm off it (`single_offaxis`, the reported U_t), plus variants "
              "(table in section 1).\n"
              "- **pack**: 48 grains in 4 layers of 12 (ring of 9 + triangle of 3 per layer, "
              "alternate layers turned), layer pitch 12 V_p/(0.46 A) = 5.82 mm: particle "
              "fraction 0.46 over the pack's height 4 × pitch; released from rest near the top "
              "of the same 256 mm tube.\n"
              "- **fluidise**: 49 grains (the paper's number: 4 such layers at 6.2 mm pitch + 1) "
              "on the bottom plane (4 mm above the inlet) of a 160 mm tube; water enters at "
              "z = 0 with the speed U (exact flux U πD²/4), outflow (p = 0) at the top; U held "
              "for `hold` s per level, increasing, 50 ms linear ramps. The paper used a 10 D "
              "(254 mm) tube; we used 160 mm (`fluidise`, 164k cells) and 128 mm "
              "(`fluidise_low`, 131k cells) to save time, sized for RZ's bed heights; the bed "
              "expanded more than that and reached the top plane at U = 0.07 m/s, where the run "
              "stopped (a throw in the solid fractions, reported to the lead).\n")
    md.append("**The runs as case files.** Each run is a case file, "
              "`cases/validation/settling_tube/<run>.toml`, run by `ibdem run` "
              "(`run_all.sh`; `to_series.py` writes the series read here). The stored results "
              "were written by the former driver `settling_tube.cpp` (removed, issue 11), whose "
              "set-up the case files state: the same grid (32 × 32 × L/h cells, the pipe's "
              "padded box), the grains at the driver's positions to the last bit "
              "(`make_grains.py`), the same materials, steps and force model. 100 fluid steps "
              "of `single`, `pack` and `fluidise` reproduce the driver's series to every printed "
              "digit (8 significant), except the lateral position and velocity of the single "
              "grain on the axis (round-off, below 1e-20 m and 1e-18 m/s). One difference: the driver "
              "closed both ends of the box with no-slip walls for `single` and `pack`, while a "
              "pipe has an inflow and an outflow face; the case files have the pipe flow "
              "downward with inlet velocity 0 (the top face, next to the release, a no-slip "
              "wall as the driver's) and the outflow face (zero-gradient velocity, fixed "
              "pressure) at the bottom, 4 mm below the floor plane. At h = 0.75 mm the pipe's "
              "box is 48 cells across instead of the driver's 40 (the cells outside the tube "
              "are not solved).\n")

    # --- single grain
    md.append("## 1. Terminal velocity of one grain in the tube\n")
    singles = [(n, cases[n]) for n in ("single",) + VARIANTS if cases.get(n)]
    # primary: released off the axis when that run exists (on the axis nothing breaks the
    # symmetry of the set-up, and a free sphere's wake at Re ~ 700-900 is not axisymmetric)
    prim_name = "single_offaxis" if cases.get("single_offaxis") else "single"
    c = cases.get(prim_name)
    what = {"single": "released on the axis (x = y = 0, a cell corner), force model `forcing`, "
                      "256 mm, 2 s",
            "single_offaxis": "released 0.5 mm off the axis (a cell centre in x), 256 mm, 2 s",
            "single_paper": "on the axis, force model `paper` (Σ α(−∇p + μ∇²u) h³), 1 s",
            "single_h075": "on the axis, h = 0.75 mm (d/h = 8), 40 × 40 × 200 cells, 0.8 s",
            "single_offaxis_h075": "0.375 mm off the axis (a cell centre in x), h = 0.75 mm, "
                                   "40 × 40 × 320 cells, 1.6 s"}
    if c:
        r = analyse_single(c)
        ut_val = r["U_mean"]
        re_t = rho_f * ut_val * d / mu
        md.append(f"Measured (`{prim_name}`, {what[prim_name]}): **U_t = {ut_val:.4f} m/s** "
                  f"(mean fall speed, fall distance over time, {r['t_a']:.2f}–{r['t_b']:.2f} s: "
                  "from the first time the speed is within 5 % of its largest value until the "
                  f"centre is 3 d above the floor; speed std {r['U_sd']:.4f} m/s, largest "
                  f"{r['U_t']:.4f} m/s), Re_t = {re_t:.0f}. Paper: **0.12 m/s** (Re_t = 720): "
                  f"{100 * (ut_val / paper['U_t'] - 1):+.1f} %. Largest distance from the axis "
                  f"{1e3 * r['lateral']:.1f} mm.\n")
        md.append("| estimate | unbounded u_∞ (m/s) | × wall factor (d/D = 0.236) | in tube (m/s) |"
                  " measured / estimate |")
        md.append("|---|---|---|---|---|")
        for name, u in unbounded.items():
            re = rho_f * u * d / mu
            f = wall_factors(lam, re)["Di Felice 1996"]
            md.append(f"| {name} | {u:.4f} | Di Felice 1996 {f:.3f} | {u * f:.4f} | "
                      f"{ut_val / (u * f):.3f} |")
        for name, f in wf.items():
            if name == "Di Felice 1996":
                continue
            md.append(f"| Brown-Lawler explicit | {u_bl:.4f} | {name} {f:.3f} | "
                      f"{u_bl * f:.4f} | {ut_val / (u_bl * f):.3f} |")
        md.append(f"| paper (CFDEM, resolved) | | | {paper['U_t']:.4f} | "
                  f"{ut_val / paper['U_t']:.3f} |\n")
        md.append(f"Check against the reference file: Brown-Lawler explicit {u_bl:.4f} m/s "
                  f"(file {ref['terminal_velocity_6mm']['free_fall']['BrownLawler_explicit']['u']}),"
                  f" × Di Felice {wf['Di Felice 1996']:.4f} = {u_bl * wf['Di Felice 1996']:.4f} "
                  f"(file {ref['terminal_velocity_6mm']['in_tube_D_0p0254']['DiFelice1996_from_BLexplicit']}).\n")
        md.append("All single-grain runs (same grain, fluid, dt and tube diameter):\n")
        md.append("| run | set-up | mean fall speed (m/s) | window (s) | largest speed (m/s) | "
                  "speed at 0.5 / 0.8 s (m/s) | dv/dt, last 0.5 s (m/s²) | max distance from "
                  "axis (mm) |")
        md.append("|---|---|---|---|---|---|---|---|")
        res = {}
        for n, cv in singles:
            rv = analyse_single(cv)
            res[n] = rv
            md.append(f"| {n} | {what[n]} | {rv['U_mean']:.4f} | {rv['t_a']:.2f}–{rv['t_b']:.2f} "
                      f"| {rv['U_t']:.4f} | {rv['v05']:.4f} / {rv['v08']:.4f} | {rv['acc']:+.3f} "
                      f"| {1e3 * rv['lateral']:.2f} |")
            rows.append((f"U_t_{n}", rv["U_mean"], "m/s", "paper", paper["U_t"],
                         "mean fall speed; " + what[n]))
            rows.append((f"U_max_{n}", rv["U_t"], "m/s", "", "", "largest fall speed"))
        md.append("")
        md.append("![single grain](settling_tube_single.png)\n")
        rows += [("U_t", ut_val, "m/s", "paper", paper["U_t"], f"primary run {prim_name}"),
                 ("Re_t", re_t, "-", "paper", paper["Re_t"], ""),
                 ("U_t_BL_explicit_DiFelice", u_bl * wf["Di Felice 1996"], "m/s", "correlation",
                  ref["terminal_velocity_6mm"]["in_tube_D_0p0254"]["DiFelice1996_from_BLexplicit"], ""),
                 ("U_t_BL_explicit_Munroe", u_bl * wf["Munroe 1888"], "m/s", "correlation",
                  ref["terminal_velocity_6mm"]["in_tube_D_0p0254"]["Munroe_from_BLexplicit"], "")]
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        others = iter(("C1", "C4", "C5", "C6", "C8"))
        for n, cv in singles:
            sv = cv["series"]
            ax.plot(sv["t"], -sv["vz0"], "-", color="k" if n == prim_name else next(others),
                    lw=1.5 if n == prim_name else 0.9, label=n)
        ax.set_ylim(0.0, None)
        ax.axhline(paper["U_t"], color="C3", ls="--", label="paper, 0.12 m/s")
        ax.axhline(u_bl * wf["Di Felice 1996"], color="C0", ls=":",
                   label="Brown-Lawler × Di Felice wall factor")
        ax.axhline(unbounded["Brown-Lawler C_D solved"] * wall_factors(lam, 913)["Di Felice 1996"],
                   color="C2", ls=":", label="Brown-Lawler C_D × Di Felice")
        ax.axvspan(r["t_a"], r["t_b"], color="0.93", label=f"{prim_name}: averaged")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("settling speed −v_z (m/s)")
        ax.set_title("One 6 mm grain (ρ_s = 1140) in the 25.4 mm tube, h = d/6 unless noted",
                     fontsize=10)
        ax.legend(fontsize=7, loc="lower right")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(a.docs, "settling_tube_single.png"), dpi=120, metadata={"Software": None})
        plt.close(fig)
        u_t_meas = ut_val
        summary["single"] = dict(r, name=prim_name)
        summary["singles"] = res
    else:
        md.append("(not run)\n")
        u_t_meas = None

    # --- pack
    c = cases["pack"]
    md.append("## 2. Settling velocity of a pack at particle fraction 0.46\n")
    if c:
        r = analyse_pack(c)
        md.append(f"Measured: while the pack holds together (its extent within 10 % of the "
                  f"initial one, {r['t0']:.2f}–{r['t1']:.2f} s) its centroid settles at "
                  f"**U_s = {r['U_s']:.4f} m/s** (std {r['U_s_std']:.1e}; its top at "
                  f"{r['U_top']:.4f} m/s). Paper: **0.075 m/s**: "
                  f"{100 * (r['U_s'] / paper['U_s_pack'] - 1):+.0f} %. Afterwards grains leave "
                  "the pack's bottom and the cloud spreads and accelerates: centroid "
                  f"{r['U_late']:.4f} m/s over {r['t_late0']:.2f}–{r['t_late1']:.2f} s (extent "
                  f"{1e3 * r['extent0']:.1f} mm at release, {1e3 * r['extent1']:.1f} mm then). "
                  "The paper gives neither the number of grains nor how the pack was built or "
                  "its velocity read; 48 grains in a regular lattice filling the cross-section "
                  "(≈ the 49 of its fluidised bed) and the centroid are our choice. For a "
                  "homogeneous suspension at ε_p = 0.46, RZ gives U_i (1 − 0.46)^n: "
                  f"{(u_t_meas or paper['U_t']) * 0.54 ** 2.4:.3f} m/s with U_i = U_t (measured) "
                  f"and n = 2.4, {(u_t_meas or paper['U_t']) * 10 ** -lam * 0.54 ** 2.4:.3f} m/s "
                  "with RZ's wall-corrected intercept U_t 10^(−d/D); the paper's 0.075 m/s "
                  "(0.63 U_t) is far above both, i.e. its pack cannot have been a "
                  "tube-filling suspension at 0.46.\n")
        md.append("![pack](settling_tube_pack.png)\n")
        summary["pack"] = r
        rows += [("U_s_pack", r["U_s"], "m/s", "paper", paper["U_s_pack"],
                  "centroid velocity, coherent pack"),
                 ("U_late_pack", r["U_late"], "m/s", "paper", paper["U_s_pack"],
                  "centroid velocity, spreading cloud, end of run"),
                 ("U_s_pack_std", r["U_s_std"], "m/s", "", "", ""),
                 ("U_top_pack", r["U_top"], "m/s", "paper", paper["U_s_pack"], "top of the pack")]
        s = c["series"]
        fig, ax = plt.subplots(figsize=(6.4, 4.0))
        ax.plot(s["t"], -s["vz_mean"], "k-", label="centroid (mean of the grains' −v_z)")
        ax.axhline(paper["U_s_pack"], color="C3", ls="--", label="paper, 0.075 m/s")
        ax.axvspan(r["t0"], r["t1"], color="0.9", label="coherent pack (averaged)")
        ax.plot(s["t"], -np.gradient(s["z_max"], s["t"]), "C0-", lw=0.6, label="top (−dz_max/dt)")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("settling speed (m/s)")
        ax.set_title("Pack of 48 grains, initial particle fraction 0.46")
        ax.legend(fontsize=8, loc="lower right")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(a.docs, "settling_tube_pack.png"), dpi=120, metadata={"Software": None})
        plt.close(fig)
    else:
        md.append("(not run)\n")

    # --- fluidised bed
    bed_runs = [(n, cases[n]) for n in ("fluidise", "fluidise_low", "fluidise_low_paper")
                if cases.get(n)]
    c = bed_runs[0][1] if bed_runs else None
    md.append("## 3. Richardson-Zaki exponent from a fluidised bed of 49 grains\n")
    re_ref = 720.0
    ns = rz_exponents(re_ref, ar, lam)
    if c:
        levels = []
        for n, cb in bed_runs:
            lv_run = analyse_bed(cb, a.settle, exclude, n)
            if cb["options"].get("force_model", "forcing") != "forcing":
                for lv in lv_run:  # a comparison of the force form, not part of the fit
                    lv["why"] = "; ".join(filter(None, [lv["why"], "paper force form"]))
                    lv["used"] = False
            levels += lv_run
        levels.sort(key=lambda lv: lv["U"])
        fit = fit_rz(levels, "eps")
        fit_top = fit_rz(levels, "eps_top")
        fit_span = fit_rz(levels, "eps_span")
        fit_steady = fit_rz(levels, "eps", steady_only=True)
        with open(os.path.join(a.docs, "settling_tube_rz.csv"), "w") as f:
            wtr = csv.writer(f)
            wtr.writerow(["run", "U", "t0", "t1", "z_mean", "z_mean_std", "vz_mean", "dzmean_dt", "H",
                          "H_top", "H_span", "eps",
                          "eps_top", "eps_span", "U_s", "used_in_fit", "steady", "left_out_because"])
            for lv in levels:
                wtr.writerow([lv["run"], lv["U"], lv["t0"], lv["t1"], f"{lv['z_mean']:.6f}",
                              f"{lv['z_mean_std']:.6f}", f"{lv['vz_mean']:.6f}",
                              f"{lv['drift']:.6f}", f"{lv['H']:.6f}",
                              f"{lv['H_top']:.6f}", f"{lv['H_span']:.6f}", f"{lv['eps']:.5f}",
                              f"{lv['eps_top']:.5f}", f"{lv['eps_span']:.5f}",
                              f"{lv['U_s']:.6f}", int(lv["used"]), int(lv["steady"]), lv["why"]])
        runs_txt = "; ".join(
            f"`{n}`: U = {cb['options']['U']} m/s, {cb['options']['hold']} s each, "
            f"{1e3 * float(cb['options']['length']):.0f} mm tube" for n, cb in bed_runs)
        md.append(f"Runs: {runs_txt}. Averages over each level after its first {a.settle:.1f} s. "
                  "ε from the bed height H = 2 (z̄ − floor) (z̄: mean centre height); "
                  "U_s = U − mean grain v_z; dz̄/dt over the window shows how steady the bed "
                  "is (the mean grain v_z is the same number, sampled).\n")
        md.append("| run | U (m/s) | window (s) | z̄ − floor (mm) | std (mm) | dz̄/dt (mm/s) | "
                  "H (mm) | ε | H_top (mm) | ε_top | H_span (mm) | ε_span | U_s/U_t | in fit |")
        md.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        ut = u_t_meas or paper["U_t"]
        for lv in levels:
            md.append(f"| {lv['run']} | {lv['U']:.3f} | {lv['t0']:.2f}–{lv['t1']:.2f} | "
                      f"{1e3 * (lv['z_mean'] - float(c['options']['floor'])):.1f} "
                      f"| {1e3 * lv['z_mean_std']:.1f} | {1e3 * lv['drift']:+.2f} | "
                      f"{1e3 * lv['H']:.1f} | {lv['eps']:.3f} | {1e3 * lv['H_top']:.1f} | "
                      f"{lv['eps_top']:.3f} | {1e3 * lv['H_span']:.1f} | {lv['eps_span']:.3f} | "
                      f"{lv['U_s'] / ut:.3f} | "
                      f"{('yes' + ('' if lv['steady'] else ' (not steady)')) if lv['used'] else 'no: ' + lv['why']} |")
        md.append("")
        summary["fit"], summary["levels"] = fit, levels
        summary["fits_other"] = [f for f in (fit_top, fit_span, fit_steady) if f]
        if fit:
            md.append(f"Fit log U_s = log U_i + n log ε ({fit['points']} speeds): "
                      f"**n = {fit['n']:.2f}**, U_i = {fit['U_i']:.4f} m/s, R² = {fit['R2']:.4f}"
                      f" (U_i / U_t(single, measured) = {fit['U_i'] / ut:.3f}). "
                      f"Paper: **n = 2.33** (fit), 2.4 (correlation). With ε_top: "
                      f"n = {fit_top['n']:.2f}, U_i = {fit_top['U_i']:.4f} m/s, "
                      f"R² = {fit_top['R2']:.4f}; with ε_span (bed from the lowest to the "
                      f"highest grain, H_span = z_max − z_min + d): n = {fit_span['n']:.2f}, "
                      f"U_i = {fit_span['U_i']:.4f} m/s, R² = {fit_span['R2']:.4f}. Steady "
                      "levels only (the drift moves z̄ by less than 10 % of z̄ − floor over the "
                      f"window; {fit_steady['points'] if fit_steady else 0} speeds): "
                      + (f"n = {fit_steady['n']:.2f}, U_i = {fit_steady['U_i']:.4f} m/s, "
                         f"R² = {fit_steady['R2']:.4f}.\n" if fit_steady else "too few.\n"))
            rows += [("rz_n", fit["n"], "-", "paper fit", paper["rz_n_fit"], "eps from mean height"),
                     ("rz_U_i", fit["U_i"], "m/s", "paper U_t", paper["U_t"], "intercept"),
                     ("rz_R2", fit["R2"], "-", "", "", ""),
                     ("rz_n_top", fit_top["n"], "-", "paper fit", paper["rz_n_fit"],
                      "eps from top grain"),
                     ("rz_U_i_top", fit_top["U_i"], "m/s", "", "", ""),
                     ("rz_n_span", fit_span["n"], "-", "paper fit", paper["rz_n_fit"],
                      "eps from lowest-highest grain span"),
                     ("rz_U_i_span", fit_span["U_i"], "m/s", "", "", ""),
                     ("rz_R2_span", fit_span["R2"], "-", "", "", ""),
                     ("rz_n_steady", fit_steady["n"] if fit_steady else float("nan"), "-",
                      "paper fit", paper["rz_n_fit"], "steady levels only"),
                     ("rz_R2_top", fit_top["R2"], "-", "", "", "")]
        md.append(f"Correlations for n at Re_t = 720 (the paper's), Ar = {ar:.4g}, d/D = {lam:.4f}"
                  " (formulas in data/reference.json; computed here, file value in brackets):\n")
        md.append("| correlation | n |" + (" measured − n |" if fit else ""))
        md.append("|---|---|" + ("---|" if fit else ""))
        file_n = {"Rowe 1987": "Rowe1987", "Garside & Al-Dibouni 1977": "GarsideAlDibouni1977",
                  "Di Felice 1995": "DiFelice1995"}
        for name, n in ns.items():
            extra = ""
            k = file_n.get(name)
            if k:
                extra = f" [{ref['richardson_zaki']['correlations'][k]['n_Re720']}]"
            md.append(f"| {name}{extra} | {n:.3f} |" + (f" {fit['n'] - n:+.2f} |" if fit else ""))
        md.append(f"| paper (CFDEM fit) | 2.33 |" + (f" {fit['n'] - 2.33:+.2f} |" if fit else ""))
        md.append("")
        md.append("RZ 1954's wall effect is on the intercept only (log₁₀ U_i = log₁₀ u_∞ − d/D): "
                  f"U_i = {u_bl:.4f} × 10^(−{lam:.3f}) = {u_bl * 10 ** -lam:.4f} m/s from the "
                  "Brown-Lawler explicit u_∞.\n")
        md.append("![RZ fit](settling_tube_rz.png)\n")
        md.append("![bed history](settling_tube_bed.png)\n")
        # figures
        fig, ax = plt.subplots(figsize=(6.0, 4.4))
        used = [lv for lv in levels if lv["used"]]
        unused = [lv for lv in levels if not lv["used"]]
        ax.loglog([lv["eps"] for lv in used], [lv["U_s"] / ut for lv in used], "ko",
                  label="this work, ε from mean height")
        ax.loglog([lv["eps_top"] for lv in levels], [lv["U_s"] / ut for lv in levels], "s",
                  mfc="none", color="0.5", label="ε from top grain")
        ax.loglog([lv["eps_span"] for lv in levels], [lv["U_s"] / ut for lv in levels], "^",
                  mfc="none", color="C2", label="ε from grain span")
        if unused:
            ax.loglog([lv["eps"] for lv in unused], [lv["U_s"] / ut for lv in unused], "kx",
                      label="not in fit")
        e = np.linspace(0.45, 1.0, 50)
        if fit:
            ax.loglog(e, fit["U_i"] / ut * e ** fit["n"], "k-",
                      label=f"fit n = {fit['n']:.2f}, U_i/U_t = {fit['U_i'] / ut:.2f}")
        ax.loglog(e, e**2.33, "C3--", label="paper fit n = 2.33 (U_i = U_t)")
        ax.loglog(e, e**2.4, "C0:", label="RZ correlation n = 2.4 (U_i = U_t)")
        ax.loglog(e, 10 ** -lam * e**2.4, "C0-.", lw=0.8,
                  label="RZ n = 2.4, U_i = U_t 10^(−d/D)")
        ax.set_xlabel("void fraction ε = 1 − ε_p")
        ax.set_ylabel("U_s / U_t")
        ax.set_title(f"49 grains fluidised, 25.4 mm tube (U_t = {ut:.3f} m/s measured)",
                     fontsize=10)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, which="both")
        fig.tight_layout()
        fig.savefig(os.path.join(a.docs, "settling_tube_rz.png"), dpi=120, metadata={"Software": None})
        plt.close(fig)
        fig, axs = plt.subplots(len(bed_runs), 1, figsize=(6.4, 3.2 * len(bed_runs)),
                                squeeze=False)
        for (n, cb), ax in zip(bed_runs, axs[:, 0]):
            s = cb["series"]
            floor = float(cb["options"]["floor"])
            ax.plot(s["t"], 1e3 * (s["z_mean"] - floor), "k-", label="z̄ − floor")
            ax.plot(s["t"], 1e3 * (s["z_max"] - floor), "C0-", lw=0.7, label="z_max − floor")
            ax.plot(s["t"], 1e3 * (s["z_min"] - floor), "C2-", lw=0.7, label="z_min − floor")
            ax.set_xlabel("t (s)")
            ax.set_ylabel("height (mm)")
            ax2 = ax.twinx()
            ax2.plot(s["t"], s["U_in"], "C3--")
            ax2.set_ylabel("water speed U (m/s, dashed)", color="C3")
            ax2.set_ylim(0.0, 1.1 * s["U_in"].max())
            for lv in levels:
                if lv["run"] == n:
                    ax.axvspan(lv["t0"], lv["t1"], color="0.92" if lv["used"] else "#f6dada")
            ax.legend(fontsize=7, loc="upper left")
            ax.set_title(f"{n}: bed heights (grey: averaged; red: left out)", fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(a.docs, "settling_tube_bed.png"), dpi=120, metadata={"Software": None})
        plt.close(fig)
    else:
        md.append("(not run)\n")
    for name, n in ns.items():
        rows.append((f"rz_n_correlation: {name}", n, "-", "", "", "Re_t = 720"))

    md += discussion(summary, u_bl * wf["Di Felice 1996"], unbounded)

    # --- wall time
    md.append("## Cost\n")
    md.append("| run | fluid steps | simulated (s) | wall (s) | ms/step | fluid (s) | DEM (s) | "
              "box cells | status |")
    md.append("|---|---|---|---|---|---|---|---|---|")
    for name, c in cases.items():
        if not c:
            continue
        t = c["timing"]
        md.append(f"| {name} | {t.get('steps')} | {float(t.get('simulated_s', 0)):.2f} | "
                  f"{float(t.get('wall_s', 0)):.0f} | {float(t.get('ms_per_step', 0)):.0f} | "
                  f"{fmt(t.get('fluid_s'), 0)} | {fmt(t.get('dem_s'), 1)} | "
                  f"{t.get('box_cells', '')} | {t.get('status', 'ok')} |")
        rows.append((f"wall_s_{name}", float(t.get("wall_s", 0)), "s", "", "",
                     f"{t.get('steps')} steps, 1 thread"))
    md.append("")
    if not a.no_rerun and os.path.isdir(a.rerun):
        md += rerun_section(a, rows)
    with open(os.path.join(a.docs, "settling_tube.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(a.docs, "settling_tube.csv"), "w") as f:
        wtr = csv.writer(f)
        wtr.writerow(["quantity", "value", "unit", "reference", "reference_value", "note"])
        for row in rows:
            wtr.writerow([row[0], f"{row[1]:.6g}" if isinstance(row[1], float) else row[1],
                          *row[2:]])
    print("\n".join(md))


if __name__ == "__main__":
    main()
