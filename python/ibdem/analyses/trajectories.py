"""Initial and final positions of the marked grains, coloured by inlet quadrant, and the grains
that keep fluctuating in the vertical leg (the paper's Fig. 11: "initial and final positions of
marked particles inserted in t <= 5 s ... painted in accordance with their positions (quadrant)
at the insertion zone"; §4: "some particles did not reach the end of the vertical section.
Instead, they fluctuated in that region").

Marked grains: insertion_time <= --marked-until (default 5 s). Inlet quadrant: the `quadrant`
the inserter recorded (docs/outputs.md; src/dem/insertion: in the inlet frame (e1, e2) of
PipePath::inlet_frame, e2 = the component of +z normal to the inlet tangent, e1 = e2 x t; for the
paper's elbow e1 = +y, e2 = +z): 0 = top (e2 >= 0), e1 >= 0; 1 = top, e1 < 0; 2 = bottom, e1 < 0;
3 = bottom, e1 >= 0. Initial position: the grain's centre in the first particle frame holding it
(at most output.every after its insertion). Final position: its exit position (exits.csv) if it
left the pipe, else its centre in the last frame. Part of the pipe at the end: the segment of the
nearest centreline point (horizontal = first straight, bend, vertical = last straight).

Fluctuating in the vertical leg, at output time t: a grain whose centre has stayed in the last
straight segment (the vertical leg) without interruption over the frames up to t for at least
T_f, and whose mean speed over that stay is >= v_min (it is moving, not settled). Defaults:
T_f = 2 L_v / U (twice the time a grain moving with the mean water velocity U = inlet velocity
needs to cross the leg of length L_v: 4.2 s for the paper's elbow at 0.06 m/s; a grain carried
up the leg is gone long before), v_min = 0.005 m/s (the settled threshold of settled.py).
The number reported for Fig. 11 is the count at the end of the run among the marked grains
(and among all grains).

Outputs: trajectories.csv (one row per marked grain: id, insertion_time, quadrant, t_initial,
x0, y0, z0, t_final, x1, y1, z1, fate (outlet/inlet/in_pipe), final_part
(horizontal/bend/vertical/exited), fluctuating (0/1)), trajectories_fluctuating.csv (per output
time: time, grains_vertical_leg, fluctuating, fluctuating_marked), trajectories_summary.csv,
trajectories.png.
"""
import os
import sys

import numpy as np

from ibdem import reader as ir

NAME = "trajectories"
QCOLOURS = ["#1f77b4", "#2ca02c", "#d62728", "#ff7f0e"]
QNAMES = ["Q0 top, +e1", "Q1 top, -e1", "Q2 bottom, -e1", "Q3 bottom, +e1"]
V_MIN = 0.005  # m/s


def part_names(pipe, seg_idx):
    names = []
    last = len(pipe.segments) - 1
    for k in seg_idx:
        if pipe.segments[k].kind == "bend":
            names.append("bend")
        elif k == last:
            names.append("vertical")
        else:
            names.append("horizontal")
    return names


def fluctuation(run, frames, t_f, v_min):
    """Per frame: (in-leg count, fluctuating ids). Vertical leg = last straight segment."""
    leg = run.pipe.last_straight()
    if leg is None:
        return np.zeros(len(frames), int), [set() for _ in frames]
    s0 = leg[0]
    start = {}      # id -> (time the stay began, speed sum, samples)
    counts, fl = [], []
    for fr in frames:
        s, _, _ = run.pipe.locate(fr.x) if fr.n else (np.zeros(0), None, None)
        inleg = s > s0
        spd = fr.speed()
        now = {}
        ids = set()
        for gid, ok, v in zip(fr.id.tolist(), inleg, spd):
            if not ok:
                continue
            t0, ssum, n = start.get(gid, (fr.time, 0.0, 0))
            now[gid] = (t0, ssum + v, n + 1)
            if fr.time - t0 >= t_f - 1e-9 and (ssum + v) / (n + 1) >= v_min:
                ids.add(gid)
        start = now     # a grain absent from the leg in this frame starts over
        counts.append(int(inleg.sum()))
        fl.append(ids)
    return np.array(counts), fl


