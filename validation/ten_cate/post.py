#!/usr/bin/python3
"""post.py: one ten Cate run folder of `ibdem run` -> the summary, options and thinned series
that summarize.py reads (docs/validation/ten_cate/summary_NAME.txt, options_NAME.txt,
series_NAME.csv), in the old driver's format and precision (ten_cate.cpp, removed; its outputs
are described in validation/ten_cate/README.md).

From the run folder: traces.csv (the sphere, every fluid step: position, velocity, the fluid's
force and torque), series.csv (every fluid step: the pressure solve's iterations and residual,
the largest divergence), case.toml (the set-up), log.txt (wall times, the stop condition),
provenance.json (threads). The record is cut at the first step whose gap (z - d/2) falls below
--stop_gap d (default 0.1, the driver's stop). The cases stop there themselves (stop.quantity =
"grain0.z", stop.below = 0.6 d, tested every fluid step), so the cut is their last row; it
still cuts a run made with another stop (or none) at the same place.

Usage: post.py RUN --name E4_N6 --docs docs/validation/ten_cate [--case E4]
               [--series-full PATH]   (also the uncut-thinning series, every step)
"""
import argparse
import json
import math
import os
import re
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
from ibdem.reader import read_csv_table  # noqa: E402
from ibdem.traces import read_case, read_run_log, read_traces  # noqa: E402

GRAVITY = 9.81  # m/s2, the case's dem.gravity (checked below)
SERIES_COLUMNS = ["t", "z", "h_over_d", "v_z", "x", "y", "F_x", "F_y", "F_z", "T_x", "T_y",
                  "T_z", "F_z_over_net_weight", "poisson_iterations", "poisson_residual",
                  "max_div"]
THIN_ROWS = 600  # the stored series: at most ~600 rows (u_max comes from the full record)


def g6(x):
    """C++ ostream default (precision 6), as the driver's options.txt."""
    return "%.6g" % x if isinstance(x, float) else str(x)


def g9(x):
    """C++ ostream precision 9, as the driver's summary.txt and series.csv."""
    return "%.9g" % x if isinstance(x, float) else str(x)


