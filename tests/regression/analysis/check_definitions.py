#!/usr/bin/python3
"""Checks of the analyses' definitions on synthetic inputs with known answers (called by
analysis_runs.sh; no run needed). Oracles:
 - q6 (settled.q6_local, Steinhardt et al. 1983) of a grain with its 12 FCC nearest neighbours
   is 0.5745 (the literature value, sqrt(sum_jk P6(cos)) / 12 = 0.57452), with the 6 of a simple
   cubic lattice 0.35355 (= sqrt(2) / 4), with the 8 of BCC 0.62854; to 1e-4 (the tabulated
   digits; the sum is exact to round-off);
 - MSER-5 (steady_state.mser_truncation) on y = 100 (1 - exp(-t / 1 s)) + noise over 10 s puts
   the truncation between 2 s and 6 s (the transient has decayed to 1.8 % at 4 s, below the noise
   of 2 %) and reports an interior minimum; on a pure ramp it reports the n/2 limit (no steady
   part);
 - pipe geometry of the paper's elbow (DESIGN §2): the bend ends at (0.0889, 0, 0.0254), the
   outlet at (0.0889, 0, 0.1524), the length is 2.5 D + pi/2 D + 5 D; e_bend = -z in the
   horizontal leg and +x in the vertical leg, e_across = +y; points beyond the inlet plane are
   outside; all exact to 1e-12;
 - fluctuation (trajectories.fluctuation): a grain moving up and down inside the vertical leg
   at 0.02 m/s for 6 s is fluctuating after T_f = 4.2 s; one carried up the leg at 0.06 m/s and
   one resting in the leg are not;
 - region crossings (region_speeds.crossings): a grain crossing x in [0.0381, 0.0635] at
   constant speed gives one complete crossing with that speed;
 - the elbow bed's motion (settled.bed_drift) over 3 s: of three grains in the elbow region at
   its start, one resting, one creeping along the axis at 0.002 m/s and one carried into the
   vertical leg, 2/3 are kept and their median drift is 0.001 m/s, to 1e-12;
 - the mitigation's bed events (mitigation.bed_events) on synthetic columns, outputs every
   0.05 s, t_ref = 10 s, U = 0.06 + 0.01 k m/s in the k-th second after 10 s: 100 grains in the elbow
   until 11.5 s, then 85 (a one-frame dip to 80 at 10.5 s must not count: the 0.5-s hold);
   10th-percentile speed 0.005 m/s until 12 s, then 0.02; 200 elbow contacts until 13 s, then
   30: bed_leave at 11.55 s (U 0.08 m/s), bed_slip at 12.05 s (0.09), bed_break at 13.05 s
   (0.10); and a slip condition true all along is flagged as holding before the rise;
 - the elbow bed's use of the Coulomb limit (settled.mobilisation), mu = 0.25: of two wall
   contacts of elbow grains with |F_t| = 0.25 and 0.1 |F_n| one is at the limit (fraction 1/2,
   median m = (1 + 0.4) / 2 = 0.7); a grain-grain contact between them with |F_t| = 0.2 |F_n|
   gives m = 0.8, not at the limit; a contact of a grain outside the elbow is not counted.
"""
import math
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "scripts", "analysis"))
import ibdem_run as ir  # noqa: E402
import mitigation  # noqa: E402
import pipe_geometry  # noqa: E402
import region_speeds  # noqa: E402
import settled  # noqa: E402
import steady_state  # noqa: E402
import trajectories  # noqa: E402

failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def lattice_q6(vectors):
    x = np.vstack([np.zeros(3), np.asarray(vectors, float) * 0.006])
    q, nb = settled.q6_local(x, [0], 1.2 * 0.006 * max(np.linalg.norm(vectors, axis=1)))
    return q[0], nb[0]


fcc = [v for v in np.array(np.meshgrid([-1, 0, 1], [-1, 0, 1], [-1, 0, 1])).reshape(3, -1).T
       if np.abs(v).sum() == 2]
