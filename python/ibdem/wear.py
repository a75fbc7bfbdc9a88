"""Wall-wear map: where and how hard the grains work on the pipe wall (docs/engineering.md).

The wall is cut into elements of the (s, theta) surface: n_s elements along the centreline
(length ~ `ds`, default D/4, an integer number per segment) times n_theta around it (default 36),
theta measured in the section frame from e_bend (toward the bend's outer wall) toward e_across,
so theta = 0 is the outer wall of the bend (the bottom, -z, of the horizontal leg; +x of the
riser) and theta = 180 deg the inner wall. Element area: R dtheta ds on a straight segment and
R ds [dtheta + (R / Rc)(sin theta1 - sin theta0)] on a bend (the torus' area element
R (Rc + R cos theta) dtheta dphi), so the elements tile the wall exactly.

For every grain-wall contact of every contact frame (vtk/contacts_<step>.vtp: grain centre p0,
wall point p1, |F_n|, F_t) and its grain in the particle frame of the same step (v, omega,
radius): the contact normal n = (p1 - p0)/|p1 - p0|, the velocity of the grain's material at
the contact point v_c = v + omega x (|p1 - p0| n), its normal part v_n = v_c.n (> 0 toward the
wall) and its tangential (sliding) part v_t = v_c - v_n n. The rates, summed per element:

| quantity | definition | unit |
|---|---|---|
| `impact_power` | sum \\|F_n\\| max(v_n, 0): work rate of the normal force on approach (EDEM's cumulative normal energy, per time) | W |
| `shear_power` | sum \\|F_t\\| \\|v_t\\|: friction work rate (EDEM's cumulative tangential energy, per time; the sliding work) | W |
| `archard_rate` | sum \\|F_n\\| \\|v_t\\|: Archard's load x sliding speed (worn volume rate = k/H x it, k the wear coefficient, H the hardness) | N m/s = W |
| `contacts` | mean number of wall contacts | – |

Each rate is sampled at the output frames and held over the interval to the next (rectangle
rule over the frames of [t0, t_end]); divided by the element area and multiplied by the
duration it gives the energies per area written as `impact_energy`, `shear_work`, `archard_work`
(J/m^2) over the window, and `relative_wear` = shear_work / its maximum over the wall (EDEM's
relative wear, 0-1). **Approximation**: the frames (every output.every, 0.05 s in the paper's
cases) are samples of contacts lasting ~1e-4 s (impacts) to seconds (the bed): the sliding of a
resting bed's contacts is captured, the energy of the short impacts between frames is not; an
in-run accumulator at every DEM step gives both: src/dem/wall_wear.hpp (dem::WallWear), whose
sums the program is to write as RUN/wall_wear.csv (columns IN_RUN_COLUMNS); when that file
exists, write() uses it instead of the frames (`wear_source` in wear_summary.csv says which).
"""
import math
import os

import numpy as np

from ibdem import reader as ir
from ibdem.progress import Progress


