"""Mean grain speed in the horizontal and the vertical analysis regions (the paper's Table 3,
"magnitude of particle average velocities": "computed over all grains crossing those regions
during the entire simulation time", §4).

Regions (case.toml [analysis], DESIGN §2): horizontal = grains whose centre has x in
analysis.horizontal (paper: 1.5D-2.5D from the inlet, x in [0.0381, 0.0635] m); vertical = grains
whose centre has z in analysis.vertical (3D-4D from the outlet, z in [0.0508, 0.0762] m). Speed =
|v| of the grain centre. The particle frames (every output.every) are the samples.

Three means are reported for each region (the paper does not say which it used):
  sample_mean   the mean of |v| over every (grain, output time) pair with the grain inside the
                region: a time average, as LIGGGHTS' region averages and series.csv's
                mean_speed_* columns are (it weights a grain by the time it spends there, so
                slow and settled grains weigh more);
  crossing_mean the mean over crossings of each crossing's mean |v|, a crossing being a maximal
                run of consecutive output frames in which one grain is inside the region (every
                grain crossing counts once, however long it stays);
  transit_speed the region length divided by the mean residence time of the complete crossings
                (entered and left at opposite ends; length along the region's axis), a speed
                along the pipe.
Each is computed over the whole run ("entire simulation time"), and sample_mean also over the
steady window of steady_state.py (t >= t_steady_start; nan if no steady state was detected).
The paper's Table 3 values for comparison (its case II, the case of cases/elbow_dem.toml, is
U = 0.06 m/s, Gamma = 50 /s: 0.0307 m/s horizontal, 0.0440 m/s vertical) are printed in the
PNG only as reference marks; the DEM-only runs have no water flow and are not comparable.

Outputs: region_speeds.csv (per output time: time, n_horizontal, mean_speed_horizontal,
n_vertical, mean_speed_vertical), region_speeds_crossings.csv (region, id, t_enter, t_leave,
frames, mean_speed, complete), region_speeds_summary.csv, region_speeds.png.
"""
import os
import sys

import numpy as np

from ibdem import reader as ir
from ibdem.analyses import steady_state

NAME = "region_speeds"
PAPER_CASE_II = {"horizontal": 0.0307, "vertical": 0.0440}  # m/s, paper Table 3, case II


def crossings(frames, axis, lo, hi):
    """Crossings of the slab lo <= x[axis] <= hi: list of (id, k0, k1, speeds, entry, exit)
    with k0..k1 the frame indices inside, entry/exit = -1 (low end), +1 (high end), 0 unknown."""
    tr = ir.track(frames)
    out = []
    for gid, (ks, rows) in tr.items():
        pos = np.array([frames[k].x[r, axis] for k, r in zip(ks, rows)])
        spd = np.array([np.linalg.norm(frames[k].v[r]) for k, r in zip(ks, rows)])
        inside = (pos >= lo) & (pos <= hi)
        j = 0
        n = len(ks)
        while j < n:
            if not inside[j]:
                j += 1
                continue
            j0 = j
            while j + 1 < n and inside[j + 1] and ks[j + 1] == ks[j] + 1:
                j += 1
            entry = (-1 if pos[j0 - 1] < lo else 1) if j0 > 0 and ks[j0 - 1] == ks[j0] - 1 else 0
            ex = (-1 if pos[j + 1] < lo else 1) if j + 1 < n and ks[j + 1] == ks[j] + 1 else 0
            out.append((gid, ks[j0], ks[j], spd[j0:j + 1], entry, ex))
            j += 1
    return out


