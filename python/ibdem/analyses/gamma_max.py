"""The largest rate of grains the water carries, Gamma_max, against the inlet velocity U (the
paper's Fig. 8: "A very high particle rate was imposed together with the three distinct fluid
velocities, and we identified the maximum particle rate that each fluid velocity is able to
drag", §4; its Table 3 gives the saturated rates 109, 144 and 176 /s at U = 0.06, 0.08 and
0.10 m/s).

    scripts/analysis/gamma_max.py RUN_DIR [RUN_DIR ...] --out DIR [--window mser|half|T]
                                  [--batches 5]

Each RUN_DIR is a finished Gamma_max run (cases/paper/gamma_max_U*.toml: insertion.rate =
1000 /s requested, far more than the inlet slab can take, so the inserter saturates and inserts
what the flow clears from the slab). Inputs: case.toml (U = inlet.velocity, the requested
insertion.rate), series.csv (inserted, exited_outlet, exited_inlet, grains per output time) and
exits.csv (a check of the outlet count).

Steady window [t0, t1], t1 = the last output time. `--window mser` (default): t0 is the latest of
the MSER-5 truncation points (steady_state.py's mser_truncation: batches of 5 outputs, the
truncation minimising the marginal standard error, never past half the run) of three signals:
the insertion rate per output interval (d inserted / dt), the outlet-exit rate per output
interval (d exited_outlet / dt; only once a grain has left through the outlet) and the grain
count in the pipe. Because MSER never truncates more than half the data, the window is at least
the last half of the run (the outlet signal: of the time after the first outlet exit).
`steady` = 1 only when every MSER minimum is interior (a real steady part; steady_state.py's
rule), a grain has left through the outlet and at least 4 batches of 5 outputs follow t0; 0
flags a run too short to reach the steady state (its rates are given but flagged, drawn as open
markers and left out of the outlet-rate fit). `--window half`: t0 = the middle of the run;
`--window T` (a number): t0 = T s; `steady` is the MSER test above in every case.

Rates over the window (grains/s):
  inserted_rate   least-squares slope of `inserted` against time over the output times in
                  [t0, t1] (the rate the inlet actually took);
  outlet_rate     the same slope of `exited_outlet` (the rate carried through the outlet);
  inlet_exit_rate the same slope of `exited_inlet` (grains rolling back out of the inlet);
  net_rate        inserted_rate - inlet_exit_rate (the rate that enters the pipe for good; at
                  a steady state it equals outlet_rate);
  outlet_rate_exits  (outlet exits in exits.csv with time in (t0, t1]) / (t1 - t0), a check.
Uncertainty (`*_err`): the standard error of the batch means: the window's outputs are split into
`--batches` (default 5) consecutive batches of equal length; each batch's rate is its count
increase over its time span; err = std(batch rates, ddof = 1) / sqrt(batches) (nan with fewer
than 2 batches of at least 2 outputs each).

Fit (at least 2 runs): ordinary (unweighted) least squares Gamma = a U + b and Gamma = a U
(through the origin). The headline is `inserted_steady`: the inserted rate of the steady runs
that carry grains through the outlet (steady = 1 and outlet_rate > 0); a run that is not steady
gives the rate of a transient, not Gamma_max. For comparison: `inserted` and `net` over every
run that carries grains through the outlet in its window (outlet_rate > 0, steady or not; a run
without is still filling the pipe), `outlet` (the outlet rate of the steady runs), and the
paper's three saturated rates of Table 3 (`paper_table3`, for reference).
R^2 = 1 - SS_res / SS_tot with SS_tot about the mean of Gamma for both models (so the
no-intercept R^2 is comparable and can be negative). With fewer than 2 runs (or points) the fit
is skipped with a message.

Outputs (in DIR): gamma_max.csv (one row per run: run, U, requested_rate, t_start, t_end,
steady, inserted_rate, inserted_rate_err, outlet_rate, outlet_rate_err, outlet_rate_exits,
inlet_exit_rate, inlet_exit_rate_err, net_rate, net_rate_err, grains_mean, grains_std,
first_outlet_exit), gamma_max_fit.csv (quantity, model, a, a_unit, b, b_unit, r2, points,
message), gamma_max_summary.csv, gamma_max.png (rates with error bars, fit lines, the paper's
Table 3 saturated rates as reference markers).
"""
import argparse
import os
import sys

