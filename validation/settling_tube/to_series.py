#!/usr/bin/python3
"""to_series.py: an `ibdem run` of a settling-tube case (cases/validation/settling_tube/) as the
three files post.py reads, the columns and formats of the former driver settling_tube.cpp:

  series.csv   t, U_in, n, z_mean, z_min, z_max, vx_mean, vy_mean, vz_mean (the grains' centres
               and mean velocity), x0, y0, z0, vx0, vy0, vz0 (grain 0), poisson_iter,
               contacts_gg, contacts_gw; one row per traces.csv instant (output.trace_every),
               from traces.csv (every grain traced) and the run's series.csv (the Poisson
               iterations and contact counts at the same instants: output.every = trace_every);
  options.txt  the set-up as key value lines (case, h, length, D, d, rho_s, rho_f, mu, dt,
               substeps, t_end, x0, floor, U, hold, ramp, grains, force_model), read from the
               run's resolved case.toml (floor: the plane facing +z; U, hold, ramp: from
               inlet.schedule, levels held and ramped as the driver built it);
  timing.txt   steps, simulated_s, wall_s, ms_per_step, fluid_s, dem_s, status (the run's log);
  provenance.json, case.toml  the run's own, copied (post.py stores the provenance).

  to_series.py RUN_FOLDER OUT_FOLDER [--name CASE]
"""
import argparse
import math
import os
import re
import shutil
import sys
import tomllib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from ibdem.reader import read_csv_table  # noqa: E402

import numpy as np  # noqa: E402


def inlet_at(inlet, t):
    """The inlet speed at t: piecewise linear in the schedule, constant outside (as the run)."""
    s = inlet.get("schedule")
    if not s:
        return float(inlet.get("velocity", 0.0))
    if t <= s[0][0]:
        return float(s[0][1])
    for (t0, u0), (t1, u1) in zip(s, s[1:]):
        if t <= t1:
            return float(u0 + (u1 - u0) * (t - t0) / (t1 - t0))
    return float(s[-1][1])


def levels(inlet):
    """U (comma list), hold and ramp of a schedule of held levels: [[0, u0], [hold, u0],
    [hold + ramp, u1], [2 hold, u1], ...]."""
    s = inlet.get("schedule")
    if not s:
        return str(inlet.get("velocity", 0.0)), "0", "0"
    speeds = [s[k][1] for k in range(0, len(s), 2)]
    hold = s[1][0] if len(s) > 1 else 0.0
    ramp = s[2][0] - s[1][0] if len(s) > 2 else 0.0
    return ",".join(f"{u:g}" for u in speeds), f"{hold:g}", f"{ramp:g}"


def duration(text):
    """Seconds of a log's duration text: "30.2s", "1m50s", "2h03m10s"."""
    m = re.fullmatch(r"(?:(\d+)h)?(?:(\d+)m)?([\d.]+)s", text)
    return 3600.0 * int(m.group(1) or 0) + 60.0 * int(m.group(2) or 0) + float(m.group(3))


def timing(run, dt=None):
    """Steps, wall time (the run's elapsed time) and the split from the run's log.txt (a run
    that died: its last complete step, the elapsed time of its last progress line)."""
    out = {"status": "no log"}
    path = os.path.join(run, "log.txt")
    if not os.path.exists(path):
        return out
    text = open(path).read()
    m = re.search(r"mean wall time over (\d+) steps: fluid ([\d.eE+-]+) ms, IB ([\d.eE+-]+) ms, "
                  r"DEM \(\d+ sub-steps\) ([\d.eE+-]+) ms", text)
    done = re.findall(r"t = ([\d.eE+-]+) s / [\d.eE+-]+ s .*elapsed ((?:\d+h)?(?:\d+m)?[\d.]+s)",
                      text)
    if done:
        out["simulated_s"] = done[-1][0]
        out["wall_s"] = f"{duration(done[-1][1]):.6g}"
    if m:
        steps = int(m.group(1))
        out["steps"] = str(steps)
        out["fluid_s"] = f"{float(m.group(2)) * steps / 1e3:.6g}"
        out["forcing_s"] = f"{float(m.group(3)) * steps / 1e3:.6g}"
        out["dem_s"] = f"{float(m.group(4)) * steps / 1e3:.6g}"
        if "wall_s" in out:
            out["ms_per_step"] = f"{1e3 * float(out['wall_s']) / max(1, steps):.6g}"
    died = re.findall(r"the run had completed fluid step (\d+)", text)
    if "steps" not in out and died and dt:  # a run that died: its last complete step
        out["steps"] = died[-1]
        out["simulated_s"] = f"{int(died[-1]) * dt:.6g}"
    if "steps" not in out and "simulated_s" in out and dt:  # else its last progress line
        out["steps"] = str(int(round(float(out["simulated_s"]) / dt)))
    if "steps" in out and "ms_per_step" not in out and "wall_s" in out:
        out["ms_per_step"] = f"{1e3 * float(out['wall_s']) / max(1, int(out['steps'])):.6g}"
    last = re.sub(r"^\[[^]]*\]\s*", "", text.strip().splitlines()[-1])  # without its time
    out["status"] = "ok" if "finished; outputs in" in text else \
        "failed: " + last.split("; the last complete checkpoint")[0][:200]
    return out


