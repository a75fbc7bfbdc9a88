"""`python3 -m ibdem report RUN`: RUN/report.html, one self-contained page (docs/python.md).

Everything is inside the file: the figures as data: URIs, the data as JSON, the script and the
style inline (report_assets/, plain JavaScript and <canvas>, no library), so it works offline
and can be mailed. Sections: the case and its derived numbers, wall time and provenance, the
headline numbers (Gamma in and out, region speeds, pressure drop, grains in the elbow), the
engineering outputs (hydraulic gradient, holdup and slip per section, the wall-wear map), the
3-D view of the grains in the pipe with its time slider (colour: speed or insertion time), the
interactive time series of series.csv and every analysis figure of RUN/analysis/.
"""
import base64
import glob
import html
import json
import math
import os
import re
import subprocess

import numpy as np

from ibdem import reader as ir
from ibdem.analyses import steady_state

ASSETS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "report_assets")
MAX_FRAMES = 200

SERIES_UNITS = {"time": "s", "pressure_drop": "Pa", "kinetic_energy": "J",
                "fluid_kinetic_energy": "J", "flow_rate_inlet": "m³/s", "flow_rate_outlet": "m³/s",
                "mean_speed_horizontal": "m/s", "mean_speed_vertical": "m/s", "fluid_dt": "s",
                "max_divergence": "1/s"}


def _num(v, digits=4):
    if v is None:
        return "–"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    v = float(v)
    if math.isnan(v):
        return "–"
    return f"{v:.{digits}g}"


def _maybe_float(v):
    try:
        return float(v)
    except ValueError:
        return v


def _json_safe(a):
    return [None if not math.isfinite(float(v)) else float(v) for v in a]