class WallMesh:
    """The (s, theta) elements of the pipe's wall."""

    def __init__(self, pipe, ds=None, n_theta=36):
        self.pipe = pipe
        ds = ds or pipe.diameter / 4
        edges, kinds = [], []
        for seg in pipe.segments:
            n = max(1, int(math.floor(seg.length / ds + 0.5)))  # as std::lround (dem::WallWear)
            e = seg.s0 + np.arange(n) * seg.length / n
            edges.append(e)
            kinds += [seg] * n
        self.s_edges = np.append(np.concatenate(edges), pipe.length)
        self.seg_of = kinds
        self.n_theta = n_theta
        self.th_edges = np.linspace(0.0, 2 * math.pi, n_theta + 1)
        R = pipe.radius
        area = np.zeros((len(kinds), n_theta))
        for i, seg in enumerate(kinds):
            L = self.s_edges[i + 1] - self.s_edges[i]
            dth = np.diff(self.th_edges)
            if seg.kind == "bend":
                area[i] = R * L * (dth + (R / seg.rc) * np.diff(np.sin(self.th_edges)))
            else:
                area[i] = R * L * dth
        self.area = area

    @property
    def shape(self):
        return self.area.shape

    def element_of(self, x):
        """(i_s, i_theta) of the elements holding wall points x (n, 3)."""
        s, _, _ = self.pipe.locate(x)
        i_s = np.clip(np.searchsorted(self.s_edges, s, side="right") - 1, 0, len(self.seg_of) - 1)
        th = np.zeros(len(x))
        for k in range(len(x)):  # section frames are per s
            c, t, eb, ea = self.pipe.section_frame(s[k])
            r = x[k] - c
            th[k] = math.atan2(r @ ea, r @ eb) % (2 * math.pi)
        i_t = np.clip((th / (2 * math.pi) * self.n_theta).astype(int), 0, self.n_theta - 1)
        return i_s, i_t

    def wall_points(self, s, th):
        """Wall points at arc lengths s and angles th (arrays of one shape)."""
        s, th = np.broadcast_arrays(np.asarray(s, float), np.asarray(th, float))
        out = np.zeros(s.shape + (3,))
        for idx in np.ndindex(s.shape):
            c, t, eb, ea = self.pipe.section_frame(float(s[idx]))
            out[idx] = c + self.pipe.radius * (math.cos(th[idx]) * eb + math.sin(th[idx]) * ea)
        return out


def accumulate(run, mesh=None, t0=0.0, t1=math.inf, progress=True):
    """(mesh, sums dict of (n_s, n_theta) arrays of the rates x time, duration, frames used)."""
    mesh = mesh or WallMesh(run.pipe)
    cframes = [c for c in run.contact_frames() if t0 <= c.time <= t1]
    if not cframes:
        raise ir.Skip(f"{run.path}: no contact frames (output.vtk = false?) in the window")
    pframes = {fr.step: fr for fr in run.particle_frames()}
    sums = {k: np.zeros(mesh.shape) for k in ("impact", "shear", "archard", "contacts")}
    times = [c.time for c in cframes]
    dts = np.diff(times + [times[-1] + (times[-1] - times[-2] if len(times) > 1 else 0.0)])
    used = 0
    bar = Progress("wear: contact frames", len(cframes), enabled=progress)
    for cf, dt in zip(cframes, dts):
        bar.step()
        pf = pframes.get(cf.step)
        w = cf.wall == 1
        if pf is None or not w.any() or dt <= 0:
            continue
        i, _ = ir.contact_indices(pf, cf)
        sel = w & (i >= 0)
        if not sel.any():
            continue
        used += 1
        p0, p1 = cf.p0[sel], cf.p1[sel]
        g = i[sel]
        arm = p1 - p0
        r = np.linalg.norm(arm, axis=1)
        n = arm / r[:, None]
        om = pf.omega[g] if pf.omega is not None else np.zeros((len(g), 3))
        vc = pf.v[g] + np.cross(om, arm)
        vn = np.einsum("ij,ij->i", vc, n)
        vt = np.linalg.norm(vc - vn[:, None] * n, axis=1)
        fn = np.abs(cf.normal_force[sel])
        ft = cf.extra.get("tangential_force")
        ft = np.linalg.norm(ft[sel], axis=1) if ft is not None else np.zeros(len(g))
        i_s, i_t = mesh.element_of(p1)
        np.add.at(sums["impact"], (i_s, i_t), fn * np.maximum(vn, 0.0) * dt)
        np.add.at(sums["shear"], (i_s, i_t), ft * vt * dt)
        np.add.at(sums["archard"], (i_s, i_t), fn * vt * dt)
        np.add.at(sums["contacts"], (i_s, i_t), dt)
    bar.done()
    duration = float(np.sum(dts))
    return mesh, sums, duration, used