def run(run, out, marked_until=5.0, t_f=None, v_min=V_MIN):
    frames = run.particle_frames()
    leg = run.pipe.last_straight()
    if t_f is None:
        u = run.inlet_velocity
        t_f = 2.0 * (leg[1] - leg[0]) / u if leg and u > 0 else 1.0
    tr = ir.track(frames)
    ex = run.exits()
    exit_of = {int(i): k for k, i in enumerate(ex["id"])}
    counts, fl = fluctuation(run, frames, t_f, v_min)
    rows = []
    marked = []
    for gid, (ks, rs) in tr.items():
        k0, r0 = ks[0], rs[0]
        t_ins = frames[k0].insertion_time[r0]
        if not (t_ins <= marked_until + 1e-12):
            continue
        marked.append(gid)
        q = int(frames[k0].quadrant[r0])
        x0 = frames[k0].x[r0]
        if gid in exit_of:
            e = exit_of[gid]
            x1 = np.array([ex["x"][e], ex["y"][e], ex["z"][e]])
            t1 = ex["time"][e]
            fate = "outlet" if ex["end"][e] > 0 else "inlet"
            part = "exited"
        else:
            x1 = frames[ks[-1]].x[rs[-1]]
            t1 = frames[ks[-1]].time
            fate = "in_pipe"
            part = part_names(run.pipe, run.pipe.locate(x1[None, :])[2])[0]
        rows.append([gid, t_ins, q, frames[k0].time, *x0, t1, *x1, fate, part,
                     int(gid in fl[-1]) if fl else 0])
    rows.sort(key=lambda r: r[0])
    marked_set = set(marked)
    ir.write_csv(os.path.join(out, NAME + ".csv"),
                 ["id", "insertion_time", "quadrant", "t_initial", "x0", "y0", "z0", "t_final",
                  "x1", "y1", "z1", "fate", "final_part", "fluctuating"], rows)
    ir.write_csv(os.path.join(out, NAME + "_fluctuating.csv"),
                 ["time", "grains_vertical_leg", "fluctuating", "fluctuating_marked"],
                 [(fr.time, c, len(f), len(f & marked_set))
                  for fr, c, f in zip(frames, counts, fl)])
    n_fl_m = sum(r[-1] for r in rows)
    fates = [r[11] for r in rows]
    parts = [r[12] for r in rows]
    summary = [
        ("marked_grains", len(rows), "-", f"grains inserted at t <= {marked_until} s"),
        ("marked_exited_outlet", fates.count("outlet"), "-", "of them, left through the outlet"),
        ("marked_exited_inlet", fates.count("inlet"), "-", "of them, left back through the inlet"),
        ("marked_in_horizontal", parts.count("horizontal"), "-",
         "in the horizontal leg at the end"),
        ("marked_in_bend", parts.count("bend"), "-", "in the bend at the end"),
        ("marked_in_vertical", parts.count("vertical"), "-", "in the vertical leg at the end"),
        ("fluctuating_marked_end", n_fl_m, "-",
         f"marked grains fluctuating in the vertical leg at the end (stay >= {t_f:.3g} s, mean "
         f"speed >= {v_min} m/s)"),
        ("fluctuating_all_end", len(fl[-1]) if fl else 0, "-", "the same among all grains"),
        ("fluctuation_min_stay", t_f, "s", "T_f"),
    ]
    for q in range(4):
        summary.append((f"marked_quadrant_{q}", sum(1 for r in rows if r[2] == q), "-",
                        QNAMES[q]))
    ir.write_summary(os.path.join(out, NAME + "_summary.csv"), summary)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(11, 5), gridspec_kw={"width_ratios": [1, 1, 0.8]})
    for a, title, which in ((ax[0], "initial positions", 0), (ax[1], "final positions", 1)):
        run.pipe.draw_xz(a, lw=0.8)
        a.set_title(f"{title} (t_ins <= {marked_until} s)", fontsize=9)
    for r in rows:
        c = QCOLOURS[r[2]] if 0 <= r[2] < 4 else "0.5"
        ax[0].add_patch(plt.Circle((r[4], r[6]), run.grain_diameter / 2, fc=c, ec="k", lw=0.3))
        if r[11] == "in_pipe":
            ax[1].add_patch(plt.Circle((r[8], r[10]), run.grain_diameter / 2, fc=c, ec="k",
                                       lw=1.2 if r[13] else 0.3))
        else:
            ax[1].plot(r[8], r[10], "x", color=c, ms=4)
    ax[2].add_patch(plt.Circle((0, 0), run.pipe.radius, fc="none", ec="k"))
    _, e1, e2 = run.pipe.inlet_frame()
    origin = run.pipe.segments[0].p0
    for r in rows:
        c = QCOLOURS[r[2]] if 0 <= r[2] < 4 else "0.5"
        # inlet section in (e1, e2) (= (y, z) for the paper's elbow), seen from downstream
        rel = np.array(r[4:7]) - origin
        ax[2].add_patch(plt.Circle((rel @ e1, rel @ e2), run.grain_diameter / 2, fc=c, ec="k",
                                   lw=0.3, alpha=0.5))
    ax[2].set_xlim(-1.1 * run.pipe.radius, 1.1 * run.pipe.radius)
    ax[2].set_ylim(-1.1 * run.pipe.radius, 1.1 * run.pipe.radius)
    ax[2].set_aspect("equal")
    ax[2].set_xlabel("e1 (m) (+y for the paper's elbow)")
    ax[2].set_ylabel("e2 (m) (+z)")
    ax[2].set_title("inlet section, initial positions", fontsize=9)
    from matplotlib.patches import Patch
    fig.legend(handles=[Patch(fc=c, ec="k", label=l) for c, l in zip(QCOLOURS, QNAMES)],
               loc="lower center", ncol=4, fontsize=8)
    fig.text(0.5, 0.93, f"final: x = exited; thick edge = fluctuating in the vertical leg "
             f"({n_fl_m} marked)", ha="center", fontsize=8)
    fig.tight_layout(rect=(0, 0.07, 1, 0.92))
    fig.savefig(os.path.join(out, NAME + ".png"), dpi=130)
    plt.close(fig)
    return summary


def _args(ap):
    ap.add_argument("--marked-until", type=float, default=5.0,
                    help="mark grains inserted at t <= this (s, default 5)")
    ap.add_argument("--t-f", type=float, default=None,
                    help="least stay in the vertical leg of a fluctuating grain (s, default "
                         "2 L_v / U)")
    ap.add_argument("--v-min", type=float, default=V_MIN,
                    help="least mean speed of a fluctuating grain (m/s, default 0.005)")


def main():
    return ir.analysis_main(__doc__, run, _args)


if __name__ == "__main__":
    main()
