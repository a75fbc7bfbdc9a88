"""Engineering outputs beyond the paper, per pipe section (docs/engineering.md):

- solids holdup H: the time-mean volume fraction of grains in the section,
  H = <sum of V_p of the grains whose centre lies in the section> / (A L), A = pi D^2 / 4,
  L the section's centreline length (a grain is counted whole in the section holding its centre);
- mean axial grain velocity u_s = <sum V_p v.t(s)> / <sum V_p> (t(s) the centreline tangent at
  the grain's nearest centreline point), the in-situ liquid velocity
  u_l = (U - H u_s) / (1 - H) (the volume flux through every section is U A: incompressible
  liquid, rigid grains) and the slip ratio S = u_l / u_s (1: no slip; > 1: grains lag;
  nan where |u_s| < 1e-6 m/s, e.g. a bed at rest);
- hydraulic gradient: the drop of the section-mean pressure per metre of centreline,
  dp/dL = (p(s_a) - p(s_b)) / (s_b - s_a) (Pa/m), p the time-mean pressure of fluid_mean.vti
  (the dynamic pressure: the fluid carries no gravity, so the hydrostatic rho_f g z of the water
  is not in it) averaged over the cells within R - h/2 of the axis and |a| < h of the section
  plane, a = (x - c(s)).t, with weights 1 - |a|/h (on a grid-aligned section: the linear
  interpolation between the two cell layers bracketing it); s_a = max(s0, h), s_b = min(s1, L_pipe - h) keep the stations off
  the inlet and outlet planes. In metres of water per metre: i = (dp/dL) / (rho_f g). The water
  alone: the same from a water-only run (`water=RUN`, coupling.mode = "fluid", same pipe and U),
  else Hagen-Poiseuille 32 mu U / D^2 for a straight section (developed laminar flow, Re < 2000)
  and nan for a bend. `excess` = mixture - water; `weight_gradient` = H (rho_s - rho_f) g |t.z|
  is what holding up the grains' submerged weight would add in a section climbing at t.z.

Window: the time span of the fluid means (output.average_start to the last mean) when the run
wrote fluid_mean.vti, else from the first exit through the outlet (void_fraction's window).
The whole pipe's row takes the pressure_drop column of series.csv over the same window.
"""
import math
import os

import numpy as np

from ibdem import reader as ir
from ibdem.progress import Progress

G = 9.81


def sections(pipe):
    """[(name, s0, s1, kind, t_z)] one per segment: "horizontal"/"riser"/"inclined" for straight
    segments by their tangent's z-component, "bend" for bends; repeated names get _2, _3."""
    out, seen = [], {}
    for seg in pipe.segments:
        if seg.kind == "bend":
            name, tz = "bend", float("nan")
        else:
            tz = float(seg.t0[2])
            name = "horizontal" if abs(tz) < 0.05 else ("riser" if tz > 0.95 else
                                                        ("downcomer" if tz < -0.95 else "inclined"))
        seen[name] = seen.get(name, 0) + 1
        if seen[name] > 1:
            name = f"{name}_{seen[name]}"
        out.append((name, seg.s0, seg.s0 + seg.length, seg.kind, tz))
    return out


def window(run):
    """(t0, t1, how) of the engineering means."""
    img = run.fluid_image("fluid_mean.vti")
    if img is not None:
        t0 = float(run.case.get("output", {}).get("average_start", 0.0))
        return t0, float(img.time), "fluid means: output.average_start to the last mean", img
    ex = run.exits()
    t_out = ex["time"][ex["end"] > 0] if len(ex["time"]) else np.zeros(0)
    if len(t_out):
        return float(t_out.min()), math.inf, "from the first exit through the outlet", None
    return 0.0, math.inf, "whole run (no grain reached the outlet)", None