fcc = np.array(fcc) / math.sqrt(2)
sc = np.vstack([np.eye(3), -np.eye(3)])
bcc = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T / math.sqrt(3)
for name, vec, want, n in (("FCC", fcc, 0.57452, 12), ("SC", sc, 0.35355, 6),
                           ("BCC", bcc, 0.62854, 8)):
    q, nb = lattice_q6(vec)
    check(nb == n and abs(q - want) < 1e-4, f"q6 {name} = {q:.5f} (want {want}), N_b = {nb}")

rng = np.random.default_rng(1)
t = np.arange(0, 10.0001, 0.05)
y = 100 * (1 - np.exp(-t)) + rng.normal(0, 2, len(t))
k, interior = steady_state.mser_truncation(y)
check(interior and 2.0 <= t[k] <= 6.0, f"MSER-5 transient end {t[k]:.2f} s in [2, 6] s")
k, interior = steady_state.mser_truncation(t * 10.0)
check(not interior, "MSER-5 on a ramp: minimum at the n/2 limit")

pipe = pipe_geometry.PipeGeometry(0.0254, [0, 0, 0], [1, 0, 0], [
    {"straight": 0.0635}, {"bend": 90.0, "radius": 0.0254, "toward": [0, 0, 1]},
    {"straight": 0.127}])
D = 0.0254
check(abs(pipe.length - (7.5 * D + math.pi / 2 * D)) < 1e-12, "elbow length")
check(np.allclose(pipe.outlet, [0.0889, 0, 0.1524], atol=1e-12, rtol=0), "outlet point")
c, _ = pipe.centreline([pipe.bend_range()[1]])
check(np.allclose(c[0], [0.0889, 0, 0.0254], atol=1e-12, rtol=0), "bend end point")
_, _, eb, ea = pipe.section_frame(0.03)
check(np.allclose(eb, [0, 0, -1], atol=1e-12) and np.allclose(ea, [0, 1, 0], atol=1e-12),
      "horizontal leg: e_bend = -z, e_across = +y")
_, _, eb, ea = pipe.section_frame(0.2)
check(np.allclose(eb, [1, 0, 0], atol=1e-12) and np.allclose(ea, [0, 1, 0], atol=1e-12),
      "vertical leg: e_bend = +x, e_across = +y")
ins = pipe.inside(np.array([[0.01, 0, 0], [-0.001, 0, 0], [0.0889, 0, 0.1], [0.0889, 0, 0.16],
                            [0.01, 0, 0.013]]))
check(list(ins) == [True, False, True, False, False], f"inside/outside {list(ins)}")


class FakeRun:
    def __init__(self):
        self.pipe = pipe


def frame(time, ids, xs, vs):
    n = len(ids)
    return ir.ParticleFrame(time=time, step=int(round(time / 1e-3)), id=np.array(ids),
                            x=np.array(xs, float).reshape(n, 3),
                            v=np.array(vs, float).reshape(n, 3),
                            radius=np.full(n, 0.003), insertion_time=np.zeros(n),
                            quadrant=np.zeros(n, int))


frames = []
for k, tt in enumerate(np.arange(0, 6.0001, 0.05)):
    z_osc = 0.10 + 0.01 * math.sin(2 * tt)               # fluctuating around z = 0.10 m
    v_osc = 0.02 * (1 if math.cos(2 * tt) >= 0 else -1)
    z_up = 0.03 + 0.06 * tt                              # carried up, leaves at ~2 s
    ids, xs, vs = [1, 3], [[0.0889, 0, z_osc], [0.0889, 0.005, 0.08]], \
        [[0, 0, v_osc], [0, 0, 0]]
    if z_up < 0.15:
        ids.append(2)
        xs.append([0.0889, -0.005, z_up])
        vs.append([0, 0, 0.06])
    frames.append(frame(tt, ids, xs, vs))
counts, fl = trajectories.fluctuation(FakeRun(), frames, 4.2, 0.005)
check(fl[-1] == {1}, f"fluctuating at the end: {sorted(fl[-1])} (want [1])")
check(all(len(f) == 0 for f, fr in zip(fl, frames) if fr.time < 4.2 - 1e-9),
      "no grain fluctuating before T_f")

frames = [frame(tt, [7], [[0.01 + 0.03 * tt, 0, 0]], [[0.03, 0, 0]])
          for tt in np.arange(0, 3.0001, 0.05)]