def run(run, out):
    frames = run.particle_frames()
    times = np.array([fr.time for fr in frames])
    regions = {"horizontal": (0, *run.region("horizontal")),
               "vertical": (2, *run.region("vertical"))}
    ss = steady_state.analyse(run)
    per_time = {}
    summary = []
    cross_rows = []
    for name, (axis, lo, hi) in regions.items():
        n_t = np.zeros(len(frames), int)
        m_t = np.full(len(frames), np.nan)
        all_s, steady_s = [], []
        for k, fr in enumerate(frames):
            c = fr.x[:, axis]
            m = (c >= lo) & (c <= hi)
            sp = fr.speed()[m]
            n_t[k] = m.sum()
            if n_t[k]:
                m_t[k] = sp.mean()
            all_s.append(sp)
            if ss["steady"] and fr.time >= ss["t_ss"] - 1e-12:
                steady_s.append(sp)
        per_time[name] = (n_t, m_t)
        all_s = np.concatenate(all_s) if all_s else np.zeros(0)
        steady_s = np.concatenate(steady_s) if steady_s else np.zeros(0)
        cr = crossings(frames, axis, lo, hi)
        cmeans = np.array([c[3].mean() for c in cr])
        is_complete = [c[4] != 0 and c[5] != 0 and c[4] == -c[5] for c in cr]
        complete = [c for c, f in zip(cr, is_complete) if f]
        # residence: frames inside, each worth one output interval
        dt_out = float(np.median(np.diff(times))) if len(times) > 1 else np.nan
        res = np.array([(c[2] - c[1] + 1) * dt_out for c in complete])
        transit = (hi - lo) / res.mean() if len(res) else np.nan
        for c, f in zip(cr, is_complete):
            cross_rows.append((name, c[0], times[c[1]], times[c[2]], c[2] - c[1] + 1,
                               c[3].mean(), int(f)))

        def mean(a):
            return float(a.mean()) if len(a) else float("nan")
        unit_def = f"{'x' if axis == 0 else 'z'} in [{lo}, {hi}] m"
        summary += [
            (f"{name}_sample_mean", mean(all_s), "m/s",
             f"mean |v| over all (grain, output) samples with {unit_def}, whole run"),
            (f"{name}_samples", len(all_s), "-", "number of those samples"),
            (f"{name}_sample_mean_steady", mean(steady_s), "m/s",
             "the same over t >= t_steady_start (nan: no steady state)"),
            (f"{name}_crossing_mean", mean(cmeans), "m/s",
             "mean over crossings of each crossing's mean |v|"),
            (f"{name}_crossings", len(cr), "-", "number of crossings (runs of consecutive "
             "frames inside)"),
            (f"{name}_complete_crossings", len(complete), "-",
             "crossings entered at one end and left at the other"),
            (f"{name}_transit_speed", float(transit), "m/s",
             "region length / mean residence time of complete crossings"),
            (f"{name}_paper_case_II", PAPER_CASE_II[name], "m/s",
             "paper Table 3, case II (U = 0.06 m/s, Gamma = 50 /s), for reference"),
        ]
    ir.write_csv(os.path.join(out, NAME + ".csv"),
                 ["time", "n_horizontal", "mean_speed_horizontal", "n_vertical",
                  "mean_speed_vertical"],
                 zip(times, *per_time["horizontal"], *per_time["vertical"]))
    ir.write_csv(os.path.join(out, NAME + "_crossings.csv"),
                 ["region", "id", "t_enter", "t_leave", "frames", "mean_speed", "complete"],
                 cross_rows)
    ir.write_summary(os.path.join(out, NAME + "_summary.csv"), summary)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    sm = {q: v for q, v, _, _ in summary}
    for a, name, col in ((ax[0], "horizontal", "b"), (ax[1], "vertical", "r")):
        n_t, m_t = per_time[name]
        a.plot(times, m_t, col + "-", lw=1, label=f"mean |v| in the {name} region")
        a.axhline(sm[f"{name}_sample_mean"], color=col, ls="--",
                  label=f"sample mean {sm[name + '_sample_mean']:.4f} m/s")
        a.axhline(PAPER_CASE_II[name], color="k", ls=":",
                  label=f"paper Table 3 case II {PAPER_CASE_II[name]} m/s")
        a.set_ylabel("speed (m/s)")
        a2 = a.twinx()
        a2.plot(times, n_t, color="0.6", lw=0.8)
        a2.set_ylabel("grains in region", color="0.5")
        a.legend(fontsize=7, loc="upper left")
    ax[1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, NAME + ".png"), dpi=120)
    plt.close(fig)
    return summary


def main():
    return ir.analysis_main(__doc__, run)


if __name__ == "__main__":
    main()
