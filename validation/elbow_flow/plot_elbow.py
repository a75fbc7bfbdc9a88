#!/usr/bin/env python3
"""plot_elbow.py: figures and summary of the elbow-flow runs (docs/validation/elbow_flow.md).

Reads, from --docs, the CSVs that run_all.sh copies there (profiles_U*.csv, pressure_drop_U*.csv,
dean_exit_U*.csv, dean_summary_U*.csv, slice_y0_U*.csv) and writes into the same folder:
  profiles.png   axial velocity / U on the two diameters at the six stations, three U
  plane_y0.png   time-averaged speed / U in the plane y = 0 with the pipe outline (paper Fig. 12
                 without grains)
  dean_exit.png  secondary (Dean) flow at the elbow exit: in-plane velocity over axial velocity
  summary.csv    per U: Re, De, pressure drop, axial maximum and Dean-cell strength per station
Run with Debian's python (/usr/bin/python3: numpy, matplotlib), headless (Agg).
"""
import argparse
import csv
import math
import os

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "scripts"))
import docs_gen as dg  # noqa: E402

D = 0.0254  # m, pipe diameter (DESIGN §2)
R = D / 2
RC = D  # bend centreline radius
RHO, MU = 1000.0, 1e-3  # water (paper, Table 4)
STATIONS = ["x=1.5D", "x=2.4D", "exit", "exit+1D", "exit+2D", "exit+4D"]
LABELS = {"x=1.5D": "x = 1.5 D", "x=2.4D": "x = 2.4 D", "exit": "elbow exit",
          "exit+1D": "exit + 1 D", "exit+2D": "exit + 2 D", "exit+4D": "exit + 4 D"}


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows


def col(rows, key, cast=float):
    return np.array([cast(r[key]) for r in rows])


def profiles_figure(docs, us):
    fig, axes = plt.subplots(2, 6, figsize=(18, 6.2), sharey=True)
    for U in us:
        rows = read(os.path.join(docs, f"profiles_U{U}.csv"))
        for j, st in enumerate(STATIONS):
            for i, dia in enumerate(["bend_plane", "across"]):
                sel = [r for r in rows if r["station"] == st and r["diameter"] == dia]
                ax = axes[i, j]
                r, u, w = col(sel, "r_over_R"), col(sel, "u_axial_over_U"), col(sel, "weight")
                line, = ax.plot(r, u, label=f"U = {U} m/s")
                # near the wall (stencil not all fluid) the sample is first order: open circles
                near = w < 0.999
                ax.plot(r[near], u[near], "o", mfc="none", ms=4, color=line.get_color())
    for j, st in enumerate(STATIONS):
        axes[0, j].set_title(LABELS[st])
        axes[1, j].set_xlabel("r / R")
        for i in range(2):
            axes[i, j].axhline(0, color="0.6", lw=0.6)
            axes[i, j].set_xlim(-1, 1)
            axes[i, j].grid(alpha=0.3)
    axes[0, 0].set_ylabel("bend plane y = 0\n$u_{axial}$ / U  (r > 0: outer wall)")
    axes[1, 0].set_ylabel("across (along y)\n$u_{axial}$ / U")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle("Time-averaged axial velocity on the two diameters of six cross-sections "
                 "(water, h = 1 mm; open circles: within about h of the wall, first order)")
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "profiles.png"), dpi=110)
    plt.close(fig)


def pipe_outline(ax):
    """The elbow's walls in the plane y = 0 (m): horizontal leg, bend, vertical leg."""
    xb, zc = 2.5 * D, RC
    kw = dict(color="k", lw=1.0)
    ax.plot([0, xb], [-R, -R], **kw)
    ax.plot([0, xb], [R, R], **kw)
    th = np.linspace(0, np.pi / 2, 100)
    for rad in (RC - R, RC + R):
        ax.plot(xb + rad * np.sin(th), zc - rad * np.cos(th), **kw)
    zt = RC + 5 * D
    ax.plot([xb + RC - R] * 2, [zc, zt], **kw)
    ax.plot([xb + RC + R] * 2, [zc, zt], **kw)


