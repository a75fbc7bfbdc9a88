"""Shared by void_fraction.py and fluid_velocity.py: the plane y = 0 and the pipe cross-sections
on which the time-averaged fields are shown (the paper's Figs. 10a, 12, 13), and the fluid's
time-averaged cell fields.

Cross-sections (default, the paper's Fig. 13 shows a few along the elbow): at arc lengths
s = 1 D and 2 D from the inlet (horizontal leg), at bend angles 30 and 60 degrees, and at 1 D,
2 D, 3 D and 4 D past the end of the bend (vertical leg); each section is sampled in its frame
(pipe_geometry.section_frame: a along e_bend, toward the bend's outer wall, b along e_across)
on bins of h x h over the disc |(a, b)| < D/2, h = --bin (default 1 mm = the paper's grid, d/6).

Fluid time averages: fluid_mean.vti / fluid_mean_y0.vti (the driver's running means, from
output.average_start) when the run wrote them, else the mean of the snapshot images of
fluid.pvd / fluid_y0.pvd at times >= t_start (the images are instantaneous fields every
output.fluid_every; at most --max-frames of them, evenly spaced, enter the mean).
"""
import math
import os
import sys

import numpy as np

from ibdem import reader as ir


def default_sections(pipe):
    """[(label, s)] of the default cross-sections."""
    D = pipe.diameter
    out = []
    first = pipe.segments[0]
    for k in (1, 2):
        if k * D < first.length or first.kind != "straight":
            out.append((f"inlet+{k}D", k * D))
    br = pipe.bend_range()
    if br:
        bend = next(sg for sg in pipe.segments if sg.kind == "bend")
        for deg in (30, 60):
            if math.radians(deg) < bend.angle:
                out.append((f"bend{deg}deg", br[0] + math.radians(deg) * bend.rc))
        for k in (1, 2, 3, 4):
            if br[1] + k * D < pipe.length:
                out.append((f"bend_end+{k}D", br[1] + k * D))
    return out


def section_grid(pipe, s, h):
    """Bin centres (a, b) of a cross-section and their points (n, 3); also the frame."""
    R = pipe.radius
    n = int(math.ceil(2 * R / h))
    c1 = (np.arange(n) + 0.5) * h - n * h / 2
    A, B = np.meshgrid(c1, c1, indexing="ij")
    m = A ** 2 + B ** 2 < R ** 2
    a, b = A[m], B[m]
    c, t, eb, ea = pipe.section_frame(s)
    pts = c + a[:, None] * eb + b[:, None] * ea
    return a, b, pts, (c, t, eb, ea)


def trilinear(img, name, pts):
    """Trilinear interpolation of a cell array of an ImageData at points (n, 3) from the cell
    centres (clamped at the box edges)."""
    arr = img.arrays[name]
    comp = arr.shape[3:] if arr.ndim == 4 else ()
    f = (pts - img.origin) / img.spacing - 0.5
    out = np.zeros((len(pts),) + comp)
    nx, ny, nz = img.cells
    i0 = np.floor(f).astype(int)
    w = f - i0
    for dx in (0, 1):
        for dy in (0, 1):
            for dz in (0, 1):
                ii = np.clip(i0[:, 0] + dx, 0, nx - 1)
                jj = np.clip(i0[:, 1] + dy, 0, ny - 1)
                kk = np.clip(i0[:, 2] + dz, 0, nz - 1)
                wt = ((w[:, 0] if dx else 1 - w[:, 0]) * (w[:, 1] if dy else 1 - w[:, 1]) *
                      (w[:, 2] if dz else 1 - w[:, 2]))
                v = arr[kk, jj, ii]
                out += (wt[:, None] * v) if comp else wt * v
    return out


def fluid_means(run, t_start=0.0, max_frames=40):
    """(box, plane, how): time-averaged ImageData of the whole box and of the plane y = 0,
    either file may be None; arrays renamed without the mean_ prefix. how says which source."""
    box = run.fluid_image("fluid_mean.vti")
    plane = run.fluid_image("fluid_mean_y0.vti")
    how = []
    for img in (box, plane):
        if img is not None:
            img.arrays = {k[5:] if k.startswith("mean_") else k: v for k, v in img.arrays.items()}
    if box is not None or plane is not None:
        how.append("driver means fluid_mean*.vti")

    def average(pvd):
        entries = [(t, p) for t, p in run.fluid_series(pvd) if t >= t_start - 1e-12]
        if len(entries) > 1 and entries[0][0] == 0.0:
            entries = entries[1:]  # the initial state is not part of the flow
        if not entries:
            return None, 0
        if len(entries) > max_frames:
            idx = np.linspace(0, len(entries) - 1, max_frames).round().astype(int)
            entries = [entries[i] for i in sorted(set(idx))]
        acc = None
        for _, p in entries:
            img = ir.read_vti(p)
            if acc is None:
                acc = img
                acc.arrays = {k: v.astype(float).copy() for k, v in img.arrays.items()}
            else:
                for k in acc.arrays:
                    acc.arrays[k] += img.arrays[k]
        for k in acc.arrays:
            acc.arrays[k] /= len(entries)
        return acc, len(entries)
    if plane is None:
        plane, n = average("fluid_y0.pvd")
        if plane is not None:
            how.append(f"mean of {n} fluid_y0.pvd images, t >= {t_start:g} s")
    if box is None:
        box, n = average("fluid.pvd")
        if box is not None:
            how.append(f"mean of {n} fluid.pvd images, t >= {t_start:g} s")
    return box, plane, "; ".join(how)


def plane_cells(pipe, img):
    """Cell centres (x, z) of a one-cell-thick y = 0 image, and the in-pipe mask (nz, nx)."""
    xs, zs = img.centres(0), img.centres(2)
    X, Z = np.meshgrid(xs, zs)
    pts = np.column_stack([X.ravel(), np.zeros(X.size), Z.ravel()])
    inside = pipe.inside(pts).reshape(X.shape)
    return X, Z, inside
