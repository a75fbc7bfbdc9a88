#!/usr/bin/python3
"""check_impacts.py: runs the DEM impact cases of this folder with `ibdem run` and checks each
against the exact values and tolerances of the C++ verifications (tests/verification/
dem_contact/): Chung & Ooi (2011) tests 1, 3 and 4, the project's literature notes §5.

  pp_normal.toml   two glass spheres head-on at 2 x 10 m/s, e = 1 (hertz_normal_test.cpp):
                   F_max, delta_max, t_c against Hertz theory within 0.1 % and against
                   Chung & Ooi's quoted 10.70 kN, 274.1 um, 40.34 us within 0.3 %; rebound
                   speed / impact speed = 1 within 0.1 %. Then --set particles.restitution=0.5:
                   e_out = 0.5 within 0.01, t_c / t_elastic = 1.09 within 0.01
                   (restitution_test.cpp; the damped Hertz law's ratio depends on e alone);
  pw_normal.toml   an Al-oxide sphere on a rigid plane at 3.9 m/s (restitution_test.cpp):
                   e_in = 0.2 ... 1.0: e_out = e_in within 0.01; t_c / t_elastic = 1.09 at
                   e_in = 0.5 and 1.00 at 1.0 (within 0.01); limitForce on: e_out = 0.325,
                   0.397, 0.472, 0.550, 0.632, 0.718, 0.808, 0.902 (e_in = 0.2 ... 0.9) within
                   0.01;
  pw_oblique.toml  the same sphere, e = 0.98, mu = 0.092, at 3.9 m/s, 40 ... 80 degrees from the
                   plane's normal (the file: 60, i.e. 30 degrees to the plane; oblique_test.cpp):
                   v_t'/v_t = 1 - mu (1 + e) / tan(theta) and w_y' = 2.5 mu (1 + e) v_n / R,
                   each within 2 %.
Each case also checks its contacts.csv (the per-contact output) against the traces: at every
output instant in contact, the overlap equals the one from the positions and the normal force
the traced force (relative 1e-9).

Every quantity is read from the run's traces.csv (every DEM step): the overlap from the
positions (2R - |x_1 - x_0|, or R - z above the floor z = 0), its zero crossings interpolated
linearly (as TwoBody::collide), the largest force and overlap sampled at the DEM steps, the
velocities after separation.

  /usr/bin/python3 cases/verification/dem/check_impacts.py [--ibdem build/src/app/ibdem]
      [--out DIR] [--quick]          # exit status 1 if a check fails; --quick: the files only
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..", "..")
sys.path.insert(0, os.path.join(ROOT, "python"))
from ibdem.reader import read_csv_table  # noqa: E402

import numpy as np  # noqa: E402

HERTZ_TIME_FACTOR = 2.9432752  # dem/contact/contact_times.hpp
LIMIT_FORCE_TABLE = [0.325, 0.397, 0.472, 0.550, 0.632, 0.718, 0.808, 0.902]  # e_in 0.2-0.9
FAILED = []


def check(name, value, target, tol, relative=False):
    err = abs(value / target - 1.0) if relative else abs(value - target)
    ok = err <= tol
    if not ok:
        FAILED.append(name)
    kind = "relative" if relative else "absolute"
    print(f"  {'ok  ' if ok else 'FAIL'} {name}: {value:.6g} (exact {target:.6g}, {kind} "
          f"difference {err:.2e}, tolerance {tol:g})")
    return ok


def run(ibdem, case, out, sets=()):
    cmd = [ibdem, "run", os.path.join(HERE, case), "--out", out, "--overwrite"]
    for s in sets:
        cmd += ["--set", s]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    if r.returncode != 0:
        sys.exit(f"check_impacts.py: {' '.join(cmd)} failed:\n{r.stdout[-2000:]}")
    return tomllib.load(open(os.path.join(out, "case.toml"), "rb"))


def hertz(case, wall):
    """E*, R*, m* of the case's grain pair, or of a grain and the wall (dem/contact)."""
    p, w = case["particles"], case["wall"]
    R = 0.5 * p["diameter"]
    m = p["density"] * 4.0 / 3.0 * math.pi * R**3
    inv = (1 - p["poisson_ratio"] ** 2) / p["youngs_modulus"]
    if wall:
        ew = w["youngs_modulus"]
        inv_w = 0.0 if math.isinf(ew) else (1 - w["poisson_ratio"] ** 2) / ew
        return 1.0 / (inv + inv_w), R, m
    return 1.0 / (2.0 * inv), 0.5 * R, 0.5 * m