cr = region_speeds.crossings(frames, 0, 0.0381, 0.0635)
check(len(cr) == 1 and cr[0][4] == -1 and cr[0][5] == 1 and abs(cr[0][3].mean() - 0.03) < 1e-12,
      "one complete crossing at 0.03 m/s")

lo, hi = pipe.bend_range()[0] - 0.5 * D, pipe.bend_range()[1] + 0.5 * D
frames = [frame(tt, [1, 2, 3], [[0.06, 0, 0], [0.052 + 0.002 * tt, 0, 0],
                                [0.055, 0, 0] if tt < 3 else [0.0889, 0, 0.127]],
                [[0, 0, 0], [0.002, 0, 0], [0.05, 0, 0]]) for tt in (0.0, 1.0, 4.0)]
kept, drift, n0, t0 = settled.bed_drift(FakeRun(), frames, lo, hi, 3.0)
check(n0 == 3 and t0 == 1.0 and abs(kept - 2 / 3) < 1e-12 and abs(drift - 0.001) < 1e-12,
      f"bed drift: {n0} grains at t = {t0}, kept {kept}, drift {drift} (want 3, 1, 2/3, 0.001)")

tt = np.round(np.arange(8.0, 15.0001, 0.05), 10)
col = {"time": tt, "U": np.where(tt < 10, 0.06, 0.06 + 0.01 * np.ceil(tt - 10 - 1e-9)),
       "grains_elbow": np.where(tt < 11.5 + 1e-9, 100.0, 85.0),
       "elbow_speed_p10": np.where(tt < 12 + 1e-9, 0.005, 0.02),
       "elbow_contacts": np.where(tt < 13 + 1e-9, 200.0, 30.0)}
col["grains_elbow"][np.argmin(np.abs(tt - 10.5))] = 80.0
ev = {e[0]: e for e in mitigation.bed_events(col, 10.0, 0.06, 0.10, 0.01, 0.20, 15.0)}
want = {"bed_leave": (11.55, 0.08), "bed_slip": (12.05, 0.09), "bed_break": (13.05, 0.10)}
for name, (t_w, u_w) in want.items():
    e = ev[name]
    check(abs(e[3] - t_w) < 1e-9 and abs(e[4] - u_w) < 1e-12 and e[8] == "reached",
          f"{name}: t = {e[3]}, U = {e[4]} (want {t_w}, {u_w}), {e[8]}")
col["elbow_speed_p10"] = np.full(len(tt), 0.02)
e = {e[0]: e for e in mitigation.bed_events(col, 10.0, 0.06, 0.10, 0.01, 0.20, 15.0)}["bed_slip"]
check("already held" in e[8], f"bed_slip true before the rise flagged: {e[8]}")

class FakeRunMu(FakeRun):
    case = {"particles": {"friction": 0.25}, "wall": {"friction": 0.25}}


xs = [[0.06, 0.0, -0.009], [0.06, 0.0, -0.003], [0.01, 0.0, -0.009]]  # two in the elbow, one not
fr = frame(1.0, [1, 2, 3], xs, [[0, 0, 0]] * 3)
x = np.array(xs, float)
cf = ir.ContactFrame(time=1.0, step=fr.step, p0=x[[0, 1, 0, 2]],
                     p1=np.array([[0.06, 0, -0.0127], [0.06, 0, -0.0127], x[1], [0.01, 0, -0.0127]]),
                     normal_force=np.array([1.0, 2.0, 1.0, 1.0]), wall=np.array([1, 1, 0, 1]),
                     extra={"tangential_force": np.array([[0.25, 0, 0], [0, 0.2, 0], [0, 0, 0.2],
                                                          [0.25, 0, 0]])})
mob = settled.mobilisation(FakeRunMu(), [fr], {fr.step: cf}, lo, hi, 1.0)
check(abs(mob[0] - 0.5) < 1e-12 and abs(mob[1] - 0.7) < 1e-12 and mob[2] == 0.0
      and abs(mob[3] - 0.8) < 1e-12, f"mobilisation: {mob} (want 0.5, 0.7, 0, 0.8)")

if failures:
    print(f"{len(failures)} definition check(s) failed")
    sys.exit(1)
print("ok: all definition checks passed")
