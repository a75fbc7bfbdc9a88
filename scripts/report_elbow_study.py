#!/usr/bin/python3
"""The report of the paper's elbow study: docs/elbow-study.md, ibdem's results beside those of
Schnorr Filho, Lima & Franklin, Powder Technol. 395 (2022) 811-821 (§4: Table 3, Figs. 8-14).

    /usr/bin/python3 scripts/report_elbow_study.py [--runs runs/paper] [--doc docs/elbow-study.md]
                                                   [--finished-only]
    /usr/bin/python3 scripts/report_elbow_study.py --stored   # from docs/elbow-study/runs/ alone

--stored (scripts/regenerate_docs.sh): no run folders; the report is written from the small
tables this script keeps of every finished run in docs/elbow-study/runs/ (case.toml,
wall_time.txt, series.csv, exits.csv, summary.csv, settled.csv or elbow_grains_end.txt,
provenance.json where the run wrote one; study/: the mitigation CSVs). gamma_max.py is run again
on the stored runs (it needs only case.toml, series.csv and exits.csv; its CSVs go to a scratch
folder, the stored study/ tables are left as they are); mitigation.py needs the
particle outputs, so its stored CSVs are used; the PNGs of the run analyses and mitigation.png
are kept as they are (they are not regenerated from the stored tables).

Called at the end of `bash validation/elbow_study/run_study.sh`. Reads DIR (--runs) holding run
folders named like the case stems of cases/paper/ (case_I ... case_IX, gamma_max_U0.04 ...
gamma_max_U0.14, mitigation). A run is *finished* when RUN/wall_time.txt exists (run_study.sh
writes it after the run; lines `key = value`: wall_time_s, restarted, threads, finished,
machine), *unfinished* when it has a series.csv but no wall_time.txt (stopped or still
running; its last output time is given) and *not run* otherwise. The analyses of a finished run
are RUN/analysis/ (scripts/analysis/analyze_run.py: summary.csv with rows analysis, quantity,
value, unit, definition; index.csv; one PNG per analysis).

It then
  - runs scripts/analysis/gamma_max.py on the Gamma_max runs present (finished and, unless
    --finished-only, unfinished ones, marked so) into DIR/study/gamma_max/, and
    scripts/analysis/mitigation.py on the mitigation run into DIR/study/mitigation/ (an
    unfinished run gives the events it reached and "not reached" rows for the others);
  - copies the PNGs it embeds into the folder next to the document named like it
    (docs/elbow-study/; the folder belongs to the report: PNGs it did not write this time are
    removed);
  - writes the Markdown document: (1) Table 3 beside ibdem's region speeds, (2) Gamma_max and its
    linear fit beside the paper's saturated rates (Fig. 8), (3) the mitigation events beside
    +30/+70/+170 %, (4) the figures of cases II, V and VIII with the paper's figure numbers,
    (5) the wall time of every run, (6) the command that regenerates it, and what is missing.

The paper's numbers below (PAPER_TABLE3, the mitigation rises, the Gamma_max text) are copied from
the paper's text (the accepted manuscript, shared/paper/schnorr-filho-2022-elbow-cfd-dem.tex beside the checkout:
Table 3 `table:data`, §4 and the Conclusions); every ibdem number is read from the run outputs.
"""
import argparse
import csv
import glob
import math
import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ANALYSIS = os.path.join(ROOT, "scripts", "analysis")
sys.path.insert(0, ANALYSIS)
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import docs_gen as dg  # noqa: E402

# Schnorr Filho, Lima & Franklin, Powder Technol. 395 (2022) 811-821, Table 3: case, mean water
# velocity U (m/s), pipe Reynolds number, insertion rate Gamma (particles/s), flow state, the
# magnitude of the particle average velocities (m/s) in the horizontal section (1.5-2.5 D from the
# inlet) and in the vertical section (3-4 D from the outlet).
PAPER_TABLE3 = [
    ("I", 0.06, 1524, 109, "saturated", 0.0547, 0.0526),
    ("II", 0.06, 1524, 50, "half-saturated", 0.0307, 0.0440),
    ("III", 0.06, 1524, 26, "quarter-saturated", 0.0169, 0.0348),
    ("IV", 0.08, 2032, 144, "saturated", 0.0756, 0.0720),
    ("V", 0.08, 2032, 66, "half-saturated", 0.0436, 0.0561),
    ("VI", 0.08, 2032, 37, "quarter-saturated", 0.0272, 0.0457),
    ("VII", 0.10, 2540, 176, "saturated", 0.0968, 0.0920),
    ("VIII", 0.10, 2540, 79, "half-saturated", 0.0623, 0.0739),
    ("IX", 0.10, 2540, 46, "quarter-saturated", 0.0400, 0.0556),
]
GAMMA_MAX_RUNS = ["gamma_max_U0.04", "gamma_max_U0.05", "gamma_max_U0.06", "gamma_max_U0.08",
                  "gamma_max_U0.10", "gamma_max_U0.12", "gamma_max_U0.14"]