import numpy as np

from ibdem import reader as ir
from ibdem.analyses.steady_state import BATCH, mser_truncation

NAME = "gamma_max"
# The paper's Table 3 (Schnorr Filho, Lima & Franklin, Powder Technol. 395 (2022) 811-821):
# saturated cases I, IV, VII: U (m/s) -> Gamma (grains/s).
PAPER_SATURATED = [(0.06, 109.0), (0.08, 144.0), (0.10, 176.0)]


def slope(t, y):
    """Least-squares slope of y(t); nan with fewer than 2 points or no time span."""
    if len(t) < 2 or np.ptp(t) <= 0:
        return float("nan")
    return float(np.polyfit(t, y, 1)[0])


def batch_error(t, y, batches):
    """Standard error of the batch rates (count increase / time span of each batch)."""
    n = len(t)
    if batches < 2 or n < 2 * batches:
        return float("nan")
    edges = np.linspace(0, n - 1, batches + 1).round().astype(int)
    rates = []
    for a, b in zip(edges[:-1], edges[1:]):
        if b > a and t[b] > t[a]:
            rates.append((y[b] - y[a]) / (t[b] - t[a]))
    if len(rates) < 2:
        return float("nan")
    return float(np.std(rates, ddof=1) / np.sqrt(len(rates)))


def window_start(t, signals, mode):
    """(index of the first output of the window, steady flag)."""
    n = len(t)
    if mode == "mser":
        ks, ok = [], True
        for y in signals:
            k, interior = mser_truncation(y)
            ks.append(k)
            ok = ok and interior
        k = max(ks) if ks else 0
        return k, ok and (n - k) >= 4 * BATCH
    if mode == "half":
        t0 = t[0] + 0.5 * (t[-1] - t[0])
    else:
        t0 = float(mode)
    k = int(np.searchsorted(t, t0 - 1e-12))
    return min(k, max(n - 2, 0)), False


def analyse(run, window="mser", batches=5):
    s = run.series()
    t = s["time"]
    ins = s["inserted"]
    out = s["exited_outlet"]
    back = s["exited_inlet"]
    grains = s["grains"]
    dt = np.diff(t)
    dt[dt <= 0] = np.nan
    r_ins = np.diff(ins) / dt
    r_out = np.diff(out) / dt
    # rates per interval i, (t[i], t[i+1]]: the signals run over outputs 1 .. n-1
    signals = [np.nan_to_num(r_ins), grains[1:]]
    first_out = np.flatnonzero(out > 0)
    first_exit_t = float(t[first_out[0]]) if len(first_out) else float("nan")
    if len(first_out):
        j = max(first_out[0] - 1, 0)
        k_out, int_out = mser_truncation(np.nan_to_num(r_out[j:]))
        k_out += j
    else:
        k_out, int_out = 0, True
    k_m, steady = window_start(t[1:], signals, "mser")
    k_m = max(k_m, k_out) + 1  # interval i ends at output i + 1
    steady = steady and int_out and len(first_out) > 0 and (len(t) - k_m) >= 4 * BATCH
    k = k_m if window == "mser" else window_start(t, [], window)[0]
    w = slice(k, None)
    tw = t[w]
    res = dict(run=os.path.basename(run.path.rstrip("/")), U=run.inlet_velocity,
               requested_rate=float(run.case.get("insertion", {}).get("rate", np.nan)),
               t_start=float(tw[0]) if len(tw) else np.nan,
               t_end=float(t[-1]) if len(t) else np.nan, steady=int(bool(steady)),
               first_outlet_exit=first_exit_t)
    for name, y in (("inserted", ins), ("outlet", out), ("inlet_exit", back)):
        res[name + "_rate"] = slope(tw, y[w])
        res[name + "_rate_err"] = batch_error(tw, y[w], batches)
    res["net_rate"] = res["inserted_rate"] - res["inlet_exit_rate"]
    res["net_rate_err"] = float(np.hypot(res["inserted_rate_err"], res["inlet_exit_rate_err"]))
    e = run.exits()
    span = res["t_end"] - res["t_start"]
    if len(e["time"]) and span > 0:
        m = (e["end"] == 1) & (e["time"] > res["t_start"]) & (e["time"] <= res["t_end"])
        res["outlet_rate_exits"] = float(m.sum() / span)
    else:
        res["outlet_rate_exits"] = 0.0 if span > 0 else float("nan")
    res["grains_mean"] = float(np.mean(grains[w])) if len(tw) else np.nan
    res["grains_std"] = float(np.std(grains[w])) if len(tw) else np.nan
    if "inlet" in run.case and "schedule" in run.case["inlet"]:
        print(f"warning: {run.path}: the inlet velocity is scheduled; U = its first value")
    return res