def station_lines(ax):
    kw = dict(color="w", lw=0.8, ls="--")
    for x in (1.5 * D, 2.4 * D):
        ax.plot([x, x], [-R, R], **kw)
    for dz in (0, 1, 2, 4):
        z = RC + dz * D
        ax.plot([2.5 * D + RC - R, 2.5 * D + RC + R], [z, z], **kw)


def plane_figure(docs, us):
    fig, axes = plt.subplots(1, len(us), figsize=(4.6 * len(us), 6.4))
    axes = np.atleast_1d(axes)
    for ax, U in zip(axes, us):
        rows = read(os.path.join(docs, f"slice_y0_U{U}.csv"))
        i, k = col(rows, "i", int), col(rows, "k", int)
        x, z = col(rows, "x_m"), col(rows, "z_m")
        sp = col(rows, "speed_over_U")
        ux, uz = col(rows, "ux_m_per_s"), col(rows, "uz_m_per_s")
        ni, nk = i.max() - i.min() + 1, k.max() - k.min() + 1
        img = np.full((nk, ni), np.nan)
        img[k - k.min(), i - i.min()] = sp
        h = np.min(np.diff(np.unique(x)))
        ext = [x.min() - h / 2, x.max() + h / 2, z.min() - h / 2, z.max() + h / 2]
        im = ax.imshow(img, origin="lower", extent=ext, cmap="viridis", vmin=0, vmax=2.0)
        # in-plane arrows every 4th point
        sel = (i % 4 == 0) & (k % 4 == 0)
        ax.quiver(x[sel], z[sel], ux[sel], uz[sel], color="w", scale=20 * float(U), width=0.003)
        pipe_outline(ax)
        station_lines(ax)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_title(f"U = {U} m/s, Re = {RHO * float(U) * D / MU:.0f}")
    axes[0].set_ylabel("z (m)")
    fig.colorbar(im, ax=list(axes), shrink=0.8, label="|u| / U (time average)")
    fig.suptitle("Plane y = 0: time-averaged speed and velocity (no grains; dashed: stations)")
    fig.savefig(os.path.join(docs, "plane_y0.png"), dpi=110, bbox_inches="tight")
    plt.close(fig)


def dean_figure(docs, us):
    fig, axes = plt.subplots(1, len(us), figsize=(5.6 * len(us), 5.2))
    axes = np.atleast_1d(axes)
    for ax, Us in zip(axes, us):
        U = float(Us)
        rows = read(os.path.join(docs, f"dean_exit_U{Us}.csv"))
        a, b = col(rows, "a_over_R"), col(rows, "b_over_R")
        ub, uc, ua = col(rows, "u_bend_m_per_s"), col(rows, "u_across_m_per_s"), col(
            rows, "u_axial_m_per_s")
        n = len(np.unique(np.round(a, 6)))
        av = -1.0 + (np.arange(n) + 0.5) * 2.0 / n  # the section grid (pipe_sections.hpp)
        bv = av
        # the full n x n section grid (points outside the pipe are absent from the CSV)
        A, B = np.meshgrid(av, bv)
        UA = np.full(A.shape, np.nan)
        UB, UC = np.zeros(A.shape), np.zeros(A.shape)
        ia = np.rint((a + 1.0) * n / 2.0 - 0.5).astype(int)
        ib = np.rint((b + 1.0) * n / 2.0 - 0.5).astype(int)
        UA[ib, ia] = ua / U
        UB[ib, ia] = ub / U
        UC[ib, ia] = uc / U
        im = ax.pcolormesh(A, B, UA, shading="nearest", cmap="viridis", vmin=0, vmax=2.0)
        ax.streamplot(av, bv, UB, UC, color="w", density=1.1, linewidth=0.7, arrowsize=0.8)
        sel = (ia % 3 == 1) & (ib % 3 == 1)
        ax.quiver(a[sel], b[sel], ub[sel] / U, uc[sel] / U, color="r", scale=3.0, width=0.004)
        th = np.linspace(0, 2 * np.pi, 200)
        ax.plot(np.cos(th), np.sin(th), "k", lw=1)
        ax.set_aspect("equal")
        ax.set_xlim(-1.05, 1.05)
        ax.set_ylim(-1.05, 1.05)
        ax.set_xlabel("a / R  (inner wall < | > outer wall)")
        ax.set_title(f"U = {Us} m/s, De = {RHO * U * D / MU * math.sqrt(D / (2 * RC)):.0f}")
    axes[0].set_ylabel("b / R  (along y)")
    fig.colorbar(im, ax=list(axes), shrink=0.8, label="$u_{axial}$ / U")
    fig.suptitle("Elbow exit, seen from downstream (the flow toward the viewer): time-averaged "
                 "secondary (Dean) flow on a 41 x 41 grid\n(white: streamlines of the in-plane field; red: in-plane "
                 "velocity / U; colour: axial velocity / U)")
    fig.savefig(os.path.join(docs, "dean_exit.png"), dpi=110, bbox_inches="tight")
    plt.close(fig)


