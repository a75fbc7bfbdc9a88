"""Grains in the pipe and contacts against time; the start of the steady state and the steady
means (the paper, §4: "the number of particles inside the tube and the number of contacts along
time ... show that a steady regime was reached"; its Supplementary Material figures).

Inputs: series.csv (grains, contacts_grain_grain, contacts_grain_wall per output time) and the
particle frames (their grain count, a cross-check of series.csv's `grains`).

Start of the steady state, t_ss: the MSER-5 truncation point (Marginal Standard Error Rule,
White 1997, Simulation 69(6) 323-334; White, Cobb & Spratt 2000, Proc. Winter Simulation Conf.
"A comparison of five steady-state truncation heuristics"). The signal is averaged in batches of
5 consecutive outputs; for each candidate truncation d (in batches, d <= n/2) the statistic
MSER(d) = sum_{i>d} (Y_i - mean_{>d} Y)^2 / (n - d)^2 is computed and t_ss is the start time of
the batch d minimising it. It is applied to the grain count and to the total contact count; t_ss
is the later of the two. The steady means and standard deviations are taken over t >= t_ss.
The run is flagged `steady = 0` when it has fewer than 4 batches after truncation, when the
minimum falls at the n/2 limit (MSER's sign that no steady part exists in the data), or when the
least-squares trend of the grain count over [t_ss, end] changes it by more than `--drift`
(default 10 %) of its steady mean over that window (a pipe still filling up or emptying).

Outputs: steady_state.csv (time, grains, grains_in_frame, contacts_grain_grain,
contacts_grain_wall, contacts, steady), steady_state_summary.csv, steady_state.png.
"""
import os
import sys

import numpy as np

from ibdem import reader as ir

NAME = "steady_state"
BATCH = 5


def mser_truncation(y, batch=BATCH):
    """MSER-b: (index of the first kept sample, True if the minimum is interior)."""
    y = np.asarray(y, float)
    nb = len(y) // batch
    if nb < 2:
        return 0, False
    yb = y[len(y) - nb * batch:].reshape(nb, batch).mean(axis=1)  # batches aligned to the end
    offset = len(y) - nb * batch
    best, best_d = np.inf, 0
    dmax = nb // 2
    for d in range(dmax + 1):
        tail = yb[d:]
        m = len(tail)
        stat = np.sum((tail - tail.mean()) ** 2) / m ** 2
        if d == 0 or stat < best * (1.0 - 1e-12):
            best, best_d = stat, d
    return offset + best_d * batch, best_d < dmax


def analyse(run, drift=0.10):
    s = run.series()
    t = s["time"]
    grains = s["grains"]
    gg = s.get("contacts_grain_grain", np.zeros_like(t))
    gw = s.get("contacts_grain_wall", np.zeros_like(t))
    contacts = gg + gw
    frames = run.particle_frames()
    ft = {round(fr.time / run.fluid_step): fr.n for fr in frames}
    in_frame = np.array([ft.get(round(x / run.fluid_step), np.nan) for x in t], float)

    k_g, ok_g = mser_truncation(grains)
    k_c, ok_c = mser_truncation(contacts)
    k = max(k_g, k_c)
    t_ss = float(t[k]) if len(t) else float("nan")
    w = slice(k, None)
    steady = ok_g and ok_c and (len(t) - k) >= 4 * BATCH
    rel_drift = float("nan")
    if len(t) - k >= 2 and np.ptp(t[w]) > 0:
        slope = np.polyfit(t[w], grains[w], 1)[0]
        mean = grains[w].mean()
        rel_drift = abs(slope) * np.ptp(t[w]) / mean if mean > 0 else float("inf")
        steady = steady and rel_drift <= drift
    flag = (t >= t_ss).astype(int) if steady else np.zeros(len(t), int)
    return dict(t=t, grains=grains, in_frame=in_frame, gg=gg, gw=gw, contacts=contacts, k=k,
                t_ss=t_ss, steady=steady, drift=rel_drift, flag=flag)


def run(run, out, drift=0.10):
    a = analyse(run, drift)
    t, k = a["t"], a["k"]
    ir.write_csv(os.path.join(out, NAME + ".csv"),
                 ["time", "grains", "grains_in_frame", "contacts_grain_grain",
                  "contacts_grain_wall", "contacts", "steady"],
                 zip(t, a["grains"].astype(int), a["in_frame"], a["gg"].astype(int),
                     a["gw"].astype(int), a["contacts"].astype(int), a["flag"]))
    w = slice(k, None)

    def ms(y):
        return (float(np.mean(y[w])), float(np.std(y[w]))) if len(y[w]) else (np.nan, np.nan)
    g_m, g_s = ms(a["grains"])
    c_m, c_s = ms(a["contacts"])
    gg_m, _ = ms(a["gg"])
    gw_m, _ = ms(a["gw"])
    summary = [
        ("steady", int(a["steady"]), "-", "1 if a steady state was detected (MSER-5 minimum "
         "interior, >= 4 batches after it, grain-count drift within the limit)"),
        ("t_steady_start", a["t_ss"], "s", "MSER-5 truncation time, later of grains and contacts"),
        ("grain_count_drift", a["drift"], "-", "|trend slope| x window / mean of the grain "
         "count over [t_steady_start, end]"),
        ("grains_mean", g_m, "-", "mean grains in the pipe over [t_steady_start, end]"),
        ("grains_std", g_s, "-", "standard deviation over the same window"),
        ("contacts_mean", c_m, "-", "mean contacts (grain-grain + grain-wall), same window"),
        ("contacts_std", c_s, "-", "standard deviation over the same window"),
        ("contacts_grain_grain_mean", gg_m, "-", "mean grain-grain contacts, same window"),
        ("contacts_grain_wall_mean", gw_m, "-", "mean grain-wall contacts, same window"),
    ]
    ir.write_summary(os.path.join(out, NAME + "_summary.csv"), summary)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax[0].plot(t, a["grains"], "k-", label="grains in the pipe")
    ax[1].plot(t, a["contacts"], "k-", label="all contacts")
    ax[1].plot(t, a["gg"], "b-", lw=0.8, label="grain-grain")
    ax[1].plot(t, a["gw"], "r-", lw=0.8, label="grain-wall")
    for axis, m in ((ax[0], g_m), (ax[1], c_m)):
        axis.axvline(a["t_ss"], color="g", ls="--",
                     label=f"t_ss = {a['t_ss']:.2f} s" + ("" if a["steady"] else " (not steady)"))
        if a["steady"]:
            axis.axhline(m, color="g", ls=":", label=f"steady mean {m:.1f}")
        axis.legend(fontsize=8)
    ax[0].set_ylabel("grains")
    ax[1].set_ylabel("contacts")
    ax[1].set_xlabel("t (s)")
    ax[0].set_title(run.case.get("title", ""), fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, NAME + ".png"), dpi=120)
    plt.close(fig)
    return summary


def _args(ap):
    ap.add_argument("--drift", type=float, default=0.10,
                    help="largest relative grain-count trend over the steady window (default 0.1)")


def main():
    return ir.analysis_main(__doc__, run, _args)


if __name__ == "__main__":
    main()
