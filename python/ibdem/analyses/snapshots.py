"""Lateral snapshots of the grains coloured by insertion second (the paper's Fig. 9: "from t = 0
to 5 s, inserted particles had blue, green, yellow, orange and red colors during 1 s,
respectively, and from 5 s on the inserted particles were white"; case II, one frame per second).

Side view: the plane x-z (the elbow's bend plane, DESIGN §2), looking along +y; every grain is
drawn as a circle of its radius at its centre (x, z), grains farther from the viewer (larger y)
first; the pipe outline is the wall section in y = 0 (pipe_geometry.outline_xz). Colour classes
by insertion time t_ins: [0, 1) s blue, [1, 2) green, [2, 3) yellow, [3, 4) orange, [4, 5) red,
>= 5 s white (black edge). Snapshot times: every --every seconds (default 1 s) from 0 to the end
of the run, each drawn from the particle frame nearest that time.

Outputs: snapshots.csv (time, grains, then the grain count of each colour class: blue, green,
yellow, orange, red, white), snapshots.png (one panel per snapshot time).
"""
import math
import os
import sys

import numpy as np

from ibdem import reader as ir

NAME = "snapshots"
CLASSES = ["blue", "green", "yellow", "orange", "red", "white"]
COLOURS = ["#1f4fff", "#22aa22", "#ffe000", "#ff8c00", "#e00000", "#ffffff"]


def colour_class(t_ins):
    """0..4 for insertion second 0..4, 5 for t >= 5 s (and for grains without a time)."""
    c = np.floor(np.nan_to_num(np.asarray(t_ins, float), nan=99.0)).astype(int)
    return np.clip(c, 0, 5)


def snapshot_times(frames, every):
    t_end = frames[-1].time
    n = int(math.floor(t_end / every + 1e-9))
    return [k * every for k in range(n + 1)]


def draw_grains(ax, x, z, r, colours, order=None):
    from matplotlib.collections import EllipseCollection
    if order is not None:
        x, z, r, colours = x[order], z[order], r[order], [colours[i] for i in order]
    if len(x) == 0:
        return
    ec = EllipseCollection(2 * r, 2 * r, np.zeros(len(r)), units="xy",
                           offsets=np.column_stack([x, z]), offset_transform=ax.transData,
                           facecolors=colours, edgecolors="k", linewidths=0.3)
    ax.add_collection(ec)


def run(run, out, every=1.0):
    frames = run.particle_frames()
    times = snapshot_times(frames, every)
    rows = []
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch
    ncol = min(len(times), 6)
    nrow = int(math.ceil(len(times) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(2.2 * ncol, 3.2 * nrow), squeeze=False)
    for ax in axes.flat:
        ax.set_visible(False)
    for ax, t in zip(axes.flat, times):
        fr = run.frame_at(t, frames)
        cls = colour_class(fr.insertion_time)
        rows.append([t, fr.n] + [int((cls == k).sum()) for k in range(6)])
        ax.set_visible(True)
        run.pipe.draw_xz(ax, lw=0.8)
        order = np.argsort(-fr.x[:, 1])  # far side (large y) first, seen from -y
        draw_grains(ax, fr.x[:, 0], fr.x[:, 2], fr.radius, [COLOURS[c] for c in cls], order)
        ax.set_title(f"t = {fr.time:.2f} s", fontsize=8)
        ax.tick_params(labelsize=6)
        ax.xaxis.label.set_size(7)
        ax.yaxis.label.set_size(7)
    fig.legend(handles=[Patch(facecolor=c, edgecolor="k", label=l) for c, l in
                        zip(COLOURS, ["0-1 s", "1-2 s", "2-3 s", "3-4 s", "4-5 s", "> 5 s"])],
               loc="lower center", ncol=6, fontsize=7, title="inserted", title_fontsize=7)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(os.path.join(out, NAME + ".png"), dpi=150)
    plt.close(fig)
    ir.write_csv(os.path.join(out, NAME + ".csv"), ["time", "grains"] + CLASSES, rows)
    return [("snapshots", len(rows), "-", f"snapshot times, every {every} s")]


def _args(ap):
    ap.add_argument("--every", type=float, default=1.0, help="seconds between snapshots")


def main():
    return ir.analysis_main(__doc__, run, _args)


if __name__ == "__main__":
    main()
