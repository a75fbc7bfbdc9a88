#!/usr/bin/python3
"""post.py: the elbow-flow measurements from an `ibdem run` of cases/elbow_fluid.toml (water
alone in the paper's elbow): what the former driver elbow_flow.cpp computed beyond the run,
from the run folder's fluid_mean.vti (the time-averaged field) and series.csv, in the driver's
files and formats (6 significant digits), so that run_all.sh and plot_elbow.py read them as
before:

  profiles.csv       axial velocity (m/s and over U) on the two diameters (bend_plane: in
                     y = 0, r > 0 toward the outer wall of the bend; across: along y) of the
                     stations x = 1.5 D, 2.4 D, the elbow exit, 1, 2 and 4 D after it
                     (--profile-points per diameter, default 51);
  dean.csv           the velocity in the section frame (e_bend, e_across, tangent) on a
                     --dean-points^2 grid (default 41) over the same sections, points inside;
  dean_summary.csv   per station: largest in-plane speed over U and where, mean in-plane and
                     axial speed over U;
  pressure_drop.csv  the inlet-outlet pressure drop (first and last cell layers) over the
                     averaging window: mean, standard deviation, min, max, over 1/2 rho U^2
                     (from series.csv's pressure_drop, one row per fluid step: the case writes
                     output.every = time.fluid_step);
  slice_y0.csv       the plane y = 0 on the cell-centre lines: the mean velocity there and the
                     mean pressure of the fluid cells of the two layers beside y = 0;
  series.csv         t, dt, Poisson iterations and residual, max divergence, inlet and outlet
                     flux, pressure drop, kinetic energy, every --report-every fluid steps (the
                     driver's plane-mean pressures at x = 1.5 D, 2.5 D, 4 D and 3 D below the
                     outlet are not in a run's series: left out; their time means are in
                     planes_mean.csv);
  planes_mean.csv    the time-averaged plane-mean pressure (the mean over the fluid cells of
                     a cell layer, as the driver's series) at the inlet layer, x = 1.5 D,
                     2.5 D, 4 D and 3 D below the outlet, the outlet layer, from fluid_mean.vti
                     (the layers' means of the mean pressure: the time means of the driver's
                     columns over the averaging window);
  options.txt, timing.txt.

The velocity is sampled as the driver did (src/analysis/mac_sampler, pipe_sections): on the MAC
faces, which ibdem.mac_sampler recovers exactly from the cell-centred means of fluid_mean.vti,
masked to the fluid (first order within about h of the wall: the weight column < 1).

  post.py RUN OUT [--report-every 10] [--profile-points 51] [--dean-points 41]
"""
import argparse
import json
import math
import os
import re
import sys
import tomllib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from ibdem.mac_sampler import MacField  # noqa: E402
from ibdem.pipe import PipeGeometry  # noqa: E402
from ibdem.pipe_sections import (elbow_profile_stations, sample_diameters,  # noqa: E402
                                 sample_secondary, summarize)
from ibdem.reader import read_csv_table, read_vti  # noqa: E402

import numpy as np  # noqa: E402


def g(v):
    """A number as the driver's std::ostream wrote it (6 significant digits)."""
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    return "%.6g" % float(v)


def axis_side(t):
    t = np.asarray(t, float)
    a = int(np.argmax(np.abs(t)))
    if abs(abs(t[a]) - 1.0) > 1e-9:
        raise ValueError("the pipe's open ends must lie along coordinate axes")
    return a, 1 if t[a] > 0 else 0


def duration(text):
    """Seconds of a log's duration text: "30.2s", "1m50s", "2h03m10s"."""
    m = re.fullmatch(r"(?:(\d+)h)?(?:(\d+)m)?([\d.]+)s", text)
    return 3600.0 * int(m.group(1) or 0) + 60.0 * int(m.group(2) or 0) + float(m.group(3))


