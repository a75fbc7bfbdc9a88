#!/usr/bin/python3
"""post.py: one fixed-sphere run folder of `ibdem run` -> RUN/summary.txt, in the format and
precision of the old driver (drag_sphere.cpp, removed), which summarize.py and convergence.py read.

From the run folder: traces.csv (the held sphere, one row per fluid sub-step: the fluid's force
fluid_fx, fluid_fy, fluid_fz), case.toml (the set-up: d, U, rho, mu, the box, the sphere's
position, the steady stop), series.csv (the pressure solve's iterations per outer step) and
log.txt (wall times, the stop condition). As the driver:
  C_D = F_x / (1/2 rho U^2 pi d^2 / 4),  C_L,y = F_y / (same),  C_L,z = F_z / (same);
the reported C_D is the time average, each sample weighted by its step, over the last --avg d/U
(a steady stop: over the last min(avg, stop.steady_window) d/U, the settled window), with its
minimum, maximum and standard deviation there. Re = rho U d / mu; the domain in diameters and
the sphere's offset from the cell vertex (in h) are read back from the box and the position.

Usage: post.py RUN --avg 3 [--group main]
(noise: the case's initial.fluid_velocity_noise, a fraction of |initial.fluid_velocity| = U
here, the driver's --noise)
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
from ibdem.reader import read_csv_table  # noqa: E402
from ibdem.traces import read_case, read_run_log, read_traces, window_mean  # noqa: E402


def g10(x):
    """C++ ostream precision 10, as the driver's summary.txt."""
    return "%.10g" % x if isinstance(x, float) else str(x)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--avg", type=float, required=True, help="averaging window, d/U")
    ap.add_argument("--group")
    ap.add_argument("--noise", type=float, default=None,
                    help="the initial noise, recorded only (default: the case's "
                         "initial.fluid_velocity_noise)")
    a = ap.parse_args()

    case = read_case(a.run)
    d = float(case["particles"]["diameter"])
    U = float(case["inlet"]["velocity"])
    rho = float(case["fluid"]["density"])
    mu = float(case["fluid"]["viscosity"])
    nu = mu / rho
    cpd = float(case["grid"]["cells_per_diameter"])
    h = float(case["grid"]["cell_size"]) if "cell_size" in case["grid"] else d / cpd
    lo, hi = case["domain"]["lower"], case["domain"]["upper"]
    n = [int(round((hi[k] - lo[k]) / h)) for k in range(3)]
    pos = case["initial"]["grains"][0]["position"]
    # the centre: a cell vertex (up d, W/2, W/2) plus an offset of less than a cell
    ix = math.floor((pos[0] - lo[0]) / h + 1e-9)
    offset = [(pos[0] - lo[0]) / h - ix, (pos[1] - lo[1]) / h - 0.5 * n[1],
              (pos[2] - lo[2]) / h - 0.5 * n[2]]
    up = ix * h / d
    down = (hi[0] - lo[0]) / d - up
    width = (hi[1] - lo[1]) / d
    t_ref = d / U
    noise = a.noise if a.noise is not None else float(
        case["initial"].get("fluid_velocity_noise", 0.0))
    f_ref = 0.5 * rho * U * U * math.pi * d * d / 4.0

    tr = read_traces(os.path.join(a.run, "traces.csv"))[0]
    t = tr["time"]
    cd = tr["fluid_fx"] / f_ref
    cly = tr["fluid_fy"] / f_ref
    clz = tr["fluid_fz"] / f_ref
    steps = len(t) - 1  # a row per fluid sub-step, and the start
    log = read_run_log(os.path.join(a.run, "log.txt"))
    stop = "steady" if log["stop_reason"] else "t_end"
    window = float(case["stop"]["steady_window"]) / t_ref
    avg = min(a.avg, window) if stop == "steady" else a.avg
    m = window_mean(t, cd, avg * t_ref)
    my = window_mean(t, cly, avg * t_ref)
    mz = window_mean(t, clz, avg * t_ref)
    ser = read_csv_table(os.path.join(a.run, "series.csv"))
    iters = float(ser["poisson_iterations"][1:].sum()) if len(ser.get("time", [])) > 1 else 0.0
    timed = log["steps_timed"] or 0

    def s(key):
        return (log[key] or 0.0) * timed / 1000.0
    wall = log["wall_s"]
    cells = n[0] * n[1] * n[2]
    model = case["coupling"]["force_model"]
    out = [("re", float("%.9g" % (rho * U * d / mu))), ("cpd", cpd), ("d", d), ("h", h), ("U", U),
           ("nu", nu), ("width", float("%.9g" % width)), ("up", float("%.9g" % up)),
           ("down", float("%.9g" % down)), ("nx", n[0]), ("ny", n[1]), ("nz", n[2]),
           ("offset_x", float("%.9g" % offset[0])), ("offset_y", float("%.9g" % offset[1])),
           ("offset_z", float("%.9g" % offset[2])), ("model", model),
           ("forcing_time", float(case["coupling"]["forcing_time"])), ("noise", noise),
           ("cfl", float(case["fluid"]["cfl"])),
           ("diffusion", float(case["fluid"].get("diffusion_number", 0.08))),
           ("steps", steps), ("t_U_d", t[-1] / t_ref), ("stop", stop), ("avg", avg),
           ("cd_mean", m["mean"]), ("cd_min", m["min"]), ("cd_max", m["max"]),
           ("cd_std", m["std"]), ("cd_last", cd[-1]), ("cl_y_mean", my["mean"]),
           ("cl_z_mean", mz["mean"]),
           # the fluid's momentum inside the held sphere is not written by ibdem run
           ("internal_u_x", float("nan")),
           ("wall_s", wall), ("fractions_s", s("ib_ms")),  # IB: fractions and forcing together
           ("forcing_s", 0.0), ("fluid_s", s("fluid_ms")),
           ("poisson_iter_mean", iters / steps if steps else 0.0),
           ("us_per_cell_step", 1e6 * wall / (steps * cells) if steps else 0.0)]
    if a.group:
        out.append(("group", a.group))
    with open(os.path.join(a.run, "summary.txt"), "w") as f:
        for k, v in out:
            f.write("%s %s\n" % (k, g10(v)))
    print("Re %g cpd %g model %s: C_D %.5f (min %.5f max %.5f) over the last %g d/U, stop %s, "
          "%d steps, t U/d %.2f, wall %.1f s" % (out[0][1], cpd, model, m["mean"], m["min"],
                                                 m["max"], avg, stop, steps, t[-1] / t_ref, wall))


if __name__ == "__main__":
    main()