def convert(run, out, name):
    case = tomllib.load(open(os.path.join(run, "case.toml"), "rb"))
    tr = read_csv_table(os.path.join(run, "traces.csv"))
    se = read_csv_table(os.path.join(run, "series.csv"))
    dt = float(case["time"]["fluid_step"])
    os.makedirs(out, exist_ok=True)

    # series.csv: the instants of traces.csv, every traced grain at each
    step = np.rint(tr["time"] / dt).astype(np.int64)
    ids = tr["id"].astype(np.int64)
    first = int(ids.min())
    ser = {}
    if se:
        for k, row in enumerate(np.rint(se["time"] / dt).astype(np.int64)):
            ser[int(row)] = k
    with open(os.path.join(out, "series.csv"), "w") as f:
        f.write("t,U_in,n,z_mean,z_min,z_max,vx_mean,vy_mean,vz_mean,x0,y0,z0,vx0,vy0,vz0,"
                "poisson_iter,contacts_gg,contacts_gw\n")
        order = np.argsort(step, kind="stable")
        bounds = np.flatnonzero(np.diff(step[order])) + 1
        for grp in np.split(order, bounds):
            s = int(step[grp[0]])
            t = s * dt
            z = tr["z"][grp]
            n = len(grp)
            v = [tr[c][grp].mean() for c in ("vx", "vy", "vz")]
            g0 = grp[ids[grp] == first]
            x0 = [tr[c][g0[0]] if len(g0) else 0.0 for c in ("x", "y", "z")]
            v0 = [tr[c][g0[0]] if len(g0) else 0.0 for c in ("vx", "vy", "vz")]
            k = ser.get(s)
            it = int(se["poisson_iterations"][k]) if k is not None else 0
            gg = int(se["contacts_grain_grain"][k]) if k is not None else 0
            gw = int(se["contacts_grain_wall"][k]) if k is not None else 0
            f.write("%.6f,%.6g,%d,%.8g,%.8g,%.8g,%.6g,%.6g,%.6g,%.8g,%.8g,%.8g,%.6g,%.6g,%.6g,%d,"
                    "%d,%d\n" % (t, inlet_at(case["inlet"], t), n, z.mean(), z.min(), z.max(),
                                 *v, *x0, *v0, it, gg, gw))

    # options.txt
    planes = case["domain"].get("planes", [])
    floor = next((p["point"][2] for p in planes if p["normal"][2] > 0), 0.0)
    g0 = np.flatnonzero((ids == first) & (step == step.min()))
    x_rel = tr["x"][g0[0]] if len(g0) else 0.0
    h = case["grid"].get("cell_size") or case["particles"]["diameter"] / \
        case["grid"]["cells_per_diameter"]
    length = sum(seg.get("straight", 0.0) for seg in case["pipe"]["path"])
    U, hold, ramp = levels(case["inlet"])
    vp = math.pi * case["particles"]["diameter"] ** 3 / 6.0
    opts = [("case", name), ("source", "ibdem run (" + case.get("title", "") + ")"),
            ("h", h), ("length", length), ("D", case["pipe"]["diameter"]),
            ("d", case["particles"]["diameter"]), ("rho_s", case["particles"]["density"]),
            ("rho_f", case["fluid"]["density"]), ("mu", case["fluid"]["viscosity"]),
            ("dt", dt), ("substeps", case["time"]["dem_substeps"]),
            ("t_end", case["time"]["end"]), ("x0", x_rel), ("floor", floor), ("U", U),
            ("hold", hold), ("ramp", ramp), ("grains", len(np.unique(ids))),
            ("grain_volume", vp), ("force_model", case["coupling"]["force_model"])]
    with open(os.path.join(out, "options.txt"), "w") as f:
        for k, v in opts:
            f.write(f"{k} {v:.10g}\n" if isinstance(v, float) else f"{k} {v}\n")

    for f in ("provenance.json", "case.toml"):
        if os.path.exists(os.path.join(run, f)):
            shutil.copy(os.path.join(run, f), os.path.join(out, f))

    # timing.txt
    with open(os.path.join(out, "timing.txt"), "w") as f:
        for k, v in timing(run, dt).items():
            f.write(f"{k} {v}\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", help="the ibdem run folder")
    ap.add_argument("out", help="folder for series.csv, options.txt, timing.txt")
    ap.add_argument("--name", default=None, help="the case's name (default: OUT's name)")
    a = ap.parse_args()
    convert(a.run, a.out, a.name or os.path.basename(os.path.normpath(a.out)))


if __name__ == "__main__":
    main()