# The figures: analysis PNG, the cases shown, the figure number in the journal numbering that
# docs/analysis.md uses, the number in the accepted manuscript (shared/paper/), what the
# paper's figure shows (its caption, shortened).
FIGURES = [
    ("snapshots", ["II"], "Fig. 9", "Fig. 9",
     "snapshots of particle positions for Case II (lateral view) every 1 s, coloured by "
     "insertion second (blue, green, yellow, orange, red for 0-5 s, white after)"),
    ("void_fraction", ["II", "V", "VIII"], "Figs. 10a, 13b", "Figs. 10, 14b",
     "time-averaged void fraction in the plane y = 0 for cases II, V, VIII (liquid 1, solid 0), "
     "and at pipe cross-sections for case II"),
    ("force_network", ["II"], "Fig. 10b", "Fig. 11",
     "snapshots of the network of contact forces for Case II every 1 s (N)"),
    ("trajectories", ["II", "V", "VIII"], "Fig. 11", "Fig. 12",
     "initial and final positions of the marked particles inserted in t <= 5 s, by inlet "
     "quadrant, for cases II, V, VIII"),
    ("fluid_velocity", ["II", "V", "VIII"], "Figs. 12, 13a", "Figs. 13, 14a",
     "time-averaged liquid velocity in the plane y = 0 for cases II, V, VIII, and its magnitude "
     "at pipe cross-sections for case II"),
    ("settled", ["II"], "§4 (text)", "§4 (text)",
     "the settled, crystal-like lattice in the elbow (described in the text, no figure)"),
    ("steady_state", ["II"], "Supplementary Material", "Supplementary Material",
     "the number of particles in the tube and of contacts against time"),
]


# --- reading the run folders -----------------------------------------------------------------
def read_kv(path):
    """`key = value` lines as a dict (wall_time.txt)."""
    out = {}
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                if "=" in line:
                    k, v = line.split("=", 1)
                    out[k.strip()] = v.strip()
    return out


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def last_time(run_dir):
    """The last complete output time of series.csv, or None."""
    p = os.path.join(run_dir, "series.csv")
    if not os.path.exists(p):
        return None
    t = None
    with open(p, newline="") as f:
        r = csv.reader(f)
        header = next(r, None)
        for row in r:
            if header and len(row) == len(header):
                try:
                    t = float(row[0])
                except ValueError:
                    pass
    return t


class RunInfo:
    def __init__(self, runs, name):
        self.name = name
        self.path = os.path.join(runs, name)
        self.wall = read_kv(os.path.join(self.path, "wall_time.txt"))
        self.t_last = last_time(self.path) if os.path.isdir(self.path) else None
        self.finished = bool(self.wall)
        self.present = self.finished or self.t_last is not None
        self.summary = {}
        sp = os.path.join(self.path, "analysis", "summary.csv")
        if not os.path.exists(sp):  # a stored run (docs/elbow-study/runs/NAME/summary.csv)
            sp = os.path.join(self.path, "summary.csv")
        for r in read_rows(sp):
            self.summary[(r["analysis"], r["quantity"])] = r["value"]
        self.index = {r["analysis"]: r for r in read_rows(
            os.path.join(self.path, "analysis", "index.csv"))}

    @property
    def state(self):
        if self.finished:
            return "finished"
        if self.present:
            return f"unfinished (last output t = {fmt(self.t_last, 3)} s)"
        return "not run"

    def value(self, analysis, quantity):
        v = self.summary.get((analysis, quantity))
        try:
            return float(v)
        except (TypeError, ValueError):
            return math.nan

    def grains_elbow_end(self):
        """Grains in the elbow at the last frame: settled.csv's last row (RUN/analysis/ or the
        stored copy), else the stored elbow_grains_end.txt; nan if neither."""
        for p in (os.path.join(self.path, "analysis", "settled.csv"),
                  os.path.join(self.path, "settled.csv")):
            rows_ = read_rows(p)
            if rows_:
                return float(rows_[-1]["grains_elbow"])
        v = read_kv(os.path.join(self.path, "elbow_grains_end.txt")).get("grains_elbow")
        return float(v) if v else math.nan

    def png(self, analysis):
        p = os.path.join(self.path, "analysis", analysis + ".png")
        return p if os.path.exists(p) else None