IN_RUN_COLUMNS = ["i_s", "i_theta", "s0", "s1", "theta0_deg", "theta1_deg", "area", "impact",
                  "shear", "archard", "contact_time", "duration"]


def from_run_table(run, mesh=None):
    """(mesh, sums, duration, rows) from RUN/wall_wear.csv, the in-run sums of the program's
    accumulator (src/dem/wall_wear.hpp: every DEM step, no sampling), or None when the run has
    none. Columns IN_RUN_COLUMNS; its elements must be this mesh's (checked)."""
    path = os.path.join(run.path, "wall_wear.csv")
    if not os.path.exists(path):
        return None
    t = ir.read_csv_table(path)
    mesh = mesh or WallMesh(run.pipe)
    ns, nt = mesh.shape
    if len(t.get("i_s", [])) != ns * nt or not np.allclose(
            np.unique(t["s0"]), mesh.s_edges[:-1], atol=1e-12):
        raise ValueError(f"{path}: its elements are not the wall mesh of this pipe "
                         f"({len(t.get('i_s', []))} rows, want {ns * nt})")
    sums = {k: np.zeros(mesh.shape) for k in ("impact", "shear", "archard", "contacts")}
    i, j = t["i_s"].astype(int), t["i_theta"].astype(int)
    for k, col in (("impact", "impact"), ("shear", "shear"), ("archard", "archard"),
                   ("contacts", "contact_time")):
        sums[k][i, j] = t[col]
    duration = float(t["duration"][0]) if len(t["duration"]) else 0.0
    return mesh, sums, duration


def table(mesh, sums, duration):
    """Rows of wear.csv: one per element."""
    A = mesh.area
    shear = sums["shear"] / A
    smax = shear.max() if shear.size and shear.max() > 0 else 1.0
    rows = []
    for i in range(mesh.shape[0]):
        for j in range(mesh.shape[1]):
            sm = 0.5 * (mesh.s_edges[i] + mesh.s_edges[i + 1])
            tm = 0.5 * (mesh.th_edges[j] + mesh.th_edges[j + 1])
            x = mesh.wall_points(sm, tm)
            rows.append([i, j, mesh.s_edges[i], mesh.s_edges[i + 1],
                         math.degrees(mesh.th_edges[j]), math.degrees(mesh.th_edges[j + 1]),
                         *x.tolist(), A[i, j], sums["impact"][i, j] / A[i, j], shear[i, j],
                         sums["archard"][i, j] / A[i, j], shear[i, j] / smax,
                         sums["contacts"][i, j] / duration if duration > 0 else 0.0])
    return rows


COLUMNS = ["i_s", "i_theta", "s0", "s1", "theta0_deg", "theta1_deg", "x", "y", "z", "area",
           "impact_energy", "shear_work", "archard_work", "relative_wear", "contacts"]


def write_vtp(path, mesh, sums, duration):
    """The wall as a quad surface (VTK XML PolyData, the program's appended-raw layout), one
    cell per element with the quantities of wear.csv."""
    from ibdem import vtkxml
    ns, nt = mesh.shape
    S, T = np.meshgrid(mesh.s_edges, mesh.th_edges[:-1], indexing="ij")
    pts = mesh.wall_points(S, T).reshape(-1, 3)
    polys = [[i * nt + j, (i + 1) * nt + j, (i + 1) * nt + (j + 1) % nt, i * nt + (j + 1) % nt]
             for i in range(ns) for j in range(nt)]
    A = mesh.area
    shear = sums["shear"] / A
    smax = shear.max() if shear.max() > 0 else 1.0
    cells = {"impact_energy": sums["impact"] / A, "shear_work": shear,
             "archard_work": sums["archard"] / A, "relative_wear": shear / smax,
             "contacts": sums["contacts"] / max(duration, 1e-300), "area": A}
    vtkxml.write_polydata(path, pts, cell_data={k: np.ravel(v) for k, v in cells.items()},
                          polys=polys)