def summary(docs, us):
    out = []
    for U in us:
        Uf = float(U)
        pd = read(os.path.join(docs, f"pressure_drop_U{U}.csv"))[0]
        prof = read(os.path.join(docs, f"profiles_U{U}.csv"))
        dean = {r["station"]: r for r in read(os.path.join(docs, f"dean_summary_U{U}.csv"))}
        Re = RHO * Uf * D / MU
        row = {"U_m_per_s": U, "Re": f"{Re:.0f}", "De": f"{Re * math.sqrt(D / (2 * RC)):.0f}",
               "dp_mean_Pa": pd["dp_mean_Pa"], "dp_std_Pa": pd["dp_std_Pa"],
               "dp_over_half_rho_U2": pd["dp_mean_over_half_rho_U2"],
               "samples": pd["samples"], "average_from_s": pd["average_from_s"],
               "t_end_s": pd["t_end_s"]}
        for st in STATIONS:
            sel = [r for r in prof if r["station"] == st and r["diameter"] == "bend_plane"]
            u = col(sel, "u_axial_over_U")
            r = col(sel, "r_over_R")
            m = int(np.argmax(u))
            row[f"{st}_axial_max_over_U"] = f"{u[m]:.3f}"
            row[f"{st}_axial_max_at_r_over_R"] = f"{r[m]:.2f}"
            row[f"{st}_axial_min_over_U"] = f"{u.min():.3f}"
            d = dean[st]
            row[f"{st}_dean_max_over_U"] = f"{float(d['max_inplane_over_U']):.3f}"
            row[f"{st}_dean_max_at_a_over_R"] = f"{float(d['a_at_max_over_R']):.2f}"
            row[f"{st}_dean_max_at_b_over_R"] = f"{float(d['b_at_max_over_R']):.2f}"
            row[f"{st}_dean_mean_over_U"] = f"{float(d['mean_inplane_over_U']):.3f}"
        # the Dean cells' centres at the elbow exit: the extrema, in each half (b > 0, b < 0), of
        # psi(a, b) = -int_{-R}^{a} u_across da' (a stream function of the in-plane field where
        # it is divergence-free; psi = 0 on the wall point a = -sqrt(R^2 - b^2))
        dx = read(os.path.join(docs, f"dean_exit_U{U}.csv"))
        a, b = col(dx, "a_over_R"), col(dx, "b_over_R")
        ub = col(dx, "u_across_m_per_s")
        n = len(np.unique(np.round(a, 6)))
        ia = np.rint((a + 1.0) * n / 2.0 - 0.5).astype(int)
        ib = np.rint((b + 1.0) * n / 2.0 - 0.5).astype(int)
        UB = np.zeros((n, n))
        UB[ib, ia] = ub
        psi = -np.cumsum(UB, axis=1) * (2.0 * R / n)
        ps = psi[ib, ia]
        # the largest in-plane speed away from the wall (stencil all fluid)
        w, sp = col(dx, "weight"), col(dx, "u_inplane_over_U")
        inner = np.flatnonzero(w >= 0.999)
        m = inner[np.argmax(sp[inner])]
        row["exit_dean_interior_max_over_U"] = f"{sp[m]:.3f}"
        row["exit_dean_interior_max_at_a_over_R"] = f"{a[m]:.2f}"
        row["exit_dean_interior_max_at_b_over_R"] = f"{b[m]:.2f}"
        for name, half in (("upper", b > 0.0), ("lower", b < 0.0)):
            m = np.flatnonzero(half)[np.argmax(np.abs(ps[half]))]
            row[f"exit_cell_{name}_a_over_R"] = f"{a[m]:.2f}"
            row[f"exit_cell_{name}_b_over_R"] = f"{b[m]:.2f}"
        out.append(row)
    with open(os.path.join(docs, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(out[0].keys()))
        w.writeheader()
        w.writerows(out)
    # markdown tables for docs/validation/elbow_flow.md, printed and written to tables.md (a
    # generated page with the provenance of the stored runs: provenance.txt, timing_U*.txt)
    md = []

    def out_md(line=""):
        print(line)
        md.append(line)
    prov = dg.read_kv(os.path.join(docs, "provenance.txt"))
    threads = sorted({dg.read_kv(os.path.join(docs, f"timing_U{u}.txt"), " ").get("threads", "?")
                      for u in us})
    out_md("# Elbow flow: the tables of the stored runs")
    out_md()
    out_md("Generated — do not edit by hand — by `validation/elbow_flow/plot_elbow.py --docs "
           "docs/validation/elbow_flow` (run by `validation/elbow_flow/run_all.sh` and "
           "`scripts/regenerate_docs.sh`) from the CSVs in docs/validation/elbow_flow/; "
           "validation/elbow_flow.md quotes them. " + dg.provenance_line(prov)
           + f" Threads per run (timing_U*.txt): {', '.join(threads)}.")
    out_md()
    out_md("| U (m/s) | Re | De | Δp inlet–outlet (Pa), mean ± std | Δp / (½ρU²) | samples |")
    out_md("|---|---|---|---|---|---|")
    for r in out:
        out_md(f"| {r['U_m_per_s']} | {r['Re']} | {r['De']} | {float(r['dp_mean_Pa']):.3f} ± "
              f"{float(r['dp_std_Pa']):.3f} | {float(r['dp_over_half_rho_U2']):.2f} | "
              f"{r['samples']} |")
    out_md()
    for r in out:
        out_md(f"U = {r['U_m_per_s']}: exit cell centres (a, b)/R = "
              f"({r['exit_cell_upper_a_over_R']}, {r['exit_cell_upper_b_over_R']}), "
              f"({r['exit_cell_lower_a_over_R']}, {r['exit_cell_lower_b_over_R']}); largest "
              f"in-plane speed away from the wall {r['exit_dean_interior_max_over_U']} U at "
              f"({r['exit_dean_interior_max_at_a_over_R']}, "
              f"{r['exit_dean_interior_max_at_b_over_R']})")
    out_md()
    out_md("| station | " + " | ".join(f"U = {r['U_m_per_s']}: max u/U at r/R; min u/U"
                                       for r in out) + " |")
    out_md("|---|" + "---|" * len(out))
    for st in STATIONS:
        out_md(f"| {LABELS[st]} | " + " | ".join(
            f"{r[st + '_axial_max_over_U']} at {r[st + '_axial_max_at_r_over_R']}; "
            f"{r[st + '_axial_min_over_U']}" for r in out) + " |")
    out_md()
    out_md("| station | " + " | ".join(f"U = {r['U_m_per_s']}: max in-plane / U at (a, b)/R; "
                                       "mean / U" for r in out) + " |")
    out_md("|---|" + "---|" * len(out))
    for st in STATIONS:
        out_md(f"| {LABELS[st]} | " + " | ".join(
            f"{r[st + '_dean_max_over_U']} at ({r[st + '_dean_max_at_a_over_R']}, "
            f"{r[st + '_dean_max_at_b_over_R']}); {r[st + '_dean_mean_over_U']}"
            for r in out) + " |")
    with open(os.path.join(docs, "tables.md"), "w") as f:
        f.write("\n".join(md).rstrip("\n") + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--docs", required=True)
    ap.add_argument("--us", nargs="+", default=["0.06", "0.08", "0.10"])
    args = ap.parse_args()
    profiles_figure(args.docs, args.us)
    plane_figure(args.docs, args.us)
    dean_figure(args.docs, args.us)
    summary(args.docs, args.us)


if __name__ == "__main__":
    main()