def section_pressure(pipe, img, s):
    """Mean of mean_pressure over the in-pipe cells of the slab of the cross-section at s."""
    h = float(img.spacing[0])
    c, t, _, _ = pipe.section_frame(s)
    nx, ny, nz = img.cells
    # only the cells of a box around the section (fast on the whole grid)
    lo = np.floor((c - pipe.radius - h - img.origin) / img.spacing).astype(int)
    hi = np.ceil((c + pipe.radius + h - img.origin) / img.spacing).astype(int)
    lo = np.maximum(lo, 0)
    hi = np.minimum(hi, [nx, ny, nz])
    ii = np.arange(lo[0], hi[0])
    jj = np.arange(lo[1], hi[1])
    kk = np.arange(lo[2], hi[2])
    K, J, I = np.meshgrid(kk, jj, ii, indexing="ij")
    pts = img.origin + (np.stack([I, J, K], axis=-1) + 0.5) * img.spacing
    rel = pts - c
    along = rel @ t
    radial = np.linalg.norm(rel - along[..., None] * t, axis=-1)
    w = np.maximum(0.0, 1.0 - np.abs(along) / h) * (radial < pipe.radius - 0.5 * h)
    m = w > 0
    p = img.arrays["mean_pressure"][K[m], J[m], I[m]]
    return float(np.sum(w[m] * p) / np.sum(w[m])) if p.size else float("nan")


def section_gradients(run, img):
    """{section name: (s_a, s_b, dp/dL in Pa/m)} from a fluid-mean image."""
    pipe = run.pipe
    h = float(img.spacing[0])
    out = {}
    for name, s0, s1, _, _ in sections(pipe):
        sa, sb = max(s0, h), min(s1, pipe.length - h)
        if sb <= sa:
            out[name] = (sa, sb, float("nan"))
            continue
        pa, pb = section_pressure(pipe, img, sa), section_pressure(pipe, img, sb)
        out[name] = (sa, sb, (pa - pb) / (sb - sa))
    return out


def grain_sections(run, t0, t1, progress=True):
    """Per section: time-mean holdup, volume-weighted mean axial grain velocity, frames; and the
    per-frame holdups {name: array} with the frame times."""
    pipe = run.pipe
    secs = sections(pipe)
    A = math.pi * pipe.radius ** 2
    try:
        frames = [fr for fr in run.particle_frames() if t0 <= fr.time <= t1]
    except ir.Skip:
        frames = []
    vol = {n: np.zeros(len(frames)) for n, *_ in secs}
    mom = {n: np.zeros(len(frames)) for n, *_ in secs}
    bar = Progress("engineering: grains per section", len(frames), enabled=progress)
    for k, fr in enumerate(frames):
        bar.step()
        if fr.n == 0:
            continue
        s, _, _ = pipe.locate(fr.x)
        _, t = pipe.centreline(s)
        vp = 4.0 / 3.0 * math.pi * fr.radius ** 3
        ua = np.einsum("ij,ij->i", fr.v, t)
        ins = pipe.inside(fr.x)
        for name, s0, s1, _, _ in secs:
            m = ins & (s >= s0) & ((s < s1) | (s1 >= pipe.length))
            vol[name][k] = vp[m].sum()
            mom[name][k] = (vp[m] * ua[m]).sum()
    bar.done()
    times = np.array([fr.time for fr in frames])
    res = {}
    for name, s0, s1, _, _ in secs:
        V = A * (s1 - s0)
        H = vol[name] / V
        us = mom[name].sum() / vol[name].sum() if vol[name].sum() > 0 else float("nan")
        res[name] = dict(holdup=float(H.mean()) if len(H) else float("nan"), u_s=float(us),
                         frames=len(frames), holdup_t=H)
    return res, times


def series_gradient(run, t0, t1):
    """Whole pipe: mean of series.csv's pressure_drop over [t0, t1] / the centreline length."""
    s = run.series()
    t = s["time"]
    dp = s.get("pressure_drop")
    if dp is None:
        return float("nan")
    m = (t >= t0) & (t <= t1) & np.isfinite(dp) & (t > 0)
    return float(dp[m].mean() / run.pipe.length) if m.any() else float("nan")


