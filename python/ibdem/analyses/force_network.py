"""The contact-force network at 1 s intervals (the paper's Fig. 10b: "snapshots of the network of
contact forces for Case II. Time interval between each frame is 1 s and the magnitude is in N").

Input: vtk/contacts_<step>.vtp (contacts.pvd): one line cell per contact, from the centre of
grain i to the centre of grain j (grain-grain) or to the wall contact point (grain-wall), with
the signed normal force `normal_force` (N, positive = repulsive). Snapshot times: every --every
seconds (default 1 s) from 0 to the end, each from the contact output nearest that time.
Drawing: side view x-z (projection along y) with the pipe outline in y = 0; each contact a line
coloured by |normal force| (viridis, one colour scale for all snapshots, from 0 to F_max = the
99th percentile of |F_n| over the contacts drawn, so that one impact does not wash out the
network; larger forces get the top colour) and of width 0.3 + 2.7 min(|F_n| / F_max, 1) points;
grain-wall contacts dashed.

Outputs: force_network.csv (per snapshot: time, contacts_grain_grain, contacts_grain_wall,
mean_fn_grain_grain, max_fn_grain_grain, mean_fn_grain_wall, max_fn_grain_wall, sum_fn, in N),
force_network.png.
"""
import math
import os
import sys

import numpy as np

from ibdem import reader as ir

NAME = "force_network"


def run(run, out, every=1.0):
    cframes = run.contact_frames()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    rows = []
    if not cframes:
        raise ir.Skip("no contact files (contacts.pvd empty or absent: output.vtk = false?)")
    t_end = cframes[-1].time
    times = [k * every for k in range(int(math.floor(t_end / every + 1e-9)) + 1)]
    chosen = [min(cframes, key=lambda c: abs(c.time - t)) for t in times]
    allf = np.concatenate([np.abs(c.normal_force) for c in chosen] + [np.zeros(1)])
    fmax = max(float(np.percentile(allf, 99.0)), 1e-30)  # robust: one impact can dominate
    ncol = min(len(chosen), 6)
    nrow = int(math.ceil(len(chosen) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(2.2 * ncol, 3.2 * nrow), squeeze=False)
    for ax in axes.flat:
        ax.set_visible(False)
    norm = matplotlib.colors.Normalize(0.0, fmax)
    cmap = matplotlib.colormaps["viridis"]
    for ax, c in zip(axes.flat, chosen):
        f = np.abs(c.normal_force)
        gg, gw = c.wall == 0, c.wall == 1

        def stats(m):
            return (float(f[m].mean()) if m.any() else float("nan"),
                    float(f[m].max()) if m.any() else float("nan"))
        rows.append([c.time, int(gg.sum()), int(gw.sum()), *stats(gg), *stats(gw),
                     float(c.normal_force.sum())])
        ax.set_visible(True)
        run.pipe.draw_xz(ax, color="0.5", lw=0.8)
        order = np.argsort(f)
        seg = np.stack([c.p0[:, [0, 2]], c.p1[:, [0, 2]]], axis=1)[order]
        lc = LineCollection(seg, colors=cmap(norm(f[order])),
                            linewidths=0.3 + 2.7 * np.minimum(f[order] / fmax, 1.0),
                            linestyles=["--" if w else "-" for w in c.wall[order]])
        ax.add_collection(lc)
        ax.set_title(f"t = {c.time:.2f} s, {len(f)} contacts", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.xaxis.label.set_size(7)
        ax.yaxis.label.set_size(7)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    cax = fig.add_axes([0.3, 0.07, 0.4, 0.015])
    fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), cax=cax,
                 orientation="horizontal", label="|normal force| (N)")
    fig.savefig(os.path.join(out, NAME + ".png"), dpi=150)
    plt.close(fig)
    ir.write_csv(os.path.join(out, NAME + ".csv"),
                 ["time", "contacts_grain_grain", "contacts_grain_wall", "mean_fn_grain_grain",
                  "max_fn_grain_grain", "mean_fn_grain_wall", "max_fn_grain_wall", "sum_fn"],
                 rows)
    return [("force_network_snapshots", len(rows), "-", f"snapshot times, every {every} s"),
            ("force_network_fn_scale", fmax, "N", "99th percentile of |F_n| over the snapshots "
             "(top of the colour scale)"),
            ("force_network_max_fn", float(allf.max()), "N",
             "largest |normal force| over the snapshots")]


def _args(ap):
    ap.add_argument("--every", type=float, default=1.0, help="seconds between snapshots")


def main():
    return ir.analysis_main(__doc__, run, _args)


if __name__ == "__main__":
    main()