def fit(u, g):
    """[(model, a, b, r2)] for Gamma = a U + b and Gamma = a U; [] with fewer than 2 points."""
    u, g = np.asarray(u, float), np.asarray(g, float)
    ok = np.isfinite(u) & np.isfinite(g)
    u, g = u[ok], g[ok]
    if len(u) < 2 or np.ptp(u) <= 0:
        return []
    ss_tot = float(np.sum((g - g.mean()) ** 2))

    def r2(pred):
        ss = float(np.sum((g - pred) ** 2))
        return 1.0 - ss / ss_tot if ss_tot > 0 else float("nan")
    a, b = np.polyfit(u, g, 1)
    a0 = float(np.dot(u, g) / np.dot(u, u))
    return [("a U + b", float(a), float(b), r2(a * u + b)),
            ("a U", a0, 0.0, r2(a0 * u))]


COLUMNS = ["run", "U", "requested_rate", "t_start", "t_end", "steady", "inserted_rate",
           "inserted_rate_err", "outlet_rate", "outlet_rate_err", "outlet_rate_exits",
           "inlet_exit_rate", "inlet_exit_rate_err", "net_rate", "net_rate_err", "grains_mean",
           "grains_std", "first_outlet_exit"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dirs", nargs="+", help="finished Gamma_max run folders")
    ap.add_argument("--out", required=True, help="output folder")
    ap.add_argument("--window", default="mser",
                    help="steady window start: mser (default), half, or a time in s")
    ap.add_argument("--batches", type=int, default=5,
                    help="batches for the rate uncertainty (default 5)")
    args = ap.parse_args(argv)
    if args.window not in ("mser", "half"):
        try:
            float(args.window)
        except ValueError:
            ap.error("--window: mser, half or a number")
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for d in args.run_dirs:
        try:
            rows.append(analyse(ir.Run(d), args.window, args.batches))
        except (FileNotFoundError, KeyError, ValueError) as e:
            print(f"skipped {d}: {e}")
    rows.sort(key=lambda r: r["U"])
    ir.write_csv(os.path.join(args.out, NAME + ".csv"), COLUMNS,
                 [[r[c] for c in COLUMNS] for r in rows])
    for r in rows:
        print(f"{r['run']}: U = {r['U']} m/s, window [{r['t_start']}, {r['t_end']}] s"
              f"{'' if r['steady'] else ' (NOT steady)'}: inserted {r['inserted_rate']:.4g} "
              f"+- {r['inserted_rate_err']:.2g} /s, outlet {r['outlet_rate']:.4g} +- "
              f"{r['outlet_rate_err']:.2g} /s, grains {r['grains_mean']:.1f}")

    fits = []
    # a run with no exit through the outlet in its window is filling the pipe, not carrying
    # grains through it: its inserted rate is no Gamma_max, so it is left out of every fit
    carrying = [r for r in rows if r["outlet_rate"] > 0]
    u = [r["U"] for r in carrying]
    steady = [r for r in carrying if r["steady"]]
    sets = [("inserted_steady", [r["U"] for r in steady], [r["inserted_rate"] for r in steady]),
            ("inserted", u, [r["inserted_rate"] for r in carrying]),
            ("outlet", [r["U"] for r in carrying if r["steady"]],
             [r["outlet_rate"] for r in carrying if r["steady"]]),
            ("net", u, [r["net_rate"] for r in carrying]),
            ("paper_table3", [p[0] for p in PAPER_SATURATED], [p[1] for p in PAPER_SATURATED])]
    fitted = {}
    for q, uu, gg in sets:
        f = fit(uu, gg)
        fitted[q] = f
        if not f:
            msg = (f"fit skipped: {len(uu)} point(s) (needs >= 2"
                   + (" steady runs with outlet exits" if q in ("outlet", "inserted_steady")
                      else " runs with outlet exits") + ")")
            print(f"{q}: {msg}")
            fits.append((q, "a U + b", np.nan, "1/m", np.nan, "1/s", np.nan, len(uu), msg))
            continue
        for model, a, b, r2 in f:
            fits.append((q, model, a, "1/m", b, "1/s", r2, len(uu), ""))
            print(f"{q}: Gamma = {a:.5g} U + {b:.4g} (R^2 = {r2:.4f}, {len(uu)} points, "
                  f"model {model})")
    ir.write_csv(os.path.join(args.out, NAME + "_fit.csv"),
                 ["quantity", "model", "a", "a_unit", "b", "b_unit", "r2", "points", "message"],
                 fits)
    summary = [("runs", len(rows), "-", "Gamma_max runs analysed"),
               ("runs_steady", sum(r["steady"] for r in rows), "-",
                "runs whose window passed the steady-state test")]
    for q, f in fitted.items():
        if f:
            summary += [(f"{q}_slope", f[0][1], "1/m", f"Gamma = a U + b fit of the {q} rate: a"),
                        (f"{q}_intercept", f[0][2], "1/s", "its b"),
                        (f"{q}_r2", f[0][3], "-", "its R^2"),
                        (f"{q}_slope_origin", f[1][1], "1/m", "Gamma = a U fit: a")]
    ir.write_summary(os.path.join(args.out, NAME + "_summary.csv"), summary)
    plot(rows, fitted, os.path.join(args.out, NAME + ".png"))
    print(f"outputs in {args.out}")
    return 0


def plot(rows, fitted, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    u = np.array([r["U"] for r in rows], float)
    us = np.linspace(0, max([0.16] + list(u)) * 1.05, 50)
    for q, key, col, mk, lab in (("inserted", "inserted_rate", "k", "o", "ibdem: inserted"),
                                 ("outlet", "outlet_rate", "b", "s", "ibdem: through outlet")):
        g = np.array([r[key] for r in rows], float)
        e = np.array([r[key + "_err"] for r in rows], float)
        steady = np.array([r["steady"] for r in rows], bool)
        has = np.isfinite(g)
        if q == "outlet":  # no point where no grain has reached the outlet yet
            has &= np.array([np.isfinite(r["first_outlet_exit"]) for r in rows], bool)
        for sel, mfc, suffix in ((steady & has, None, ""), (~steady & has, "none",
                                                             " (not steady)")):
            if sel.any():
                ax.errorbar(u[sel], g[sel], yerr=np.nan_to_num(e[sel]), fmt=mk, color=col,
                            mfc=mfc, capsize=3, label=lab + suffix)
        for fq, ls, what in (((q + "_steady", "-", "steady runs"), (q, "--", "all runs"))
                             if q == "inserted" else ((q, "-", "steady runs"),)):
            f = fitted.get(fq)
            if f:
                a, b, r2 = f[0][1], f[0][2], f[0][3]
                ax.plot(us, a * us + b, ls, color=col, lw=0.8,
                        label=f"fit of the {q} rate, {what}: {a:.0f} U {b:+.1f} (R² {r2:.3f})")
    pu, pg = zip(*PAPER_SATURATED)
    ax.plot(pu, pg, "r*", ms=11, label="paper (Table 3, saturated)")
    f = fitted.get("paper_table3")
    if f:
        ax.plot(us, f[0][1] * us + f[0][2], "r:", lw=0.8,
                label=f"fit of Table 3: {f[0][1]:.0f} U {f[0][2]:+.1f}")
    ax.set_xlabel("U (m/s)")
    ax.set_ylabel("Γ_max (grains/s)")
    ax.set_xlim(0, us[-1])
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title("Γ_max against the inlet velocity (paper Fig. 8); open markers: no steady "
                 "state reached", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130, metadata={"Software": None})
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