def box_faces(pipe):
    """(axis, side) of the inlet and outlet faces of the pipe's box (fluid/pipe_grid.cpp)."""
    a_in, s_in = axis_side(pipe.segments[0].t0)
    last = pipe.segments[-1]
    _, t_end = last.point(last.length)
    a_out, s_out = axis_side(np.asarray(t_end).reshape(3))
    return (a_in, 1 - s_in), (a_out, s_out)


def write_rows(path, header, rows):
    with open(path, "w") as f:
        f.write(header + "\n")
        for r in rows:
            f.write(",".join(x if isinstance(x, str) else g(x) for x in r) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", help="the ibdem run folder (cases/elbow_fluid.toml)")
    ap.add_argument("out", help="folder for the measurement files")
    ap.add_argument("--report-every", type=int, default=10,
                    help="fluid steps between the rows of series.csv")
    ap.add_argument("--profile-points", type=int, default=51)
    ap.add_argument("--dean-points", type=int, default=41)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)

    case = tomllib.load(open(os.path.join(a.run, "case.toml"), "rb"))
    pipe = PipeGeometry.from_case(case)
    inlet = case["inlet"]
    if inlet.get("schedule"):
        sys.exit("post.py: the inlet speed is scheduled; the profiles are normalised by one U")
    U = float(inlet["velocity"])
    rho, mu = float(case["fluid"]["density"]), float(case["fluid"]["viscosity"])
    dt = float(case["time"]["fluid_step"])
    D, R = pipe.diameter, pipe.radius

    img = read_vti(os.path.join(a.run, "fluid_mean.vti"))
    inlet_face, outlet_face = box_faces(pipe)
    field = MacField.from_image(img, inlet=inlet_face, outlet=outlet_face)
    h = field.h
    nx, ny, nz = field.n
    fluid_cells = int(field.fluid.sum())
    print(f"post.py: {a.run}: box {nx} x {ny} x {nz}, {fluid_cells} fluid cells, faces "
          f"recovered (closed-run residual {field.residual:.1e} m/s)")

    # profiles, secondary flow and its summary at the stations
    prof, dean, dsum = [], [], []
    for name, s in elbow_profile_stations(pipe):
        d = sample_diameters(pipe, field, s, a.profile_points)
        for which in ("bend_plane", "across"):
            p = d[which]
            for m in range(len(p["r"])):
                prof.append([name, s, which, p["r"][m], p["r"][m] / R, p["x"][m][0],
                             p["x"][m][1], p["x"][m][2], p["axial"][m], p["axial"][m] / U,
                             p["weight"][m]])
        sf = sample_secondary(pipe, field, s, a.dean_points)
        for m in np.flatnonzero(sf["inside"]):
            dean.append([name, s, sf["a"][m], sf["b"][m], sf["a"][m] / R, sf["b"][m] / R,
                         sf["x"][m][0], sf["x"][m][1], sf["x"][m][2], sf["u_bend"][m],
                         sf["u_across"][m], sf["u_axial"][m],
                         math.hypot(sf["u_bend"][m], sf["u_across"][m]) / U, sf["weight"][m]])
        sm = summarize(sf)
        dsum.append([name, s, sm["max_speed"], sm["max_speed"] / U, sm["a_at_max"] / R,
                     sm["b_at_max"] / R, sm["mean_speed"] / U, sm["mean_axial"] / U,
                     sm["points"]])
        centre, _ = field.velocity(d["frame"][0][None, :])
        print(f"{name:8s} s = {s:.4f} m: centre axial {float(centre[0] @ d['frame'][1]):.4f} "
              f"m/s, secondary max {sm['max_speed'] / U:.4f} U at (a, b) = "
              f"({sm['a_at_max'] / R:.2f}, {sm['b_at_max'] / R:.2f}) R, mean "
              f"{sm['mean_speed'] / U:.4f} U")
    write_rows(os.path.join(a.out, "profiles.csv"),
               "station,s_m,diameter,r_m,r_over_R,x_m,y_m,z_m,u_axial_m_per_s,u_axial_over_U,"
               "weight", prof)
    write_rows(os.path.join(a.out, "dean.csv"),
               "station,s_m,a_m,b_m,a_over_R,b_over_R,x_m,y_m,z_m,u_bend_m_per_s,"
               "u_across_m_per_s,u_axial_m_per_s,u_inplane_over_U,weight", dean)
    write_rows(os.path.join(a.out, "dean_summary.csv"),
               "station,s_m,max_inplane_m_per_s,max_inplane_over_U,a_at_max_over_R,"
               "b_at_max_over_R,mean_inplane_over_U,mean_axial_over_U,points", dsum)

    # the pressure drop over the averaging window, one sample per fluid step
    se = read_csv_table(os.path.join(a.run, "series.csv"))
    steps = np.rint(se["time"] / dt).astype(np.int64)
    t0 = float(case["output"].get("average_start", math.inf))
    # the averages' first fluid step, as the run counts it (io::average_first_step)
    first = max(1, math.ceil(t0 / dt - 1e-9)) if math.isfinite(t0) else steps.max() + 1
    win = steps >= first
    dps = [float(v) for v in se["pressure_drop"][win]]
    win_steps = steps[win]
    if len(win_steps) > 1 and np.any(np.diff(win_steps) != 1):
        print("post.py: series.csv has not every fluid step in the window (output.every > "
              "time.fluid_step): the pressure-drop statistics use its rows only")
    if dps:
        n = len(dps)
        s1 = s2 = 0.0
        for v in dps:  # in order, as the driver summed
            s1 += v
            s2 += v * v
        mean = s1 / n
        std = math.sqrt(max(0.0, s2 / n - mean * mean))
        t_first, t_last = float(se["time"][win][0]), float(se["time"][win][-1])
        write_rows(os.path.join(a.out, "pressure_drop.csv"),
                   "U_m_per_s,Re,h_m,average_from_s,t_end_s,samples,dp_mean_Pa,dp_std_Pa,"
                   "dp_min_Pa,dp_max_Pa,dp_mean_over_half_rho_U2",
                   [[U, rho * U * D / mu, h, t_first, t_last, n, mean, std, min(dps), max(dps),
                     mean / (0.5 * rho * U * U)]])
        print(f"pressure drop inlet-outlet: {mean:.4f} +- {std:.4f} Pa over {n} steps from "
              f"t = {t_first:.4f} s")

    # the plane y = 0 on the cell-centre lines
    jy = int(np.clip(math.floor((0.0 - field.origin[1]) / h), 0, ny - 1))
    pm = np.transpose(img.arrays["mean_pressure"], (2, 1, 0))
    ii, kk = np.meshgrid(np.arange(nx), np.arange(nz), indexing="xy")  # i fastest
    ii, kk = ii.ravel(), kk.ravel()
    pts = np.stack([field.origin[0] + (ii + 0.5) * h, np.zeros(len(ii)),
                    field.origin[2] + (kk + 0.5) * h], axis=1)
    u, w = field.velocity(pts)
    psum = np.zeros(len(ii))
    pn = np.zeros(len(ii))
    for j in (jy - 1, jy):
        if j >= 0:
            fl = field.fluid[ii, j, kk]
            psum += np.where(fl, pm[ii, j, kk], 0.0)
            pn += fl
    p = np.where(pn > 0, psum / np.maximum(pn, 1), 0.0)
    inside = pipe.query(pts)[1] < 0.0
    rows = [[int(ii[m]), int(kk[m]), pts[m][0], pts[m][2], u[m][0], u[m][1], u[m][2],
             float(np.linalg.norm(u[m])) / U, p[m], w[m]] for m in np.flatnonzero(inside)]
    write_rows(os.path.join(a.out, "slice_y0.csv"),
               "i,k,x_m,z_m,ux_m_per_s,uy_m_per_s,uz_m_per_s,speed_over_U,p_Pa,weight", rows)

    # the time-averaged plane-mean pressures at the driver's planes
    def slot(axis, x):
        return int(np.clip(math.floor((x - field.origin[axis]) / h), 0, field.n[axis] - 1))
    ztop = float(pipe.outlet[2])
    planes = [("p_inlet", 0, 0), ("p_x1.5D", 0, slot(0, 1.5 * D)),
              ("p_x2.5D", 0, slot(0, 2.5 * D)), ("p_z4D_below_outlet", 2, slot(2, ztop - 4 * D)),
              ("p_z3D_below_outlet", 2, slot(2, ztop - 3 * D)), ("p_outlet", 2, nz - 1)]
    prow = []
    for name, axis, k in planes:
        layer = np.take(pm, k, axis=axis)
        fl = np.take(field.fluid, k, axis=axis)
        prow.append([name, axis, k, float(layer[fl].mean()) if fl.any() else math.nan])
    write_rows(os.path.join(a.out, "planes_mean.csv"), "plane,axis,slot,p_mean_Pa", prow)

    # the series, every report_every fluid steps (and the last)
    keep = (steps > 0) & ((steps % a.report_every == 0) | (steps == steps.max()))
    cols = [("time", "t"), ("fluid_dt", "dt"), ("poisson_iterations", "poisson_iterations"),
            ("poisson_residual", "poisson_residual"), ("max_divergence", "max_div"),
            ("flow_rate_inlet", "Q_in"), ("flow_rate_outlet", "Q_out"),
            ("pressure_drop", "dp_inlet_outlet"), ("fluid_kinetic_energy", "kinetic_energy")]
    write_rows(os.path.join(a.out, "series.csv"), ",".join(c[1] for c in cols),
               [[int(se[c][k]) if c == "poisson_iterations" else float(se[c][k])
                 for c, _ in cols] for k in np.flatnonzero(keep)])

    # options and timing
    with open(os.path.join(a.out, "options.txt"), "w") as f:
        f.write(f"U {g(U)}\nh {g(h)}\nt_end {g(case['time']['end'])}\ndt {g(dt)}\n"
                f"adaptive {int(case['fluid']['step_control'] == 'adaptive')}\n"
                f"cfl {g(case['fluid']['cfl'])}\nramp 0\naverage_from {g(t0)}\n"
                f"tol {g(case['fluid']['poisson_tolerance'])}\ngrid {nx} {ny} {nz}\n"
                f"fluid_cells {fluid_cells}\nsource ibdem run ({case.get('title', '')})\n")
    log = open(os.path.join(a.run, "log.txt")).read() if os.path.exists(
        os.path.join(a.run, "log.txt")) else ""
    done = re.findall(r"elapsed ((?:\d+h)?(?:\d+m)?[\d.]+s)", log)
    wall = duration(done[-1]) if done else math.nan
    n_steps = int(steps.max())
    it = se["poisson_iterations"][steps > 0]
    threads = "?"
    pj = os.path.join(a.run, "provenance.json")
    if os.path.exists(pj):
        threads = json.load(open(pj)).get("threads", "?")
    with open(os.path.join(a.out, "timing.txt"), "w") as f:
        f.write(f"steps {n_steps}\nseconds {g(wall)}\nfluid_cells {fluid_cells}\n"
                f"box_cells {nx * ny * nz}\nthreads {threads}\n"
                f"cell_updates_per_s {g(fluid_cells * n_steps / wall)}\n"
                f"mg_iterations_first {int(it[0]) if len(it) else 0}\n"
                f"mg_iterations_mean {g(float(it.mean()) if len(it) else 0.0)}\n")
    if os.path.exists(pj):
        with open(pj) as src, open(os.path.join(a.out, "provenance.json"), "w") as dst:
            dst.write(src.read())


if __name__ == "__main__":
    main()