def plot(path, mesh, sums, margin=None):
    """The wall unrolled over the bend (s from the bend's start - margin to its end + margin,
    default 1 D; theta from -180 to 180 deg, 0 the outer wall of the bend, the bottom of the
    horizontal leg): shear work and impact energy per area."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    pipe = mesh.pipe
    br = pipe.bend_range() or (0.0, pipe.length)
    margin = pipe.diameter if margin is None else margin
    lo, hi = br[0] - margin, br[1] + margin
    keep = (mesh.s_edges[1:] > lo) & (mesh.s_edges[:-1] < hi)
    idx = np.nonzero(keep)[0]
    sE = mesh.s_edges[idx[0]:idx[-1] + 2]
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.2))
    for a, key, label in ((ax[0], "shear", "shear work (J/m²)"),
                          (ax[1], "impact", "impact energy (J/m²)")):
        v = (sums[key] / mesh.area)[idx]
        half = mesh.n_theta // 2  # theta from -180 to 180 deg: the outer wall in the middle
        v = np.roll(v, half, axis=1)
        th = np.degrees(mesh.th_edges) - np.degrees(mesh.th_edges[half])
        m = a.pcolormesh(sE / pipe.diameter, th, v.T, shading="flat", cmap="inferno")
        fig.colorbar(m, ax=a, label=label)
        for sb in br:
            a.axvline(sb / pipe.diameter, color="c", lw=0.8, ls="--")
        a.set_xlabel("s / D (centreline; dashed: the bend)")
        a.set_ylabel("θ (deg; 0 outer wall, ±180 inner)")
        a.set_yticks(range(-180, 181, 60))
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


def write(run, out, t0=0.0, t1=math.inf, progress=True):
    """wear.csv, wear.vtp, wear.png and wear_summary.csv into out; returns summary rows."""
    os.makedirs(out, exist_ok=True)
    in_run = from_run_table(run) if t0 <= 0.0 and not np.isfinite(t1) else None
    if in_run is not None:
        mesh, sums, duration = in_run
        used, source = -1, "in-run sums (RUN/wall_wear.csv, every DEM step)"
    else:
        mesh, sums, duration, used = accumulate(run, None, t0, t1, progress)
        source = "contact frames (sampled at the outputs)"
    ir.write_csv(os.path.join(out, "wear.csv"), COLUMNS, table(mesh, sums, duration))
    write_vtp(os.path.join(out, "wear.vtp"), mesh, sums, duration)
    plot(os.path.join(out, "wear.png"), mesh, sums)
    A = mesh.area
    shear = sums["shear"] / A
    k = np.unravel_index(np.argmax(shear), shear.shape)
    summary = [
        ("wear_source", source, "-", "where the sums come from"),
        ("wear_frames", used, "-", "contact frames with wall contacts used (-1: in-run sums)"),
        ("wear_duration", duration, "s", "time the sampled rates cover"),
        ("wear_shear_work_total", float(sums["shear"].sum()), "J", "sum over the wall of the friction work"),
        ("wear_impact_energy_total", float(sums["impact"].sum()), "J", "sum over the wall of the normal work on approach"),
        ("wear_archard_total", float(sums["archard"].sum()), "J", "sum over the wall of |F_n| |v_t| dt"),
        ("wear_shear_work_max", float(shear.max()), "J/m2", "largest shear work per area of an element"),
        ("wear_max_s", float(0.5 * (mesh.s_edges[k[0]] + mesh.s_edges[k[0] + 1])), "m", "arc length of that element"),
        ("wear_max_theta", float(math.degrees(0.5 * (mesh.th_edges[k[1]] + mesh.th_edges[k[1] + 1]))), "deg", "its angle from the outer wall"),
    ]
    ir.write_summary(os.path.join(out, "wear_summary.csv"), summary)
    return summary