def case_name(case, given):
    if given:
        return given
    m = re.search(r"\b(E[1-4])\b", case.get("title", ""))
    if not m:
        sys.exit("post.py: the case's title names no E1-E4: give --case")
    return m.group(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--name", required=True)
    ap.add_argument("--docs", required=True)
    ap.add_argument("--case")
    ap.add_argument("--stop_gap", type=float, default=0.1)
    ap.add_argument("--data", default=os.path.join(HERE, "data", "ten_cate_2002.json"))
    ap.add_argument("--series-full")
    a = ap.parse_args()

    case = read_case(a.run)
    cname = case_name(case, a.case)
    with open(a.data) as f:
        u_inf = float(json.load(f)["cases"][cname]["u_inf"])
    d = float(case["particles"]["diameter"])
    rho_s = float(case["particles"]["density"])
    rho_f = float(case["fluid"]["density"])
    mu_f = float(case["fluid"]["viscosity"])
    grav = case["dem"]["gravity"]
    if abs(grav[2] + GRAVITY) > 1e-12 or grav[0] or grav[1]:
        sys.exit("post.py: dem.gravity is not [0, 0, -9.81] (F_z over the net weight assumes it)")
    n_per_d = float(case["grid"]["cells_per_diameter"])
    h = float(case["grid"]["cell_size"]) if "cell_size" in case["grid"] else d / n_per_d
    lo, hi = case["domain"]["lower"], case["domain"]["upper"]
    n = [max(1, int(round((hi[k] - lo[k]) / h))) for k in range(3)]
    box = [n[k] * h for k in range(3)]
    cells = n[0] * n[1] * n[2]
    blockage = math.pi * d * d / 4.0 / (box[0] * box[1])
    blockage_nominal = math.pi * d * d / 4.0 / ((hi[0] - lo[0]) * (hi[1] - lo[1]))
    nu = mu_f / rho_f
    dt = float(case["time"]["fluid_step"])
    volume = math.pi * d * d * d / 6.0
    mass = rho_s * volume
    net_weight = (mass - rho_f * volume) * GRAVITY

    tr = read_traces(os.path.join(a.run, "traces.csv"))[0]
    ser = read_csv_table(os.path.join(a.run, "series.csv"))
    # series.csv rows by fluid step (output.every = time.fluid_step)
    by_step = {}
    for k in range(len(ser["time"])):
        by_step[int(round(ser["time"][k] / dt))] = k

    rows = []
    u_max, t_u_max, t_gap1, t_gap05 = 0.0, 0.0, -1.0, -1.0
    iters_total, iters_max, cut = 0, 0, False
    for k in range(len(tr["time"])):
        t, z, vz = tr["time"][k], tr["z"][k], tr["vz"][k]
        gap = (z - 0.5 * d) / d
        if k == 0:  # the driver's first row: the start, no force, no solve
            f = [0.0] * 6
            it, res, div = 0, 0.0, 0.0
        else:
            f = [tr[c][k] for c in ("fluid_fx", "fluid_fy", "fluid_fz", "fluid_tx", "fluid_ty",
                                    "fluid_tz")]
            j = by_step.get(int(round(t / dt)))
            if j is None:
                sys.exit("post.py: series.csv has no row at t = %r (output.every must be "
                         "time.fluid_step)" % t)
            it = int(ser["poisson_iterations"][j])
            res, div = float(ser["poisson_residual"][j]), float(ser["max_divergence"][j])
            iters_total += it
            iters_max = max(iters_max, it)
            if -vz > u_max:
                u_max, t_u_max = -vz, t
            if t_gap1 < 0 and gap <= 1.0:
                t_gap1 = t
            if t_gap05 < 0 and gap <= 0.5:
                t_gap05 = t
        rows.append([t, z, gap, vz, tr["x"][k], tr["y"][k], *f, f[2] / net_weight, it, res, div])
        if k > 0 and gap < a.stop_gap:
            cut = True
            break
    steps = len(rows) - 1
    log = read_run_log(os.path.join(a.run, "log.txt"))
    stop = "gap" if cut else ("stop_condition" if log["stop_reason"] else "t_end")
    with open(os.path.join(a.run, "provenance.json")) as f:
        threads = int(json.load(f).get("threads", 1))
    timed = log["steps_timed"] or 0

    def ms(key):
        return (log[key] or 0.0) * timed / 1000.0
    loop = log["wall_s_loop"]
    date = time.strftime("%Y-%m-%d %H:%M:%S UTC",
                         time.gmtime(os.path.getmtime(os.path.join(a.run, "log.txt"))))

    os.makedirs(a.docs, exist_ok=True)
    options = [
        ("case", cname), ("cells_per_diameter", n_per_d), ("h", h),
        ("grid", "%d %d %d" % tuple(n)), ("cells", cells),
        ("box_m", " ".join(g6(b) for b in box)), ("blockage", blockage),
        ("blockage_nominal", blockage_nominal), ("rho_f", rho_f), ("mu_f", mu_f),
        ("rho_s", rho_s), ("d", d), ("u_inf", u_inf), ("dt", dt), ("cfl_u_inf", u_inf * dt / h),
        ("diffusion_number", nu * dt / (h * h)),
        ("dem_substeps", int(case["time"]["dem_substeps"])),
        ("t_end", float(case["time"]["end"])), ("stop_gap", a.stop_gap),
        ("force_model", case["coupling"]["force_model"]),
        ("forcing_time", float(case["coupling"]["forcing_time"])),
        ("tol", float(case["fluid"]["poisson_tolerance"])), ("threads", threads)]
    with open(os.path.join(a.docs, "options_%s.txt" % a.name), "w") as f:
        for k, v in options:
            f.write("%s %s\n" % (k, g6(v)))
    summary = [
        ("case", cname), ("cells_per_diameter", n_per_d), ("cells", cells), ("dt", dt),
        ("steps", steps), ("t_final", rows[-1][0]), ("stop_reason", stop),
        ("h_over_d_final", rows[-1][2]), ("u_max", u_max), ("t_u_max", t_u_max),
        ("t_gap_1d", t_gap1), ("t_gap_0p5d", t_gap05), ("u_inf", u_inf),
        ("poisson_iterations_mean", iters_total / steps if steps else 0.0),
        ("poisson_iterations_max", iters_max),
        # wall times of the whole run (log.txt; the cases stop at the cut)
        ("wall_s_total", log["wall_s"]), ("wall_s_loop", loop),
        ("wall_s_fractions", ms("ib_ms")),  # the run reports the IB (fractions + forcing) as one
        ("wall_s_forcing", 0.0), ("wall_s_fluid", ms("fluid_ms")), ("wall_s_dem", ms("dem_ms")),
        ("cell_updates_per_s", cells * timed / loop if loop > 0 else 0.0),
        ("threads", threads), ("date", date)]
    with open(os.path.join(a.docs, "summary_%s.txt" % a.name), "w") as f:
        for k, v in summary:
            f.write("%s %s\n" % (k, g9(v)))

    def write_series(path, keep):
        with open(path, "w") as f:
            f.write(",".join(SERIES_COLUMNS) + "\n")
            for i, r in enumerate(rows):
                if keep(i):
                    f.write(",".join(g9(v) for v in r) + "\n")
    k = (len(rows) + 1 + THIN_ROWS - 1) // THIN_ROWS  # lines with the header, as run_all.sh had
    write_series(os.path.join(a.docs, "series_%s.csv" % a.name),
                 lambda i: i % k == 0 or i == len(rows) - 1)
    if a.series_full:
        write_series(a.series_full, lambda i: True)
    print("%s: %s, %d steps to t = %.4f s, u_max = %.5f m/s at t = %.3f s" % (
        a.name, stop, steps, rows[-1][0], u_max, t_u_max))


if __name__ == "__main__":
    main()