def analyse(run, water=None, progress=True):
    """Rows of engineering.csv (dicts), the per-frame holdups and their times."""
    t0, t1, how, img = window(run)
    case = run.case
    rho_f = float(case.get("fluid", {}).get("density", 1000.0))
    mu = float(case.get("fluid", {}).get("viscosity", 1e-3))
    rho_s = float(case.get("particles", {}).get("density", 1140.0))
    no_fluid = case.get("coupling", {}).get("mode", "resolved") == "none"
    U = float("nan") if no_fluid else run.inlet_velocity  # no water flow in a DEM-only run
    D = run.pipe.diameter
    grads = section_gradients(run, img) if img is not None else {}
    wgrads, wref = {}, None
    if water is not None:
        wrun = water if isinstance(water, ir.Run) else ir.Run(water)
        wimg = wrun.fluid_image("fluid_mean.vti")
        if wimg is not None:
            wgrads = section_gradients(wrun, wimg)
            wref = f"water-only run {os.path.basename(wrun.path)}"
    gs, times = grain_sections(run, t0, t1, progress)
    rows = []
    for name, s0, s1, kind, tz in sections(run.pipe):
        g = gs[name]
        H, us = g["holdup"], g["u_s"]
        ul = (U - H * us) / (1.0 - H) if np.isfinite(H) and np.isfinite(us) and H < 1 else (
            U if not np.isfinite(us) else float("nan"))
        slip = ul / us if np.isfinite(us) and abs(us) >= 1e-6 else float("nan")
        sa, sb, dpdl = grads.get(name, (s0, s1, float("nan")))
        if name in wgrads:
            dpw, ref = wgrads[name][2], wref
        elif kind == "straight":
            dpw, ref = 32.0 * mu * U / D ** 2, "Hagen-Poiseuille 32 mu U / D^2"
        else:
            dpw, ref = float("nan"), "none (no water-only run given)"
        weight = H * (rho_s - rho_f) * G * abs(tz) if np.isfinite(tz) else float("nan")
        rows.append(dict(section=name, kind=kind, s0=s0, s1=s1, s_a=sa, s_b=sb, holdup=H,
                         u_grain=us, u_liquid=ul, slip_ratio=slip, dpdl_mixture=dpdl,
                         dpdl_water=dpw, excess=dpdl - dpw, i_mixture=dpdl / (rho_f * G),
                         i_water=dpw / (rho_f * G), weight_gradient=weight, water_reference=ref,
                         frames=g["frames"], t_start=t0,
                         t_end=(times[-1] if len(times) and not np.isfinite(t1) else t1),
                         window=how))
    # the whole pipe
    t1s = t1 if np.isfinite(t1) else math.inf
    dpm = series_gradient(run, t0, t1s)
    L = run.pipe.length
    vols = sum(gs[n]["holdup"] * (s1 - s0) for n, s0, s1, *_ in sections(run.pipe)
               if np.isfinite(gs[n]["holdup"]))
    H_all = vols / L
    if water is not None and wref:
        dpw_all = series_gradient(wrun, *window(wrun)[:2])
        ref_all = wref
    else:
        dpw_all, ref_all = float("nan"), "none (no water-only run given)"
    rows.append(dict(section="pipe", kind="all", s0=0.0, s1=L, s_a=0.0, s_b=L, holdup=H_all,
                     u_grain=float("nan"), u_liquid=float("nan"), slip_ratio=float("nan"),
                     dpdl_mixture=dpm, dpdl_water=dpw_all, excess=dpm - dpw_all,
                     i_mixture=dpm / (rho_f * G), i_water=dpw_all / (rho_f * G),
                     weight_gradient=float("nan"), water_reference=ref_all,
                     frames=rows[0]["frames"] if rows else 0, t_start=t0,
                     t_end=rows[0]["t_end"] if rows else t1, window=how))
    return rows, gs, times


COLUMNS = ["section", "kind", "s0", "s1", "s_a", "s_b", "holdup", "u_grain", "u_liquid",
           "slip_ratio", "dpdl_mixture", "dpdl_water", "excess", "i_mixture", "i_water",
           "weight_gradient", "water_reference", "frames", "t_start", "t_end", "window"]
UNITS = {"s0": "m", "s1": "m", "s_a": "m", "s_b": "m", "holdup": "-", "u_grain": "m/s",
         "u_liquid": "m/s", "slip_ratio": "-", "dpdl_mixture": "Pa/m", "dpdl_water": "Pa/m",
         "excess": "Pa/m", "i_mixture": "m/m", "i_water": "m/m", "weight_gradient": "Pa/m",
         "t_start": "s", "t_end": "s"}


def write(run, out, water=None, progress=True):
    """engineering.csv, engineering_holdup.csv (per frame) and engineering.png into out."""
    os.makedirs(out, exist_ok=True)
    rows, gs, times = analyse(run, water, progress)
    ir.write_csv(os.path.join(out, "engineering.csv"), COLUMNS,
                 [[r[c] for c in COLUMNS] for r in rows])
    names = [r["section"] for r in rows if r["section"] != "pipe"]
    ir.write_csv(os.path.join(out, "engineering_holdup.csv"), ["time"] + [f"holdup_{n}" for n in names],
                 [[t] + [gs[n]["holdup_t"][k] for n in names] for k, t in enumerate(times)])
    plot(rows, gs, times, os.path.join(out, "engineering.png"))
    return rows