def hertz_numbers(e_star, r_star, m_star, v):
    d = (15.0 * m_star * v * v / (16.0 * e_star * math.sqrt(r_star))) ** 0.4
    return (4.0 / 3.0) * e_star * math.sqrt(r_star) * d**1.5, d, HERTZ_TIME_FACTOR * d / v


def crossings(t, delta):
    """(t_start, t_end, separated) of the first contact: overlap zero crossings interpolated."""
    k = np.flatnonzero(delta > 0.0)
    if len(k) == 0:
        return math.nan, math.nan, False
    a = k[0]
    t0 = t[a] if a == 0 else t[a - 1] + (t[a] - t[a - 1]) * (0 - delta[a - 1]) / (
        delta[a] - delta[a - 1])
    after = np.flatnonzero(delta[a:] <= 0.0)
    if len(after) == 0:
        return t0, math.nan, False
    b = a + after[0]
    t1 = t[b - 1] + (t[b] - t[b - 1]) * delta[b - 1] / (delta[b - 1] - delta[b])
    return t0, t1, True


def traces(out):
    tr = read_csv_table(os.path.join(out, "traces.csv"))
    by = {}
    for i in np.unique(tr["id"]).astype(int):
        m = tr["id"] == i
        by[i] = {k: v[m] for k, v in tr.items()}
    return by


def check_contacts_csv(out, name, overlap_at):
    """contacts.csv against the traces: overlap (and normal force) at each output in contact."""
    cc = read_csv_table(os.path.join(out, "contacts.csv"))
    if not cc or len(cc.get("time", [])) == 0:
        FAILED.append(name + " contacts.csv empty")
        print(f"  FAIL {name}: contacts.csv holds no contact")
        return
    worst_d, worst_f = 0.0, 0.0
    for k in range(len(cc["time"])):
        d_tr, f_tr = overlap_at(cc["time"][k])
        fn = math.sqrt(cc["fnx"][k] ** 2 + cc["fny"][k] ** 2 + cc["fnz"][k] ** 2)
        if d_tr > 1e-12:
            worst_d = max(worst_d, abs(cc["overlap"][k] / d_tr - 1.0))
            if f_tr > 0:
                worst_f = max(worst_f, abs(fn / f_tr - 1.0))
    check(name + ": contacts.csv overlap vs traces (largest relative difference)", worst_d, 0.0,
          1e-9)
    check(name + ": contacts.csv normal force vs traces (largest relative difference)", worst_f,
          0.0, 1e-9)


def pp_normal(ibdem, base, quick):
    print("pp_normal: two glass spheres head-on at 2 x 10 m/s (Chung & Ooi test 1)")
    for e_in in ([1.0] if quick else [1.0, 0.5]):
        out = os.path.join(base, f"pp_normal_e{e_in}")
        case = run(ibdem, "pp_normal.toml", out, [f"particles.restitution={e_in}"])
        R = 0.5 * case["particles"]["diameter"]
        g = traces(out)
        a, b = g[0], g[1]
        t = a["time"]
        dist = np.sqrt((b["x"] - a["x"]) ** 2 + (b["y"] - a["y"]) ** 2 + (b["z"] - a["z"]) ** 2)
        delta = 2 * R - dist
        f = np.sqrt(a["fx"] ** 2 + a["fy"] ** 2 + a["fz"] ** 2)
        v_in = a["vx"][0] - b["vx"][0]
        t0, t1, sep = crossings(t, delta)
        if not check(f"e_in = {e_in}: separated", float(sep), 1.0, 0.0):
            continue
        v_out = b["vx"][-1] - a["vx"][-1]
        e_star, r_star, m_star = hertz(case, wall=False)
        f_th, d_th, t_th = hertz_numbers(e_star, r_star, m_star, v_in)
        if e_in == 1.0:
            check("F_max vs Hertz", float(f.max()), f_th, 1e-3, True)
            check("delta_max vs Hertz", float(delta.max()), d_th, 1e-3, True)
            check("t_c vs Hertz", t1 - t0, t_th, 1e-3, True)
            check("F_max vs Chung & Ooi 10.70 kN", float(f.max()), 10.70e3, 3e-3, True)
            check("delta_max vs Chung & Ooi 274.1 um", float(delta.max()), 274.1e-6, 3e-3, True)
            check("t_c vs Chung & Ooi 40.34 us", t1 - t0, 40.34e-6, 3e-3, True)
            check("rebound speed / impact speed", v_out / v_in, 1.0, 1e-3, True)
        else:
            check(f"e_out at e_in = {e_in}", v_out / v_in, e_in, 0.01)
            check("t_c / t_elastic at e = 0.5", (t1 - t0) / t_th, 1.09, 0.01)

        def at(time):
            k = int(np.argmin(np.abs(t - time)))
            return delta[k], f[k]
        check_contacts_csv(out, f"pp e_in = {e_in}", at)


