"""A small synthetic run folder with known answers (the paper's elbow), for the package's tests:
no simulation, written in the program's formats (docs/outputs.md) by ibdem.vtkxml.

Frames k = 0..n_frames-1 at t = 0.05 k: `grains_per_frame[k]` grains in the horizontal leg on
the axis line z = -(R - r) (touching the bottom wall), moving along +x at speed `v`, with no
rotation; every grain has one wall contact at (x, 0, -R) with |F_n| = fn and F_t = (-ft, 0, 0);
one grain-grain contact between the first two. fluid_mean.vti: mean_pressure = P0 - G s(x) in
the pipe (G Pa/m), 0 outside; fluid_y0.pvd: one image per frame.
"""
import math
import os

import numpy as np

from ibdem import vtkxml
from ibdem.pipe import PipeGeometry

D = 0.0254
R = D / 2
r = 0.003
V = 0.02
FN = 0.01
FT = 0.002
G = 50.0
P0 = 20.0
DT = 0.05

CASE = """title = "synthetic fixture"
[pipe]
diameter = 0.0254
origin = [0.0, 0.0, 0.0]
direction = [1.0, 0.0, 0.0]
path = [ { straight = 0.0635 }, { bend = 90.0, radius = 0.0254, toward = [0.0, 0.0, 1.0] }, { straight = 0.127 } ]
[fluid]
density = 1000.0
viscosity = 0.001
[inlet]
velocity = 0.06
[coupling]
mode = "resolved"
[particles]
diameter = 0.006
density = 1140.0
friction = 0.25
[insertion]
rate = 50.0
[time]
fluid_step = 0.001
end = {end}
[grid]
cells_per_diameter = 6
[output]
every = 0.05
average_start = 0.0
"""

SERIES_COLS = ["time", "grains", "requested", "inserted", "exited_outlet", "exited_inlet",
               "contacts_grain_grain", "contacts_grain_wall", "grains_horizontal",
               "mean_speed_horizontal", "grains_vertical", "mean_speed_vertical", "pressure_drop",
               "kinetic_energy", "fluid_kinetic_energy", "flow_rate_inlet", "flow_rate_outlet",
               "fluid_dt", "fluid_substeps", "poisson_iterations", "poisson_residual",
               "max_divergence"]


def grain_x(k, n):
    """Centres of the n grains of frame k."""
    x0 = 0.008 + 0.0065 * np.arange(n) + V * DT * k
    return np.column_stack([x0, np.zeros(n), np.full(n, -(R - r))])


def make_run(path, grains_per_frame=(3, 4, 5, 6, 6), fluid=True):
    os.makedirs(os.path.join(path, "vtk"), exist_ok=True)
    nf = len(grains_per_frame)
    with open(os.path.join(path, "case.toml"), "w") as f:
        f.write(CASE.replace("{end}", repr(DT * (nf - 1))))
    pipe = PipeGeometry.from_case({})
    rows, pe, ce, fe = [], [], [], []
    gid = 0
    for k, n in enumerate(grains_per_frame):
        t = DT * k
        step = int(round(t / 0.001))
        x = grain_x(k, n)
        ids = np.arange(n, dtype=np.uint64)
        vel = np.tile([V, 0.0, 0.0], (n, 1))
        name = f"vtk/particles_{step:09d}.vtp"
        vtkxml.write_polydata(os.path.join(path, name), x, verts=True, time=t, point_data={
            "id": ids, "radius": np.full(n, r), "velocity": vel,
            "angular_velocity": np.zeros((n, 3)), "force": np.zeros((n, 3)),
            "insertion_time": 0.01 * np.arange(n, dtype=float), "inlet_quadrant": np.zeros(n, np.int64),
            "fluid_force": np.zeros((n, 3)), "fluid_torque": np.zeros((n, 3))})
        pe.append((t, name))
        # contacts: one wall contact per grain, one grain-grain contact
        wall_pts = x.copy()
        wall_pts[:, 2] = -R
        p0 = np.vstack([x, x[:1]])
        p1 = np.vstack([wall_pts, x[1:2]])
        m = len(p0)
        pts = np.empty((2 * m, 3))
        pts[0::2], pts[1::2] = p0, p1
        nvec = np.zeros((m, 3))
        nvec[:n, 2] = -FN
        tf = np.zeros((m, 3))
        tf[:n, 0] = -FT
        cname = f"vtk/contacts_{step:09d}.vtp"
        vtkxml.write_polydata(os.path.join(path, cname), pts, time=t,
                              lines=np.arange(2 * m).reshape(-1, 2), cell_data={
                                  "normal_force": np.append(np.full(n, FN), 0.001),
                                  "normal_force_vector": nvec, "tangential_force": tf,
                                  "wall": np.append(np.ones(n, np.int64), 0)})
        ce.append((t, cname))
        rows.append([t, n, 50 * t, n, 0, 0, 1, n, 0, math.nan, 0, math.nan, 3.0 + 0.1 * k, 0.0,
                     0.0, 3.04e-5, 3.04e-5, 0.001, 1, 5, 1e-9, 1e-10])
        if fluid:
            img = _fluid_image(pipe, y0=True)
            fname = f"vtk/fluid_y0_{step:09d}.vti"
            vtkxml.write_image(os.path.join(path, fname), *img, time=t)
            fe.append((t, fname))
    vtkxml.write_pvd(os.path.join(path, "particles.pvd"), pe)
    vtkxml.write_pvd(os.path.join(path, "contacts.pvd"), ce)
    if fluid:
        vtkxml.write_pvd(os.path.join(path, "fluid_y0.pvd"), fe)
        o, h, cells, data = _fluid_image(pipe, y0=False)
        data = {"mean_" + k: v for k, v in data.items()}
        vtkxml.write_image(os.path.join(path, "fluid_mean.vti"), o, h, cells, data,
                           time=DT * (nf - 1))
    with open(os.path.join(path, "series.csv"), "w") as f:
        f.write(",".join(SERIES_COLS) + "\n")
        for row in rows:
            f.write(",".join("nan" if isinstance(v, float) and math.isnan(v) else repr(v)
                             for v in row) + "\n")
    with open(os.path.join(path, "exits.csv"), "w") as f:
        f.write("time,id,x,y,z,vx,vy,vz,end,insertion_time,quadrant\n")
    return path


def _fluid_image(pipe, y0):
    h = D / 6 / 2  # coarse: 2 cells per grain diameter... of a 6 mm grain: 2.1 mm
    lo = np.array([0.0, -R - h, -R - h])
    hi = np.array([3.5 * D + R + h, R + h, 6 * D])
    n = np.ceil((hi - lo) / h).astype(int)
    if y0:
        lo[1], n[1] = -h / 2, 1
    xs = [lo[a] + (np.arange(n[a]) + 0.5) * h for a in range(3)]
    Z, Y, X = np.meshgrid(xs[2], xs[1], xs[0], indexing="ij")
    pts = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    s, _, _ = pipe.locate(pts)
    ins = pipe.inside(pts)
    p = np.where(ins, P0 - G * s, 0.0).reshape(Z.shape)
    vel = np.zeros(Z.shape + (3,))
    vel[..., 0] = np.where(ins, 0.06, 0.0).reshape(Z.shape)
    ff = ins.astype(float).reshape(Z.shape)
    return lo, np.array([h, h, h]), tuple(int(v) for v in n), {"velocity": vel, "pressure": p,
                                                               "fluid_fraction": ff}
