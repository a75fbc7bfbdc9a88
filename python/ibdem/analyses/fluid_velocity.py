"""Time-averaged velocity of the liquid in the plane y = 0 and at pipe cross-sections (the
paper's Fig. 12: "time-averaged velocities of the liquid in a lateral section of the pipe (plane
y = 0) ... the averages were computed over the complete time span"; Fig. 13a: "time-averaged
velocities (magnitude) ... at some pipe cross sections").

Input: the fluid images of the run (fields.fluid_means: the driver's fluid_mean.vti and
fluid_mean_y0.vti, arrays mean_velocity / mean_fluid_fraction, else the mean of the fluid.pvd /
fluid_y0.pvd snapshot images over the whole run except t = 0). Cell-centred velocity (each MAC
component averaged from the cell's two faces, src/app/fluid_fields.hpp). Plane y = 0: the cells
of the y = 0 image whose centre is inside the pipe. Sections (fields.default_sections): the box
mean interpolated trilinearly at bin centres h x h (--bin, default 1 mm); u_axial = u . t,
u_bend = u . e_bend (toward the bend's outer wall), u_across = u . e_across (the secondary, Dean
flow is (u_bend, u_across)). Within about one cell of the wall the interpolation mixes in the
wall cells (zero velocity): a first-order wall layer.
Skipped (no files) when the run has no fluid images (DEM-only runs).

Outputs: fluid_velocity.csv (plane y = 0: x, z, ux, uy, uz, magnitude), fluid_velocity_sections.csv
(section, s, a, b, x, y, z, u_axial, u_bend, u_across, magnitude), fluid_velocity_summary.csv,
fluid_velocity.png (|u| in the plane y = 0 and |u| on the sections, in-plane arrows).
"""
import os
import sys

import numpy as np

from ibdem import fields
from ibdem import reader as ir
from ibdem.analyses import void_fraction

NAME = "fluid_velocity"


def run(run, out, bin=1e-3, max_frames=40):
    box, plane, how = fields.fluid_means(run, 0.0, max_frames)
    if plane is None or "velocity" not in plane.arrays:
        raise ir.Skip("no fluid images (fluid_mean_y0.vti or fluid_y0.pvd) in the run")
    X, Z, inside = fields.plane_cells(run.pipe, plane)
    u = plane.arrays["velocity"][:, 0, :, :]
    mag = np.linalg.norm(u, axis=2)
    mag = np.where(inside, mag, np.nan)
    rows = [(x, z, *uu, m) for x, z, uu, m, ok in
            zip(X.ravel(), Z.ravel(), u.reshape(-1, 3), mag.ravel(), inside.ravel()) if ok]
    ir.write_csv(os.path.join(out, NAME + ".csv"), ["x", "z", "ux", "uy", "uz", "magnitude"], rows)
    sections = fields.default_sections(run.pipe)
    sec_rows, plot_rows = [], []
    for label, s in sections:
        a, b, pts, (c, t, eb, ea) = fields.section_grid(run.pipe, s, bin)
        if box is None:
            continue
        v = fields.trilinear(box, "velocity", pts)
        for aa, bb, p, vv in zip(a, b, pts, v):
            row = (label, s, aa, bb, *p, vv @ t, vv @ eb, vv @ ea, np.linalg.norm(vv))
            sec_rows.append(row)
            plot_rows.append(row[:7] + (row[10],))
    ir.write_csv(os.path.join(out, NAME + "_sections.csv"),
                 ["section", "s", "a", "b", "x", "y", "z", "u_axial", "u_bend", "u_across",
                  "magnitude"], sec_rows)
    summary = [
        ("fluid_velocity_source", how, "-", "which fluid files were averaged"),
        ("fluid_velocity_max_y0", float(np.nanmax(mag)), "m/s",
         "largest |u| in the plane y = 0 (in-pipe cells)"),
        ("fluid_velocity_mean_y0", float(np.nanmean(mag)), "m/s",
         "mean |u| over the in-pipe cells of the plane y = 0"),
        ("inlet_velocity", run.inlet_velocity, "m/s", "U of the case (inlet.velocity)"),
    ]
    ir.write_summary(os.path.join(out, NAME + "_summary.csv"), summary)
    vmax = float(np.nanmax(mag)) if np.isfinite(mag).any() else 1.0
    void_fraction.plot(run, out, X[0], Z[:, 0], mag, plot_rows, sections, "|u| (m/s)",
                       f"time-averaged liquid velocity: {how}", NAME, 0.0, vmax, "jet")
    return summary


def _args(ap):
    ap.add_argument("--bin", type=float, default=1e-3, help="section bin size (m)")
    ap.add_argument("--max-frames", type=int, default=40, help="fluid images averaged at most")


def main():
    return ir.analysis_main(__doc__, run, _args)


if __name__ == "__main__":
    main()