def fmt(v, digits=4):
    """A number for a table: `digits` significant digits, '–' for nan/None."""
    try:
        v = float(v)
    except (TypeError, ValueError):
        return str(v) if v not in (None, "") else "–"
    if math.isnan(v):
        return "–"
    return f"{v:.{digits}g}"


def cell(text):
    """Text for a Markdown table cell (a '|' would end the cell)."""
    return str(text).replace("|", "\\|")


def pm(v, e, digits=4):
    s = fmt(v, digits)
    return s if s == "–" or fmt(e) == "–" else f"{s} ± {fmt(e, 2)}"


# --- the analyses run here -------------------------------------------------------------------
def run_script(args):
    print("+", " ".join(args))
    p = subprocess.run([sys.executable] + args, capture_output=True, text=True)
    if p.returncode:
        print(p.stdout, p.stderr, sep="\n")
    return p


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default=os.path.join(ROOT, "runs", "paper"),
                    help="folder of the study's run folders (default runs/paper)")
    ap.add_argument("--doc", default=os.path.join(ROOT, "docs", "elbow-study.md"),
                    help="the Markdown document to write (default docs/elbow-study.md)")
    ap.add_argument("--finished-only", action="store_true",
                    help="leave unfinished Gamma_max and mitigation runs out")
    ap.add_argument("--stored", action="store_true",
                    help="write the report from the stored tables in the document's folder "
                    "(DOC without .md)/runs/ alone, no run folders (module doc)")
    args = ap.parse_args()
    doc = os.path.abspath(args.doc)
    fig_dir = os.path.splitext(doc)[0]
    stored = args.stored
    runs = os.path.join(fig_dir, "runs") if stored else os.path.abspath(args.runs)
    study = os.path.join(runs, "study")
    if stored:  # the derived tables of gamma_max.py go to a scratch folder, then to runs/study
        import tempfile
        scratch = tempfile.mkdtemp(prefix="report_elbow_study.")
    os.makedirs(fig_dir, exist_ok=True)
    os.makedirs(study, exist_ok=True)
    rel_fig = os.path.basename(fig_dir)
    written = set()

    def embed(src, name):
        """Copy src into the figure folder as name (a stored report: the figure kept there as it
        is); the Markdown image line."""
        if src:
            shutil.copyfile(src, os.path.join(fig_dir, name))
        written.add(name)
        return f"![{name}]({rel_fig}/{name})"

    cases = {c[0]: RunInfo(runs, f"case_{c[0]}") for c in PAPER_TABLE3}
    gms = [RunInfo(runs, n) for n in GAMMA_MAX_RUNS]
    mit = RunInfo(runs, "mitigation")
    md = []
    w = md.append
    rel_runs = (os.path.relpath(runs, ROOT) if (runs + os.sep).startswith(ROOT + os.sep)
                else runs)
    if stored:  # relative to the checkout the document is in (docs/elbow-study/runs)
        rel_runs = os.path.relpath(runs, os.path.dirname(os.path.dirname(doc)))
    all_runs = list(cases.values()) + gms + [mit]
    dates = sorted(r.wall["finished"] for r in all_runs if r.wall.get("finished"))
    when = (f"the runs finished {dates[0][:10]}" + (f" to {dates[-1][:10]}"
                                                     if dates[-1][:10] != dates[0][:10] else "")
            if dates else "finishing dates not recorded")
    w("# The paper's elbow study: ibdem beside the paper\n")
    w("Schnorr Filho, Lima & Franklin, *Resolved CFD-DEM simulations of the hydraulic conveying "
      "of coarse grains through a very-narrow elbow*, Powder Technology 395 (2022) 811–821, §4: "
      "Table 3, Figs. 8–14. **Generated** — do not edit by hand — by "
      + ("`scripts/report_elbow_study.py --stored` (run by `scripts/regenerate_docs.sh`) from "
         f"the stored tables of the finished runs in `{rel_runs}/`"
         if stored else f"`scripts/report_elbow_study.py --runs {rel_runs}` from the run folders "
         f"in `{rel_runs}/`")
      + f" ({when}; each run's program, machine and threads in §5; case files in "
      "`cases/paper/`, analyses in docs/analysis.md). Every ibdem number below is read from "
      "those run outputs; the paper's numbers are from its text.\n")
    n_fin = sum(r.finished for r in all_runs)
    n_unf = sum(r.present and not r.finished for r in all_runs)
    w(f"**State**: {n_fin} of {len(all_runs)} runs finished, {n_unf} unfinished, "
      f"{len(all_runs) - n_fin - n_unf} not run.\n")
    missing = []
    missing_cases = set()  # cases already listed as missing as a whole

    # (1) Table 3 ------------------------------------------------------------------------------
    w("## 1. Mean grain speeds in the horizontal and vertical regions (paper Table 3)\n")
    w("Paper: \"the magnitude of particle average velocities ... computed over all grains "
      "crossing those regions during the entire simulation time\" (horizontal region 1.5–2.5 D "
      "from the inlet, vertical region 3–4 D from the outlet). ibdem (region_speeds, "
      "docs/analysis.md): *sample* = mean |v| over every (grain, output) pair in the region "
      "over the whole run; *crossing* = mean over crossings of each crossing's mean |v|. "
      "Γ inserted = grains inserted / simulated time (series.csv). Steady: steady_state's "
      "MSER-5 test (1 = a steady state was reached, with its start t_ss).\n")
    w("| case | U (m/s) | Γ (1/s) | state | paper horiz. | ibdem horiz. sample | ibdem horiz. "
      "crossing | paper vert. | ibdem vert. sample | ibdem vert. crossing | paper vert./horiz. | "
      "ibdem vert./horiz. (sample) | Γ inserted (1/s) | steady (t_ss s) | run |")
    w("|" + "---|" * 15)
    for case, u, re_, g, st, ph, pv in PAPER_TABLE3:
        r = cases[case]
        if r.summary:
            h = r.value("region_speeds", "horizontal_sample_mean")
            v = r.value("region_speeds", "vertical_sample_mean")
            hc = r.value("region_speeds", "horizontal_crossing_mean")
            vc = r.value("region_speeds", "vertical_crossing_mean")
            ratio = v / h if h > 0 else math.nan
            ins = inserted_rate(r.path)
            steady = r.value("steady_state", "steady")
            tss = r.value("steady_state", "t_steady_start")
            sd = ("–" if math.isnan(steady) else
                  f"yes ({fmt(tss, 3)})" if steady == 1 else "no")
            cells = [fmt(h), fmt(hc), fmt(v), fmt(vc), fmt(ratio, 3), fmt(ins, 4), sd]
            state = r.state
        else:
            cells = ["–"] * 7
            state = r.state if not r.finished else "finished, no analysis/summary.csv"
            if r.present and not r.finished:
                state += ", not analysed"
            missing.append(f"case_{case}: {state}")
            missing_cases.add(case)
        w(f"| {case} | {u:.2f} | {g} | {st} | {ph} | {cells[0]} | {cells[1]} | {pv} | {cells[2]} | "
          f"{cells[3]} | {pv / ph:.3g} | {cells[4]} | {cells[5]} | {cells[6]} | {state} |")
    w("")

    # (1b) the elbow bed at the end of each case ----------------------------------------------------
    w("### The grains in the elbow at the end of each case (paper §4: the settled lattice)\n")
    w("Paper: for the smaller velocities and rates \"a large number of particles settles in the "
      "elbow region, forming a crystal-like lattice that persists in time\". ibdem (settled, "
      "docs/analysis.md), last frame (t = 10 s): grains in the elbow (the bend ± 0.5 D of arc "
      "length); settled = |v| < 0.005 m/s for 0.5 s; the speed and the order q6 (FCC 0.575, HCP "
      "0.485; crystal-like: ≥ 6 neighbours within 1.2 d and q6 ≥ 0.45) of *all* elbow grains; "
      "grains inserted in t ≤ 5 s still in the bend (trajectories); over the last 3 s, the "
      "fraction of the elbow's grains still in it at the end and their median drift along the "
      "pipe (a resting lattice: 1 and 0), and the roll ratio, median of ‖ω‖ r / ‖v‖ (1 "
      "rolling, 0 sliding).\n")
    w("| case | grains in the elbow | settled | median speed (m/s) | 10th pct (m/s) | mean q6 | "
      "crystal-like fraction | grains of t ≤ 5 s in the bend | kept over 3 s | drift (m/s) | "
      "roll ratio ωr/v |")
    w("|" + "---|" * 11)
    for case, *_ in PAPER_TABLE3:
        r = cases[case]
        if not r.summary:
            continue
        g = lambda q: r.value("settled", q)  # noqa: E731
        n_el = r.grains_elbow_end()
        w(f"| {case} | {fmt(n_el, 4)} | {fmt(g('settled_elbow_end'), 4)} | "
          f"{fmt(g('elbow_speed_median_end'), 3)} | {fmt(g('elbow_speed_p10_end'), 3)} | "
          f"{fmt(g('elbow_mean_q6_end'), 3)} | {fmt(g('elbow_fraction_crystal_end'), 3)} | "
          f"{fmt(r.value('trajectories', 'marked_in_bend'), 4)} | "
          f"{fmt(g('elbow_kept_fraction'), 2)} | {fmt(g('elbow_drift_speed_median'), 2)} | "
          f"{fmt(g('elbow_roll_ratio_median_end'), 2)} |")
    w("")

    # (2) Gamma_max ------------------------------------------------------------------------------
    w("## 2. The largest rate the water carries, Γmax (paper Fig. 8)\n")
    w("Paper: the saturated rates of Table 3, 109, 144 and 176 /s at U = 0.06, 0.08 and "
      "0.10 m/s, and \"other four simulations\" at velocities the text does not give; \"a "
      "roughly linear dependency of Γmax on U\" — no fit coefficients are stated, so the "
      "paper's line below is gamma_max.py's least-squares fit of the three Table 3 values. "
      "ibdem: the Γmax runs (`cases/paper/gamma_max_U*.toml`, 1000 /s requested), analysed by "
      "`scripts/analysis/gamma_max.py` (steady window: MSER-5 on the insertion rate, the "
      "outlet rate and the grain count; ± = standard error of 5 batch means; docs/analysis.md)."
      "\n")
    use = [r for r in gms if r.finished or (r.present and not args.finished_only)]
    gm_out = os.path.join(scratch if stored else study, "gamma_max")
    for r in gms:
        if r not in use:
            missing.append(f"{r.name}: {r.state}" + (" (left out: --finished-only)"
                                                       if r.present else ""))
    gm_rows, gm_fit = [], []
    if use:
        os.makedirs(gm_out, exist_ok=True)
        p = run_script([os.path.join(ANALYSIS, "gamma_max.py")] + [r.path for r in use]
                       + ["--out", gm_out])
        gm_rows = read_rows(os.path.join(gm_out, "gamma_max.csv"))
        gm_fit = read_rows(os.path.join(gm_out, "gamma_max_fit.csv"))
        if p.returncode:
            w(f"gamma_max.py failed (exit {p.returncode}); see its output.\n")
    for r in use:
        if not r.finished:
            missing.append(f"{r.name}: {r.state}; its partial outputs are used above")
    if gm_rows:
        state = {r.name: r.state for r in gms}
        w("| run | U (m/s) | window (s) | steady | Γ inserted (1/s) | Γ through outlet (1/s) | "
          "Γ back out of inlet (1/s) | grains in pipe | run state |")
        w("|" + "---|" * 9)
        for r in gm_rows:
            w(f"| {r['run']} | {float(r['U']):.2f} | {fmt(r['t_start'], 3)}–{fmt(r['t_end'], 3)} | "
              f"{r['steady']} | {pm(r['inserted_rate'], r['inserted_rate_err'])} | "
              f"{pm(r['outlet_rate'], r['outlet_rate_err'])} | "
              f"{pm(r['inlet_exit_rate'], r['inlet_exit_rate_err'])} | "
              f"{fmt(r['grains_mean'], 4)} | {state.get(r['run'], '?')} |")
        w("")
        if not all(r["steady"] == "1" for r in gm_rows):
            w("steady = 0: the run did not reach a steady state (too short, or no grain through "
              "the outlet yet); its rates are those of the last part of the run and are not "
              "Γmax.\n")
    elif use:
        w("**gamma_max.py gave no result** for the Γmax runs present (see its output).\n")
    else:
        w("**No Γmax run** in the run folder: nothing to compare.\n")
    if gm_fit:
        lin = {f["quantity"]: f for f in gm_fit if f["model"] == "a U + b" and fmt(f["a"]) != "–"}
        hs, ha = lin.get("inserted_steady"), lin.get("inserted")
        if hs:
            steady_u = ", ".join(f"{float(r['U']):.2f}" for r in gm_rows
                                 if r["steady"] == "1" and float(r["outlet_rate"]) > 0)
            line = (f"**Headline: Γmax = {float(hs['a']):.0f} U + {float(hs['b']):.1f} /s** "
                    f"(U in m/s; least squares over the {hs['points']} steady runs, U = "
                    f"{steady_u} m/s; R² {float(hs['r2']):.4f})")
            if ha and ha["points"] != hs["points"]:
                line += (f". Over all {ha['points']} runs that carry grains through the outlet, "
                         f"the unsteady ones included: {float(ha['a']):.0f} U + "
                         f"{float(ha['b']):.1f} /s (slope "
                         f"{100 * (float(ha['a']) / float(hs['a']) - 1):+.1f} %, intercept "
                         f"{float(ha['b']) - float(hs['b']):+.1f} /s against the headline); the "
                         "runs that are not steady give the rates of a transient, not Γmax, so "
                         "that fit is not the result")
            pt = lin.get("paper_table3")
            if pt:
                line += (f". The paper's three Table 3 points: {float(pt['a']):.0f} U + "
                         f"{float(pt['b']):.1f} /s")
            w(line + ".\n")
        w("Least-squares fits Γmax = a U + b and Γmax = a U (R² about the mean of Γ for both; "
          "inserted_steady: the inserted rate of the steady runs, the headline; inserted and "
          "net: every run with outlet exits, steady or not; outlet: the outlet rate of the "
          "steady runs):\n")
        w("| rate fitted | model | a (1/m) | b (1/s) | R² | points | note |")
        w("|---|---|---|---|---|---|---|")
        for f in gm_fit:
            q = {"paper_table3": "**paper**, Table 3 saturated rates",
                 "inserted_steady": "**inserted_steady** (headline)"}.get(f["quantity"],
                                                                          f["quantity"])
            w(f"| {q} | {f['model']} | {fmt(f['a'])} | {fmt(f['b'])} | {fmt(f['r2'])} | "
              f"{f['points']} | {f['message']} |")
        w("")
    if os.path.exists(os.path.join(gm_out, "gamma_max.png")) and gm_rows:
        w(embed(os.path.join(gm_out, "gamma_max.png"), "gamma_max.png") + "\n")

    # (3) mitigation -----------------------------------------------------------------------------
    w("## 3. Breaking up the settled lattice by raising U (paper Fig. 14)\n")
    w("Paper (§4, Conclusions): Case II for 10 s, then U + 0.01 m/s every second to 0.16 m/s; "
      "\"an increase of roughly 30% in the liquid velocity is capable of entraining gradually "
      "grains from the settled structure, an increase of 70% keeps that structure slipping over "
      "the wall, and an increase of 170% destroys the structure\" (at U = 0.08, 0.10 and "
      "0.16 m/s). ibdem: `scripts/analysis/mitigation.py` on the run of "
      "`cases/paper/mitigation.toml` with its default thresholds (docs/analysis.md): the "
      "lattice = the grains settled in the elbow at t = 10 s. The bed_ events take the elbow "
      "bed as it is, settled or not, against its means over the second before t = 10 s, each "
      "condition held for 0.5 s (definitions in the script's doc); they were added on "
      "2026-12-18 after the threshold-free table below was known, with the same thresholds "
      "(10 %, 0.01 m/s, 20 %) as the settled-lattice events, none chosen for them.\n")
    mit_out = os.path.join(study, "mitigation")
    events = []
    if stored and mit.finished:
        mit_out = study  # the stored CSVs of mitigation.py (it needs the particle outputs)
        events = read_rows(os.path.join(mit_out, "mitigation_events.csv"))
        w(f"Run: `{rel_runs}/mitigation`, {mit.state}; events from the stored "
          f"`{rel_runs}/study/mitigation_events.csv` (mitigation.py needs the particle outputs, "
          "which are not stored).\n")
    elif mit.present and (mit.finished or not args.finished_only):
        os.makedirs(mit_out, exist_ok=True)
        p = run_script([os.path.join(ANALYSIS, "mitigation.py"), mit.path, "--out", mit_out])
        events = read_rows(os.path.join(mit_out, "mitigation_events.csv"))
        if p.returncode:
            w(f"mitigation.py failed (exit {p.returncode}); see its output.\n")
        w(f"Run: `{rel_runs}/mitigation`, {mit.state}.\n")
        if not mit.finished:
            missing.append(f"mitigation: {mit.state}; its partial outputs are used above")
    else:
        missing.append(f"mitigation: {mit.state}")
        w(f"**Mitigation run: {mit.state}** — no events.\n")
    if events:
        w("| event | definition | threshold | ibdem t (s) | ibdem U (m/s) | ibdem rise | paper U "
          "(m/s) | paper rise | status |")
        w("|" + "---|" * 9)
        for e in events:
            rise = fmt(e["rise_percent"], 3)
            w(f"| {e['event']} | {cell(e['description'])} | {e['threshold']} | {fmt(e['t'])} | "
              f"{fmt(e['U'], 3)} | {rise + ' %' if rise != '–' else '–'} | {e['paper_U']} | "
              f"+{fmt(e['paper_rise_percent'], 3)} % | {e['status']} |")
        w("")
    # Threshold-free view of the same run: the elbow's population per 1-s step of U.
    mrows = read_rows(os.path.join(mit_out, "mitigation.csv")) if events else []
    if mrows:
        w("The elbow's grains during each 1-s step of U (threshold-free; from mitigation.csv: "
          "means over the outputs in each second; elbow = the bend ± 0.5 D of arc length; speed "
          "= mean |v| of the grains in the elbow):\n")
        w("| t (s) | U (m/s) | rise | grains in the elbow | their mean speed (m/s) | contacts | "
          "grains in the pipe |")
        w("|" + "---|" * 7)
        t_all = [float(r["time"]) for r in mrows]
        for t0 in range(9, int(max(t_all)) + 1):
            sel = [r for r in mrows if t0 < float(r["time"]) <= t0 + 1 + 1e-9]
            if not sel:
                continue
            mean = lambda k: sum(float(r[k]) for r in sel) / len(sel)  # noqa: E731
            u = mean("U")
            u0 = float(mrows[0]["U"])
            w(f"| {t0}–{t0 + 1} | {fmt(u, 3)} | {100 * (u / u0 - 1):+.0f} % | "
              f"{fmt(mean('grains_elbow'), 4)} | {fmt(mean('mean_speed_elbow'), 3)} | "
              f"{fmt(mean('contacts'), 4)} | {fmt(mean('grains'), 4)} |")
        w("")
    if events and stored and os.path.exists(os.path.join(fig_dir, "mitigation.png")):
        w(embed(None, "mitigation.png") + "\n")
    elif events and os.path.exists(os.path.join(mit_out, "mitigation.png")):
        w(embed(os.path.join(mit_out, "mitigation.png"), "mitigation.png") + "\n")

    # The bed under grid refinement (validation/elbow_study/bed_resolution.sh writes its table
    # into the figure folder; included here when present).
    bed = os.path.join(fig_dir, "bed_resolution.md")
    if os.path.exists(bed):
        w("### The elbow bed under grid refinement\n")
        with open(bed) as f:
            text = f.read().split("\n", 1)[1].strip("\n")  # without its title
        for line in text.splitlines():
            if line.startswith("## "):  # its sections under this one
                line = "#### " + line[3:]
            w(line.replace("](bed_resolution.png)", f"]({rel_fig}/bed_resolution.png)"))
        written.add("bed_resolution.png")  # kept by the clean-up of stale figures below
        w("")
    # (4) figures --------------------------------------------------------------------------------
    w("## 4. Figures\n")
    w("Figure numbers: the journal's as used in docs/analysis.md, and the accepted manuscript's "
      "(`shared/paper/`), which numbers them differently after Fig. 9. Each PNG is the "
      "analysis of that run folder (`RUN/analysis/<analysis>.png`), copied here.\n")
    for analysis, cs, fig, fig_ms, caption in FIGURES:
        w(f"### {fig}" + (f" (manuscript {fig_ms})" if fig_ms != fig else "")
          + f": {analysis}\n")
        w(f"Paper: {caption}.\n")
        for c in cs:
            r = cases[c]
            src = r.png(analysis)
            kept = f"case_{c}_{analysis}.png"
            if stored and os.path.exists(os.path.join(fig_dir, kept)):
                w(f"Case {c}:\n")
                w(embed(None, kept) + "\n")
            elif src:
                w(f"Case {c}:\n")
                w(embed(src, f"case_{c}_{analysis}.png") + "\n")
            else:
                why = r.state
                st = r.index.get(analysis)
                if st and st["status"] != "ok":
                    why = f"analysis {st['status']}: {st['message']}"
                elif r.finished:
                    why = "finished, but no analysis PNG"
                w(f"Case {c}: *missing ({why})*.\n")
                if c not in missing_cases:
                    missing.append(f"case_{c} {analysis}.png: {why}")
    # (5) wall times -----------------------------------------------------------------------------
    w("## 5. Wall times\n")
    w("From each run's `wall_time.txt` (written by run_study.sh: the seconds of the call that "
      "finished the run; restarted = yes: that call continued an earlier one, whose time is not "
      "included).\n")
    w("Provenance (program, machine, threads, date) from the run's provenance.json where it "
      "wrote one, else from its wall_time.txt and log.txt; \"not recorded\" where neither "
      "says.\n")
    w("| run | state | simulated (s) | wall time (s) | wall time (h) | restarted | "
      + dg.PROVENANCE_HEADER[2:])
    w("|" + "---|" * 10)
    for r in all_runs:
        ws = r.wall.get("wall_time_s")
        try:
            wh = f"{float(ws) / 3600:.2f}"
        except (TypeError, ValueError):
            wh = "–"
        prov = dg.provenance_cells(dg.provenance(r.path)) if r.present else "– | – | – | –"
        w(f"| {r.name} | {r.state} | {fmt(r.t_last, 4)} | {ws or '–'} | {wh} | "
          f"{cell(r.wall.get('restarted', '–'))} | {prov} |")
    w("")

    # (6) regenerate, missing ---------------------------------------------------------------------
    w("## 6. Regenerating this page\n")
    w("```sh\nbash validation/elbow_study/run_study.sh            # runs what is missing "
      "(continues stopped runs), analyses, then this report\n"
      "bash validation/elbow_study/run_study.sh --jobs 2 case_II mitigation   # some runs, "
      "2 at a time\n"
      "/usr/bin/python3 scripts/report_elbow_study.py --runs runs/paper   # the report "
      "alone, from the run folders\n"
      "/usr/bin/python3 scripts/report_elbow_study.py --stored   # from the stored tables "
      "alone (scripts/regenerate_docs.sh)\n```\n")
    # archive: the small tables of every finished run (run folders are not kept in git)
    arch = os.path.join(fig_dir, "runs")
    archived = []
    for r in all_runs:
        if not r.finished:
            continue
        archived.append(r.name)
        if stored:  # the archive is the source
            continue
        dst = os.path.join(arch, r.name)
        os.makedirs(dst, exist_ok=True)
        for f in ("case.toml", "wall_time.txt", "series.csv", "exits.csv", "provenance.json",
                  os.path.join("analysis", "summary.csv"),
                  os.path.join("analysis", "settled.csv")):
            if os.path.isfile(os.path.join(r.path, f)):
                shutil.copyfile(os.path.join(r.path, f),
                                os.path.join(dst, os.path.basename(f)))
    # (a stored report writes nothing into the archive it reads: gamma_max.py's CSVs are kept
    # as the runs' report wrote them, with their full-precision numbers)
    for sub in (() if stored else ("gamma_max", "mitigation")):
        for f in glob.glob(os.path.join(study, sub, "*.csv")):
            os.makedirs(os.path.join(arch, "study"), exist_ok=True)
            shutil.copyfile(f, os.path.join(arch, "study", os.path.basename(f)))
    if archived:
        w(f"The small tables of the finished runs ({', '.join(archived)}: case.toml, "
          f"wall_time.txt, series.csv, exits.csv, analysis/summary.csv, analysis/settled.csv, "
          f"provenance.json where written) and the study tables "
          f"(gamma_max, mitigation CSVs) are kept in `{rel_fig}/runs/`: the run folders "
          "themselves (VTK, dumps, checkpoints) are not in git.\n")
    w("## What is missing\n")
    if missing:
        for m in dict.fromkeys(missing):
            w(f"- {m}")
    else:
        w("- nothing: every run finished and was analysed.")
    w("")
    os.makedirs(os.path.dirname(doc), exist_ok=True)
    with open(doc, "w") as f:
        f.write("\n".join(md))
    for p in glob.glob(os.path.join(fig_dir, "*.png")):
        if os.path.basename(p) not in written:
            os.remove(p)
    if stored:
        shutil.rmtree(scratch, ignore_errors=True)
    print(f"wrote {doc} ({len(written)} figures in {fig_dir}); {n_fin} runs finished, "
          f"{n_unf} unfinished")
    return 0


def inserted_rate(run_dir):
    """Grains inserted / simulated time over the whole run, from series.csv."""
    import ibdem_run as ir
    s = ir.read_csv_table(os.path.join(run_dir, "series.csv"))
    if not s or "inserted" not in s or not len(s["time"]) or s["time"][-1] <= 0:
        return math.nan
    return float(s["inserted"][-1] / s["time"][-1])


if __name__ == "__main__":
    sys.exit(main())