def headline(run):
    """[(quantity, value, unit, definition)]: the run's headline numbers."""
    s = run.series()
    t = s["time"]
    rows = []
    try:
        ss = steady_state.analyse(run)
        t0, steady = ss["t_ss"], ss["steady"]
    except ir.Skip:
        t0, steady = (float(t[len(t) // 2]) if len(t) else 0.0), False
    w = (t >= t0) & (t > 0)
    rows.append(("steady-state start", t0, "s", "MSER-5 of grains and contacts (steady_state); "
                 + ("steady" if steady else "not steady: the window is the run's tail")))

    def slope(col):
        if col not in s or w.sum() < 2 or np.ptp(t[w]) == 0:
            return float("nan")
        return float(np.polyfit(t[w], s[col][w], 1)[0])
    rows.append(("Γ in (inserted)", slope("inserted"), "1/s", "slope of `inserted` over the window"))
    rows.append(("Γ requested", float(run.case.get("insertion", {}).get("rate", math.nan)), "1/s",
                 "insertion.rate"))
    rows.append(("Γ out (outlet)", slope("exited_outlet"), "1/s", "slope of `exited_outlet` over the window"))
    rows.append(("Γ back (inlet)", slope("exited_inlet"), "1/s", "slope of `exited_inlet` over the window"))
    for col, name in (("mean_speed_horizontal", "speed, horizontal region"),
                      ("mean_speed_vertical", "speed, vertical region")):
        v = s.get(col, np.zeros(0))
        vv = v[w] if len(v) else v
        rows.append((name, float(np.nanmean(vv)) if np.isfinite(vv).any() else float("nan"), "m/s",
                     f"time mean of `{col}` over the window"))
    dp = s.get("pressure_drop", np.zeros(0))
    dpw = dp[w] if len(dp) else dp
    rows.append(("Δp inlet to outlet", float(np.nanmean(dpw)) if np.isfinite(dpw).any() else float("nan"),
                 "Pa", "time mean of `pressure_drop` over the window"))
    wt = _wall_seconds(run)
    rows.append(("wall time", wt, "s", "the run's wall-clock time (log.txt: its \"finished\" line)"))
    rows.append(("grains in the pipe", float(np.mean(s["grains"][w])) if w.any() else float("nan"), "-",
                 "time mean of `grains` over the window"))
    try:
        frames = run.particle_frames()
        br = run.pipe.bend_range()
        if br and frames:
            fr = frames[-1]
            sg, _, _ = run.pipe.locate(fr.x) if fr.n else (np.zeros(0), None, None)
            n_el = int(((sg >= br[0]) & (sg <= br[1])).sum())
            rows.append(("grains in the elbow (end)", n_el, "-",
                         f"grains whose nearest centreline point is on the bend at t = {fr.time:g} s"))
    except ir.Skip:
        pass
    return rows


def _wall_seconds(run):
    """Seconds of the run's last "[ T s] finished" log line, else of its last log line; nan."""
    lg = os.path.join(run.path, "log.txt")
    if not os.path.exists(lg):
        return float("nan")
    t = float("nan")
    for ln in open(lg, errors="replace"):
        m = re.match(r"\[\s*([\d.]+) s\]", ln)
        if m:
            t = float(m.group(1))
    return t


def derived(run):
    """[(quantity, value, unit)] of the case: Re, d/D, h, cells per d, Stokes number, ..."""
    c = run.case
    D = run.pipe.diameter
    U = run.inlet_velocity
    rho = float(c.get("fluid", {}).get("density", 1000.0))
    mu = float(c.get("fluid", {}).get("viscosity", 1e-3))
    d = run.grain_diameter
    rho_s = float(c.get("particles", {}).get("density", 1140.0))
    cpd = c.get("grid", {}).get("cells_per_diameter")
    h = d / float(cpd) if cpd else float("nan")
    rows = [("pipe Reynolds number Re = ρ U D / μ", rho * U * D / mu, "-"),
            ("grain Reynolds number ρ U d / μ", rho * U * d / mu, "-"),
            ("Stokes number St = ρs d² U / (18 μ D)", rho_s * U * d ** 2 / (18 * mu * D), "-"),
            ("d / D", d / D, "-"), ("density ratio ρs / ρf", rho_s / rho, "-"),
            ("grid cell h", h, "m"), ("cells per grain diameter", float(cpd) if cpd else float("nan"), "-"),
            ("pipe centreline length", run.pipe.length, "m"),
            ("mean bulk residence time L / U", run.pipe.length / U if U else float("nan"), "s")]
    return rows


def check_output(run, exe):
    """The text of `ibdem check RUN/case.toml` (the program's own derived numbers), or None."""
    if not exe or not os.path.exists(exe):
        return None
    try:
        p = subprocess.run([exe, "check", os.path.join(run.path, "case.toml")], capture_output=True,
                           text=True, timeout=60)
        return (p.stdout + p.stderr).strip()
    except (OSError, subprocess.TimeoutExpired):
        return None


def wall_time(run):
    """Text lines about how the run was made: wall_time.txt, provenance.json, the log's head and
    its last progress line."""
    out = []
    for name in ("wall_time.txt",):
        p = os.path.join(run.path, name)
        if os.path.exists(p):
            out += open(p).read().strip().splitlines()
    pj = os.path.join(run.path, "provenance.json")
    if os.path.exists(pj):
        try:
            out += [f"{k}: {v}" for k, v in json.load(open(pj)).items()]
        except ValueError:
            pass
    lg = os.path.join(run.path, "log.txt")
    if os.path.exists(lg):
        lines = open(lg, errors="replace").read().splitlines()
        if lines:
            out.append("log: " + lines[0])
        tail = [ln for ln in lines if re.search(r"wall|elapsed|finished|done", ln, re.I)]
        out += ["log: " + ln for ln in tail[-3:]]
    return out


def view_data(run, max_frames=MAX_FRAMES):
    """The JSON of the 3-D view: frames (positions in units of 1e-5 m, speed and insertion time
    in 1e-3), the pipe's wire frame, the colour ranges."""
    try:
        frames = run.particle_frames()
    except ir.Skip:
        frames = []
    if len(frames) > max_frames:
        pick = np.unique(np.round(np.linspace(0, len(frames) - 1, max_frames)).astype(int))
        frames = [frames[k] for k in pick]
    S = 1e-5
    out = []
    vmax, timax = 0.0, 0.0
    for fr in frames:
        sp = fr.speed() if fr.n else np.zeros(0)
        ti = np.nan_to_num(fr.insertion_time, nan=0.0)
        vmax = max(vmax, float(np.percentile(sp, 99)) if fr.n else 0.0)
        timax = max(timax, float(ti.max()) if fr.n else 0.0)
        out.append({"t": round(float(fr.time), 6), "x": np.round(fr.x / S).astype(int).ravel().tolist(),
                    "v": np.round(sp * 1e3).astype(int).tolist(),
                    "ti": np.round(ti * 1e3).astype(int).tolist()})
    pipe = run.pipe
    lines = []
    for s in np.linspace(0.0, pipe.length, 25):
        c, t, eb, ea = pipe.section_frame(float(s))
        th = np.linspace(0, 2 * math.pi, 33)
        ring = c + pipe.radius * (np.cos(th)[:, None] * eb + np.sin(th)[:, None] * ea)
        lines.append(np.round(ring, 6).tolist())
    ss = np.linspace(0.0, pipe.length, 120)
    for th in np.linspace(0, 2 * math.pi, 9)[:-1]:
        gen = []
        for s in ss:
            c, t, eb, ea = pipe.section_frame(float(s))
            gen.append(np.round(c + pipe.radius * (math.cos(th) * eb + math.sin(th) * ea), 6).tolist())
        lines.append(gen)
    cl, _ = pipe.centreline(np.linspace(0, pipe.length, 200))
    lo, hi = cl.min(axis=0) - pipe.radius, cl.max(axis=0) + pipe.radius
    return {"frames": out, "scale": S, "pipe": lines, "centre": ((lo + hi) / 2).tolist(),
            "extent": float(np.max(hi - lo)), "radius": 0.5 * run.grain_diameter,
            "ranges": {"v": [0.0, vmax or 1.0], "ti": [0.0, timax or 1.0]}}


def _img(path):
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode("ascii")


def _table(rows, header):
    h = "".join(f"<th>{html.escape(x)}</th>" for x in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(c if isinstance(c, str) else _num(c))}</td>"
                                    for c in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{h}</tr></thead><tbody>{body}</tbody></table>"


def _csv_rows(path):
    return ir.read_csv_rows(path) if os.path.exists(path) else []


def build(run_dir, out=None, exe=None, engineering=True, wear=True, progress=True):
    """Write RUN/report.html (or out); returns its path. engineering/wear: compute those
    outputs into RUN/analysis/ when they are missing."""
    run = ir.Run(run_dir)
    out = out or os.path.join(run.path, "report.html")
    adir = os.path.join(run.path, "analysis")
    notes = []
    if engineering and not os.path.exists(os.path.join(adir, "engineering.csv")):
        from ibdem import engineering as eng
        try:
            eng.write(run, adir, progress=progress)
        except (ir.Skip, FileNotFoundError, KeyError) as e:
            notes.append(f"engineering outputs not computed: {e}")
    if wear and not os.path.exists(os.path.join(adir, "wear.csv")):
        from ibdem import wear as wr
        try:
            wr.write(run, adir, progress=progress)
        except (ir.Skip, FileNotFoundError) as e:
            notes.append(f"wall-wear map not computed: {e}")
    s = run.series()
    data = view_data(run)
    data["series"] = {k: _json_safe(v) for k, v in s.items() if v.dtype.kind == "f"}
    data["units"] = SERIES_UNITS
    title = run.case.get("title", os.path.basename(run.path))

    parts = []
    esc = html.escape
    parts.append(f"<h1>{esc(str(title))}</h1><p class='muted'>run folder <code>{esc(run.path)}</code>; "
                 f"written by <code>python3 -m ibdem report</code></p>")
    if notes:
        parts.append("<ul class='notes'>" + "".join(f"<li>{esc(n)}</li>" for n in notes) + "</ul>")
    nf = len(data["frames"])
    parts.append("<section class='top'><div class='viewer'><h2>Grains in the pipe</h2>"
                 "<canvas id='view3d' width='640' height='520'></canvas><div class='controls'>"
                 f"<input type='range' id='frame-slider' min='0' max='{max(nf - 1, 0)}' value='0'>"
                 "<button id='play'>play / pause</button> colour: <select id='colour-by'>"
                 "<option value='speed'>speed</option><option value='insertion'>insertion time</option>"
                 "</select></div><div id='frame-label'></div><div id='colour-legend' class='muted'></div>"
                 "<p class='muted'>drag to rotate, wheel to zoom; grains drawn at their radius, "
                 f"{nf} frames{' (thinned)' if nf >= MAX_FRAMES else ''}</p></div>")
    parts.append("<div class='headline'><h2>Headline numbers</h2>" +
                 _table([(q, v, u, d) for q, v, u, d in headline(run)],
                        ["quantity", "value", "unit", "definition"]) + "</div></section>")
    # case
    c = run.case
    keys = [("mode", c.get("coupling", {}).get("mode")), ("U (m/s)", run.inlet_velocity),
            ("Γ requested (1/s)", c.get("insertion", {}).get("rate")),
            ("D (m)", run.pipe.diameter), ("d (m)", run.grain_diameter),
            ("ρs (kg/m³)", c.get("particles", {}).get("density")),
            ("friction", c.get("particles", {}).get("friction")),
            ("fluid step (s)", c.get("time", {}).get("fluid_step")),
            ("end (s)", c.get("time", {}).get("end")),
            ("output every (s)", c.get("output", {}).get("every"))]
    parts.append("<h2>Case</h2>" + _table([(k, v if isinstance(v, str) else v) for k, v in keys],
                                           ["key", "value"]))
    parts.append("<h3>Derived numbers</h3>" + _table(derived(run), ["quantity", "value", "unit"]))
    chk = check_output(run, exe)
    if chk:
        parts.append(f"<details><summary><code>ibdem check</code> output</summary><pre>{esc(chk)}</pre></details>")
    parts.append("<details><summary>the resolved case.toml</summary><pre>" +
                 esc(open(os.path.join(run.path, "case.toml")).read()) + "</pre></details>")
    wt = wall_time(run)
    parts.append("<h2>Wall time and provenance</h2>" +
                 ("<pre>" + esc("\n".join(wt)) + "</pre>" if wt else "<p>not recorded</p>"))
    # engineering
    eng_rows = _csv_rows(os.path.join(adir, "engineering.csv"))
    if eng_rows:
        from ibdem import engineering as eng
        show = ["section", "holdup", "u_grain", "u_liquid", "slip_ratio", "dpdl_mixture",
                "dpdl_water", "excess", "i_mixture", "weight_gradient", "water_reference"]
        idx = [eng.COLUMNS.index(k) for k in show]
        rows = [[r[i] if k in ("section", "water_reference") else float(r[i]) for i, k in zip(idx, show)]
                for r in eng_rows]
        hdr = [f"{k} ({eng.UNITS[k]})" if k in eng.UNITS else k for k in show]
        parts.append("<h2>Engineering outputs</h2><p>Per section (docs/engineering.md): solids "
                     "holdup, mean axial grain and liquid velocities, slip ratio, hydraulic "
                     "gradient with grains and of the water alone, its excess; window "
                     f"{esc(eng_rows[0][eng.COLUMNS.index('window')])}.</p>" + _table(rows, hdr))
        parts.append("<details><summary>definitions and units</summary>" +
                     _table([(k, eng.UNITS.get(k, "-"), d) for k, d in eng.DEFINITIONS.items()],
                            ["column", "unit", "definition"]) + "</details>")
        png = os.path.join(adir, "engineering.png")
        if os.path.exists(png):
            parts.append(f"<figure><img src='{_img(png)}' alt='engineering'><figcaption>holdup per "
                         "section against time; hydraulic gradient; slip ratio</figcaption></figure>")
    wsum = _csv_rows(os.path.join(adir, "wear_summary.csv"))
    if wsum:
        parts.append("<h3>Wall-wear map</h3>" + _table([(r[0], _maybe_float(r[1]), r[2], r[3]) for r in wsum],
                                                       ["quantity", "value", "unit", "definition"]))
        png = os.path.join(adir, "wear.png")
        if os.path.exists(png):
            parts.append(f"<figure><img src='{_img(png)}' alt='wear'><figcaption>shear work and impact "
                         "energy per wall area, unrolled over the bend (RUN/analysis/wear.vtp: the "
                         "surface for ParaView)</figcaption></figure>")
    # time series
    parts.append("<h2>Time series (series.csv)</h2><div class='controls'>column: "
                 "<select id='series-y'></select> <span id='series-readout' class='muted'></span></div>"
                 "<canvas id='series' width='1000' height='320'></canvas>")
    # analysis figures
    index = {r[0]: r for r in _csv_rows(os.path.join(adir, "index.csv"))}
    pngs = sorted(p for p in glob.glob(os.path.join(adir, "*.png"))
                  if os.path.basename(p) not in ("engineering.png", "wear.png"))
    parts.append("<h2>Analysis figures (RUN/analysis/)</h2>")
    if not pngs:
        parts.append("<p>none: run <code>python3 -m ibdem analyze RUN</code> first.</p>")
    for p in pngs:
        name = os.path.splitext(os.path.basename(p))[0]
        st = index.get(name)
        cap = f"{name}" + (f" ({st[1]}, {st[2]} s)" if st else "")
        parts.append(f"<figure><img src='{_img(p)}' alt='{esc(name)}'><figcaption>{esc(cap)}</figcaption></figure>")
    summ = _csv_rows(os.path.join(adir, "summary.csv"))
    if summ:
        parts.append("<details><summary>every scalar result (analysis/summary.csv)</summary>" +
                     _table([tuple(r[:4]) for r in summ], ["analysis", "quantity", "value", "unit"]) +
                     "</details>")

    css = open(os.path.join(ASSETS, "report.css")).read()
    js = open(os.path.join(ASSETS, "report.js")).read()
    blob = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    page = ("<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
            f"<title>{esc(str(title))}: ibdem report</title><style>{css}</style></head>"
            "<body data-status='loading'>" + "".join(parts) +
            f"<script type='application/json' id='ibdem-data'>{blob}</script>"
            f"<script>{js}</script></body></html>\n")
    with open(out + ".tmp", "w") as f:
        f.write(page)
    os.replace(out + ".tmp", out)
    return out