def pw_normal(ibdem, base, quick):
    print("pw_normal: an Al-oxide sphere on a rigid plane at 3.9 m/s (Chung & Ooi test 3)")
    runs = [(0.5, False)] if quick else [(0.1 * k, False) for k in range(2, 11)] + \
        [(0.1 * k, True) for k in range(2, 10)]
    for e_in, lf in runs:
        e_in = round(e_in, 10)
        out = os.path.join(base, f"pw_normal_e{e_in}{'_lf' if lf else ''}")
        case = run(ibdem, "pw_normal.toml", out,
                   [f"particles.restitution={e_in}", f"contact.limit_force={'true' if lf else 'false'}"])
        R = 0.5 * case["particles"]["diameter"]
        a = traces(out)[0]
        t, delta = a["time"], R - a["z"]
        t0, t1, sep = crossings(t, delta)
        if not check(f"e_in = {e_in}{' limitForce' if lf else ''}: separated", float(sep), 1.0,
                     0.0):
            continue
        v_in = -a["vz"][0]
        e_out = a["vz"][-1] / v_in
        e_star, r_star, m_star = hertz(case, wall=True)
        _, _, t_th = hertz_numbers(e_star, r_star, m_star, v_in)
        if lf:
            check(f"limitForce: e_out at e_in = {e_in}", e_out,
                  LIMIT_FORCE_TABLE[int(round(e_in * 10)) - 2], 0.01)
        else:
            check(f"e_out at e_in = {e_in}", e_out, e_in, 0.01)
            if abs(e_in - 0.5) < 1e-9:
                check("t_c / t_elastic at e = 0.5", (t1 - t0) / t_th, 1.09, 0.01)
            if abs(e_in - 1.0) < 1e-9:
                check("t_c / t_elastic at e = 1", (t1 - t0) / t_th, 1.0, 0.01)
        if not lf and abs(e_in - 0.5) < 1e-9:
            f = np.sqrt(a["fx"] ** 2 + a["fy"] ** 2 + a["fz"] ** 2)

            def at(time):
                k = int(np.argmin(np.abs(t - time)))
                return delta[k], f[k]
            check_contacts_csv(out, "pw e_in = 0.5", at)


def pw_oblique(ibdem, base, quick):
    print("pw_oblique: the Al-oxide sphere at 3.9 m/s, oblique, gross sliding (Chung & Ooi test 4)")
    v = 3.9
    for th_deg in ([60.0] if quick else [40.0, 50.0, 60.0, 70.0, 80.0]):
        th = math.radians(th_deg)
        out = os.path.join(base, f"pw_oblique_{th_deg:.0f}")
        sets = []
        if th_deg != 60.0:  # the file holds 60 degrees from the normal
            sets = [f"initial.grains=[{{ position = [0.0, 0.0, 0.00252], velocity = "
                    f"[{v * math.sin(th)!r}, 0.0, {-v * math.cos(th)!r}] }}]"]
        case = run(ibdem, "pw_oblique.toml", out, sets)
        R = 0.5 * case["particles"]["diameter"]
        mu, e = case["particles"]["friction"], case["particles"]["restitution"]
        a = traces(out)[0]
        _, _, sep = crossings(a["time"], R - a["z"])
        if not check(f"theta = {th_deg:.0f}: separated", float(sep), 1.0, 0.0):
            continue
        v_t, v_n = a["vx"][0], -a["vz"][0]
        e_t = a["vx"][-1] / v_t
        check(f"theta = {th_deg:.0f}: v_t'/v_t", e_t, 1.0 - mu * (1.0 + e) / math.tan(th), 0.02,
              True)
        check(f"theta = {th_deg:.0f}: w_y'", a["wy"][-1], 2.5 * mu * (1.0 + e) * v_n / R, 0.02,
              True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ibdem", default=os.path.join(ROOT, "build", "src", "app", "ibdem"))
    ap.add_argument("--out", default=None, help="folder for the runs (default: a temporary one)")
    ap.add_argument("--quick", action="store_true", help="the three files only, no variants")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        base = a.out or tmp
        os.makedirs(base, exist_ok=True)
        pp_normal(a.ibdem, base, a.quick)
        pw_normal(a.ibdem, base, a.quick)
        pw_oblique(a.ibdem, base, a.quick)
    if FAILED:
        print(f"check_impacts.py: {len(FAILED)} checks failed: {', '.join(FAILED)}")
        sys.exit(1)
    print("check_impacts.py: every check passed")


if __name__ == "__main__":
    main()
