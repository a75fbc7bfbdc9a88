#!/usr/bin/python3
"""Summarise elbow_flow runs: time-averaged pressure drops and axial-velocity profiles.

Usage: summarize.py OUT_DIR [OUT_DIR ...] --average-from-flow-throughs 1 --results DIR

For each folder of post.py's measurements (post.py RUN OUT, from an `ibdem run` of
cases/elbow_fluid.toml; or a folder of the former driver elbow_flow) it reads series.csv and
profiles.csv, averages the series over t >= (flow-throughs) * 0.2304 m / U (the drops across
the two averaging regions: from the series' plane pressures where it has them, the driver's;
else from planes_mean.csv, the time means over the run's own averaging window), and writes to
DIR: summary.csv (one row per U:
mean and standard deviation of the inlet-outlet pressure drop and of the drops across the two
averaging regions of the paper, with the straight-pipe Poiseuille drop for comparison),
profiles_U*.csv (copies) and profiles.png (axial velocity over U on the two diameters of the
six stations of profiles.csv). The figures of docs/validation/elbow_flow.md: plot_elbow.py.
Uses Debian's python3 (numpy, matplotlib).
"""
import csv
import math
import os
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from ibdem.reader import read_csv_table  # noqa: E402

L_CENTRELINE = 0.0635 + 0.5 * math.pi * 0.0254 + 0.127  # m (DESIGN §2)
D = 0.0254
MU = 1.0e-3
RHO = 1000.0


def read_series(path):
    return read_csv_table(path)  # the package's reader (python/ibdem)


def main(argv):
    dirs, flow_throughs, results = [], 1.0, "results"
    i = 0
    while i < len(argv):
        if argv[i] == "--average-from-flow-throughs":
            flow_throughs = float(argv[i + 1])
            i += 2
        elif argv[i] == "--results":
            results = argv[i + 1]
            i += 2
        else:
            dirs.append(argv[i])
            i += 1
    os.makedirs(results, exist_ok=True)
    summary = []
    profiles = {}
    for d in dirs:
        s = read_series(os.path.join(d, "series.csv"))
        U = round(s["Q_in"][-1] / (0.25 * math.pi * D**2), 6)  # the inlet carries U pi D^2 / 4
        t0 = flow_throughs * L_CENTRELINE / U
        sel = s["t"] >= t0
        dp = s["dp_inlet_outlet"][sel]
        if "p_x1.5D" in s:
            dp_h = (s["p_x1.5D"] - s["p_x2.5D"])[sel]
            dp_v = (s["p_z4D_below_outlet"] - s["p_z3D_below_outlet"])[sel]
        else:  # post.py: the time means of the plane pressures (fluid_mean.vti)
            pm = {r["plane"]: float(r["p_mean_Pa"])
                  for r in csv.DictReader(open(os.path.join(d, "planes_mean.csv")))}
            dp_h = np.array([pm["p_x1.5D"] - pm["p_x2.5D"]])
            dp_v = np.array([pm["p_z4D_below_outlet"] - pm["p_z3D_below_outlet"]])
        poiseuille = 32.0 * MU * U / D**2  # Pa/m
        summary.append({
            "U_m_per_s": U,
            "Re": RHO * U * D / MU,
            "t_end_s": s["t"][-1],
            "average_from_s": t0,
            "samples": int(sel.sum()),
            "dp_inlet_outlet_mean_Pa": dp.mean(),
            "dp_inlet_outlet_std_Pa": dp.std(),
            "dp_poiseuille_straight_same_length_Pa": poiseuille * L_CENTRELINE,
            "dpdx_horizontal_region_mean_Pa_per_m": dp_h.mean() / D,
            "dpdz_vertical_region_mean_Pa_per_m": dp_v.mean() / D,
            "dpdx_poiseuille_Pa_per_m": poiseuille,
            "loss_coefficient_excess_K": (dp.mean() - poiseuille * L_CENTRELINE) / (0.5 * RHO * U**2),
        })
        dst = os.path.join(results, "profiles_U%.2f.csv" % U)
        shutil.copy(os.path.join(d, "profiles.csv"), dst)
        with open(os.path.join(d, "profiles.csv")) as f:
            profiles[U] = list(csv.DictReader(f))
    with open(os.path.join(results, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(summary[0].keys()))
        w.writeheader()
        for r in summary:
            w.writerow(r)
    for r in summary:
        print(" | ".join("%s=%.4g" % (k, v) for k, v in r.items()))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        # profiles.csv (elbow_flow, analysis/pipe_sections): per station, the axial velocity on
        # the bend-plane and the across diameters; the older format had one line per profile
        old = any("profile" in rows[0] for rows in profiles.values() if rows)
        key = "profile" if old else "station"
        names = []
        for rows in profiles.values():
            for r in rows:
                if r[key] not in names:
                    names.append(r[key])
        fig, axes = plt.subplots(2, 3, figsize=(12, 7))
        for ax, name in zip(axes.flat, names):
            for U, rows in sorted(profiles.items()):
                for dia, style in ((None, "o-"),) if old else (("bend_plane", "-"), ("across", "--")):
                    if old:
                        pts = [(float(r["coordinate_m"]), float(r["velocity_m_per_s"]) / U)
                               for r in rows if r["profile"] == name and r["fluid"] == "1"]
                    else:
                        pts = [(float(r["r_over_R"]), float(r["u_axial_over_U"]))
                               for r in rows if r["station"] == name and r["diameter"] == dia]
                    if pts:
                        x, v = zip(*pts)
                        label = "U = %.2f m/s" % U + ("" if old else " " + dia)
                        ax.plot(x, v, style, ms=3, label=label)
            ax.set_title(name, fontsize=9)
            ax.set_xlabel("m" if old else "r / R (bend plane: > 0 toward the outer wall)")
            ax.set_ylabel("axial velocity / U")
            ax.grid(True, alpha=0.3)
        axes.flat[0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(results, "profiles.png"), dpi=110)
    except ImportError:
        pass


if __name__ == "__main__":
    main(sys.argv[1:])