def plot(rows, gs, times, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    secs = [r for r in rows if r["section"] != "pipe"]
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    for r in secs:
        ax[0].plot(times, gs[r["section"]]["holdup_t"], label=r["section"])
    ax[0].set_xlabel("t (s)")
    ax[0].set_ylabel("solids holdup H (-)")
    ax[0].legend(fontsize=8)
    x = np.arange(len(secs))
    ax[1].bar(x - 0.2, [r["dpdl_mixture"] for r in secs], 0.4, label="with grains")
    ax[1].bar(x + 0.2, [r["dpdl_water"] for r in secs], 0.4, label="water alone")
    ax[1].set_xticks(x, [r["section"] for r in secs])
    ax[1].set_ylabel("dp/dL (Pa/m)")
    ax[1].legend(fontsize=8)
    ax[2].bar(x, [r["slip_ratio"] for r in secs], 0.5)
    ax[2].set_xticks(x, [r["section"] for r in secs])
    ax[2].set_ylabel("slip ratio u_l / u_s (-)")
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


def study(run_dirs, water_table=None, window_from=0.5):
    """The whole pipe's gradient over several runs (e.g. the elbow study): one row per run with
    U, the inserted rate Gamma (least-squares slope of `inserted` over the window), the overall
    holdup (grains in the pipe x V_p / pipe volume, time mean), dp/dL with grains (series.csv
    pressure_drop / L, time mean) and of the water alone at the same U (water_table: {U: dp/dL},
    interpolated as dp/dL = a U + b U^2 through its points when U is not one of them; nan without).
    Window: t >= window_from x t_end."""
    rows = []
    for d in run_dirs:
        run = ir.Run(d)
        s = run.series()
        t = s["time"]
        if len(t) < 3:
            continue
        t_end = float(t[-1])
        m = (t >= window_from * t_end) & (t > 0)
        U = run.inlet_velocity
        L = run.pipe.length
        dp = s["pressure_drop"][m]
        gam = float(np.polyfit(t[m], s["inserted"][m], 1)[0]) if m.sum() >= 2 else float("nan")
        dvp = float(run.case.get("particles", {}).get("diameter", 0.006))
        Vp = math.pi * dvp ** 3 / 6.0
        H = float(s["grains"][m].mean() * Vp / (math.pi * run.pipe.radius ** 2 * L))
        dpm = float(np.nanmean(dp) / L)
        dpw = water_gradient(water_table, U)
        rho_f = float(run.case.get("fluid", {}).get("density", 1000.0))
        rows.append(dict(run=os.path.basename(os.path.normpath(d)), U=U,
                         requested_rate=float(run.case.get("insertion", {}).get("rate", math.nan)),
                         inserted_rate=gam, holdup=H, dpdl_mixture=dpm, dpdl_water=dpw,
                         excess=dpm - dpw, ratio=dpm / dpw, i_mixture=dpm / (rho_f * G),
                         t_start=float(window_from * t_end), t_end=t_end))
    return rows


def water_gradient(table, U):
    if not table:
        return float("nan")
    for u, g in table.items():
        if abs(u - U) < 1e-12:
            return g
    us = np.array(sorted(table))
    gs = np.array([table[u] for u in us])
    A = np.column_stack([us, us ** 2])
    a, b = np.linalg.lstsq(A, gs, rcond=None)[0]
    return float(a * U + b * U ** 2)


DEFINITIONS = {
    "holdup": "time-mean volume of the grains whose centre is in the section / (A L), A = pi D^2/4",
    "u_grain": "volume-weighted mean axial grain velocity v.t(s)",
    "u_liquid": "in-situ liquid velocity (U - H u_grain) / (1 - H)",
    "slip_ratio": "u_liquid / u_grain (1: no slip; > 1: the grains lag)",
    "dpdl_mixture": "drop of the section-mean time-mean pressure per metre of centreline, with grains",
    "dpdl_water": "the same for the water alone (water_reference says from what)",
    "excess": "dpdl_mixture - dpdl_water",
    "i_mixture": "dpdl_mixture / (rho_f g): metres of water per metre of pipe",
    "weight_gradient": "H (rho_s - rho_f) g |t_z|: the cost of carrying the submerged weight up the section",
}

STUDY_COLUMNS = ["run", "U", "requested_rate", "inserted_rate", "holdup", "dpdl_mixture",
                 "dpdl_water", "excess", "ratio", "i_mixture", "t_start", "t_end"]
