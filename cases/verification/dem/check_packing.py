#!/usr/bin/python3
"""check_packing.py: runs elbow_packing.toml (300 grains settling in the elbow with its inlet
closed, DEM alone) with `ibdem run`, or reads a run of it, and checks the settled bed:

  - the run ended on its stop condition (stop.kinetic_energy_below) before time.end, and the
    grains' kinetic energy at its last output is below the threshold;
  - every grain is still there (no exit through the outlet, none through the closed inlet);
  - every grain lies inside the pipe and on the pipe's side of the inlet plane, to within its
    largest overlap;
  - static balance: the walls' contact forces on the grains (pipe wall and inlet plane, normal
    plus tangential, contacts.csv at the last output) carry the bed's net weight
    N (rho_s - rho_f) V g within 1 %, and sum to ~0 across (x, y) within 1 % of it;
  - contacts.csv is complete: for each grain, its contact forces plus its net weight equal the
    total force of the last dump (within 1e-6 of a grain's net weight);
and writes (printed, and as packing_summary.csv with --summary) the bed's numbers: the stop
time, grain-grain and grain-wall contacts (the inlet plane's apart), coordination number
2 N_gg / N, grains per section (horizontal leg, bend, vertical leg), the largest overlap over d:
the numbers the LIGGGHTS peer's analyze.py reduces its run to (../shared/peers/liggghts-elbow/
2_elbow_packing), for a comparison where LIGGGHTS is available.

  /usr/bin/python3 cases/verification/dem/check_packing.py [--ibdem build/src/app/ibdem]
      [--run DIR (an existing run: not run again)] [--out DIR] [--summary FILE]
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..", "..")
sys.path.insert(0, os.path.join(ROOT, "python"))
from ibdem.pipe import PipeGeometry  # noqa: E402
from ibdem.reader import read_csv_table  # noqa: E402

import numpy as np  # noqa: E402

FAILED = []


def check(name, ok, text):
    if not ok:
        FAILED.append(name)
    print(f"  {'ok  ' if ok else 'FAIL'} {name}: {text}")


def last_dump(run):
    folder = os.path.join(run, "dump")
    files = [f for f in os.listdir(folder) if re.match(r"particles\.\d+\.txt$", f)]
    f = max(files, key=lambda n: int(n.split(".")[1]))
    lines = open(os.path.join(folder, f)).read().splitlines()
    j = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[j].split()[2:]
    rows = np.array([[float(v) for v in l.split()] for l in lines[j + 1:] if l.strip()])
    return {c: rows[:, k] for k, c in enumerate(cols)}


def analyse(run, summary):
    case = tomllib.load(open(os.path.join(run, "case.toml"), "rb"))
    log = open(os.path.join(run, "log.txt")).read()
    se = read_csv_table(os.path.join(run, "series.csv"))
    ke_tol = float(case["stop"]["kinetic_energy_below"])
    t_end = float(case["time"]["end"])
    t_last = float(se["time"][-1])
    ke = float(se["kinetic_energy"][-1])
    print(f"elbow packing: {run}")
    check("stopped on the kinetic energy", "stop condition at" in log and t_last < t_end,
          f"t = {t_last:g} s of {t_end:g} s, kinetic energy {ke:.3g} J (threshold {ke_tol:g} J)")
    check("kinetic energy below the threshold", ke < ke_tol, f"{ke:.3g} J < {ke_tol:g} J")

    p = last_dump(run)
    n = len(p["x"])
    n0 = int(se["grains"][0])
    exits = int(se["exited_outlet"][-1] + se["exited_inlet"][-1])
    check("no grain lost", n == n0 and exits == 0, f"{n} grains of {n0}, {exits} exits")

    cc = read_csv_table(os.path.join(run, "contacts.csv"))
    last = cc["time"] == cc["time"].max()
    c = {k: v[last] for k, v in cc.items()}
    kind = c["kind"].astype(int)
    d = float(case["particles"]["diameter"])
    r = 0.5 * d
    max_ov = float(c["overlap"].max()) if len(kind) else 0.0

    pipe = PipeGeometry.from_case(case)
    x = np.stack([p["x"], p["y"], p["z"]], axis=1)
    _, sd, _ = pipe.query(x)
    inlet_side = x[:, 0] - pipe.segments[0].p0[0]  # the inlet plane x = 0, flow along +x
    check("inside the pipe", bool((sd + r <= max_ov + 1e-12).all()),
          f"largest wall distance + r = {float((sd + r).max()):.3g} m (largest overlap "
          f"{max_ov:.3g} m)")
    check("behind the closed inlet", bool((inlet_side >= r - max_ov - 1e-12).all()),
          f"smallest x - r = {float((inlet_side - r).min()):.3g} m")

    rho_s = float(case["particles"]["density"])
    rho_f = float(case["fluid"]["density"])
    gvec = np.array(case["dem"]["gravity"], float)
    weight = n * (rho_s - rho_f) * (math.pi * d**3 / 6.0) * gvec  # net of buoyancy, N
    w = float(np.linalg.norm(weight))
    f = np.stack([c["fnx"] + c["ftx"], c["fny"] + c["fty"], c["fnz"] + c["ftz"]], axis=1)
    f_wall = f[kind != 0].sum(axis=0)
    f_pair = f[kind == 0].sum(axis=0)
    bal = f_wall + weight
    check("the walls carry the net weight", abs(-f_wall @ weight / w**2 - 1.0) < 0.01,
          f"wall force {f_wall[2]:.6g} N up against the net weight {w:.6g} N "
          f"(ratio {-f_wall @ weight / w**2:.5f})")
    check("no net force across", float(np.linalg.norm(bal - (bal @ weight) / w**2 * weight)) < 0.01 * w,
          f"|horizontal residual| {float(np.linalg.norm(bal[:2])):.3g} N")
    # each grain: its contact forces (force on i; a pair's other grain takes minus it) plus
    # its net weight equal the total force of the dump (the contact list is complete)
    ids = p["id"].astype(int)
    row = {g: k for k, g in enumerate(ids)}
    f_sum = np.zeros((n, 3))
    ii = c["id_i"].astype(int)
    jj = c["id_j"].astype(int)
    for k in range(len(kind)):
        f_sum[row[ii[k]]] += f[k]
        if kind[k] == 0:
            f_sum[row[jj[k]]] -= f[k]
    f_dump = np.stack([p["fx"], p["fy"], p["fz"]], axis=1)
    res = np.abs(f_sum + weight / n - f_dump).max()
    check("contacts.csv complete", bool(res < 1e-6 * w / n),
          f"largest |sum of a grain's contact forces + net weight - dump force| {res:.3g} N "
          f"(net weight of a grain {w / n:.3g} N)")

    n_gg = int((kind == 0).sum())  # each pair listed once
    n_pw = int((kind == 1).sum())
    n_in = int((kind == 2).sum())
    s, _, seg = pipe.locate(x)
    sections = {"horizontal": int((seg == 0).sum()), "bend": int((seg == 1).sum()),
                "vertical": int((seg == 2).sum())}
    rows = [("stop_time_s", t_last), ("kinetic_energy_J", ke), ("grains", n),
            ("contacts_grain_grain", n_gg), ("contacts_pipe_wall", n_pw),
            ("contacts_inlet_plane", n_in), ("coordination_number", 2.0 * n_gg / n),
            ("max_overlap_over_d", max_ov / d), ("wall_force_over_net_weight",
                                                 -f_wall @ weight / w**2)]
    rows += [(f"grains_{k}", v) for k, v in sections.items()]
    for k, v in rows:
        print(f"  {k} = {v:.6g}" if isinstance(v, float) else f"  {k} = {v}")
    if summary:
        with open(summary, "w") as fh:
            fh.write("quantity,value\n")
            for k, v in rows:
                fh.write(f"{k},{v:.9g}\n" if isinstance(v, float) else f"{k},{v}\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ibdem", default=os.path.join(ROOT, "build", "src", "app", "ibdem"))
    ap.add_argument("--run", default=None, help="an existing run of elbow_packing.toml")
    ap.add_argument("--out", default=None, help="where to run it (default: a temporary folder)")
    ap.add_argument("--summary", default=None, help="write the bed's numbers to this CSV")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        run = a.run
        if run is None:
            run = a.out or os.path.join(tmp, "elbow_packing")
            cmd = [a.ibdem, "run", os.path.join(HERE, "elbow_packing.toml"), "--out", run,
                   "--overwrite"]
            r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               env=dict(os.environ, OMP_NUM_THREADS="1"))
            if r.returncode != 0:
                sys.exit(f"check_packing.py: {' '.join(cmd)} failed:\n{r.stdout[-2000:]}")
        analyse(run, a.summary)
    if FAILED:
        print(f"check_packing.py: {len(FAILED)} checks failed: {', '.join(FAILED)}")
        sys.exit(1)
    print("check_packing.py: every check passed")


if __name__ == "__main__":
    main()
