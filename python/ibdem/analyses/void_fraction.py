"""Time-averaged void fraction (liquid = 1, solid = 0) in the plane y = 0 and at pipe
cross-sections (the paper's Fig. 10a: "time-averaged void fractions in plane y = 0 ... the average
was computed from the instant when the first particle reached the pipe outlet until the end of
simulation"; Fig. 13b: "void fractions at some pipe cross sections").

Two sources (--source; the CSV column `source` and the summary say which was used):
  fluid   the fluid's fluid fraction (1 - solid fraction of the cell; fields.fluid_means: the
          driver's fluid_mean*.vti, else the mean of the fluid.pvd / fluid_y0.pvd images from
          t_start). The plane y = 0 is the fluid_y0 image (cells of the grid, h the grid's cell
          size); sections interpolate the box trilinearly. Used by `auto` whenever the run
          wrote fluid images (a resolved-coupling or a single-phase run);
  grains  computed from the grains' positions (`auto` otherwise, e.g. DEM-only runs): each
          particle frame (every output.every) is sampled on a lattice of 4 x 4 x 4 points per
          bin; a point is solid when it lies inside a grain; the bin's void fraction is the
          fraction of its in-pipe points that are not solid, averaged over the frames. Plane
          y = 0: bins of h x h in x-z and thickness h in y (|y| < h/2), h = --bin (default
          1 mm, the paper's grid, d/6). Sections: bins of h x h in the section (fields.py) and
          thickness h along the pipe. Bins with no point in the pipe are nan.
Averaging window t >= t_start, t_start = the time of the first exit through the outlet
(exits.csv, end = 1), as the paper; when no grain reached the outlet, the whole run (t_start = 0,
stated in the summary as `window`).

Outputs: void_fraction.csv (plane y = 0: x, z, void_fraction, source), void_fraction_sections.csv
(section, s, a, b, x, y, z, void_fraction, source; a along e_bend toward the bend's outer wall, b
along e_across = +y for the paper's elbow), void_fraction_summary.csv, void_fraction.png.
"""
import os
import sys

import numpy as np

from ibdem import fields
from ibdem import reader as ir

NAME = "void_fraction"
SUB = 4  # sample points per bin and direction


def window_start(run):
    ex = run.exits()
    t_out = ex["time"][ex["end"] > 0] if len(ex["time"]) else np.zeros(0)
    if len(t_out):
        return float(t_out.min()), "from the first exit through the outlet"
    return 0.0, "whole run (no grain reached the outlet)"


def plane_void(run, frames, h):
    bb_lo, bb_hi = bbox(run)
    hs = h / SUB
    nx = int(np.ceil((bb_hi[0] - bb_lo[0]) / h))
    nz = int(np.ceil((bb_hi[2] - bb_lo[2]) / h))
    xs = bb_lo[0] + (np.arange(nx * SUB) + 0.5) * hs
    zs = bb_lo[2] + (np.arange(nz * SUB) + 0.5) * hs
    ys = -h / 2 + (np.arange(SUB) + 0.5) * hs
    Z, Y, X = np.meshgrid(zs, ys, xs, indexing="ij")   # (z, y, x)
    pts = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    inside = run.pipe.inside(pts).reshape(X.shape)
    solid_sum = np.zeros(X.shape)
    for fr in frames:
        solid = np.zeros(X.shape, bool)
        for c, r in zip(fr.x, fr.radius):
            if abs(c[1]) > r + h / 2:
                continue
            i0 = max(int((c[0] - r - xs[0]) / hs), 0)
            i1 = min(int((c[0] + r - xs[0]) / hs) + 2, len(xs))
            k0 = max(int((c[2] - r - zs[0]) / hs), 0)
            k1 = min(int((c[2] + r - zs[0]) / hs) + 2, len(zs))
            if i0 >= i1 or k0 >= k1:
                continue
            d2 = ((zs[k0:k1, None, None] - c[2]) ** 2 + (ys[None, :, None] - c[1]) ** 2 +
                  (xs[None, None, i0:i1] - c[0]) ** 2)
            solid[k0:k1, :, i0:i1] |= d2 < r * r
        solid_sum += solid & inside
    n = max(len(frames), 1)

    def binsum(a):
        return a.reshape(nz, SUB, SUB, nx, SUB).sum(axis=(1, 2, 4))
    n_in = binsum(inside.astype(float))
    solid_b = binsum(solid_sum) / n
    with np.errstate(invalid="ignore", divide="ignore"):
        void = np.where(n_in > 0, 1.0 - solid_b / n_in, np.nan)
    xc = bb_lo[0] + (np.arange(nx) + 0.5) * h
    zc = bb_lo[2] + (np.arange(nz) + 0.5) * h
    return xc, zc, void, n_in / SUB ** 3


def bbox(run):
    """Bounding box of the pipe (sampled centreline +- R)."""
    s = np.linspace(0, run.pipe.length, 400)
    c, _ = run.pipe.centreline(s)
    return c.min(axis=0) - run.pipe.radius, c.max(axis=0) + run.pipe.radius


def section_void(run, frames, h, s):
    """Void fraction on the bins of the section at arc length s (bins as fields.section_grid):
    a regular lattice in section coordinates (a, b, along t), SUB points per bin and axis."""
    a, b, pts, (c, t, eb, ea) = fields.section_grid(run.pipe, s, h)
    R = run.pipe.radius
    n = int(np.ceil(2 * R / h))
    hs = h / SUB
    ls = (np.arange(n * SUB) + 0.5) * hs - n * h / 2     # sub-point coordinates along a and b
    lt = (np.arange(SUB) + 0.5) * hs - h / 2             # and along t
    A, B, T = np.meshgrid(ls, ls, lt, indexing="ij")
    P = c + A[..., None] * eb + B[..., None] * ea + T[..., None] * t
    inside = run.pipe.inside(P.reshape(-1, 3)).reshape(A.shape)
    solid_sum = np.zeros(A.shape)
    for fr in frames:
        if not fr.n:
            continue
        rel = fr.x - c
        ga, gb, gt = rel @ eb, rel @ ea, rel @ t
        solid = np.zeros(A.shape, bool)
        for x_a, x_b, x_t, r in zip(ga, gb, gt, fr.radius):
            if abs(x_t) > r + h / 2 or abs(x_a) > R + r or abs(x_b) > R + r:
                continue
            i0 = max(int((x_a - r - ls[0]) / hs), 0)
            i1 = min(int((x_a + r - ls[0]) / hs) + 2, len(ls))
            j0 = max(int((x_b - r - ls[0]) / hs), 0)
            j1 = min(int((x_b + r - ls[0]) / hs) + 2, len(ls))
            if i0 >= i1 or j0 >= j1:
                continue
            d2 = ((ls[i0:i1, None, None] - x_a) ** 2 + (ls[None, j0:j1, None] - x_b) ** 2 +
                  (lt[None, None, :] - x_t) ** 2)
            solid[i0:i1, j0:j1, :] |= d2 < r * r
        solid_sum += solid & inside
    nf = max(len(frames), 1)

    def binsum(q):
        return q.reshape(n, SUB, n, SUB, SUB).sum(axis=(1, 3, 4))
    n_in = binsum(inside.astype(float))
    sol = binsum(solid_sum) / nf
    c1 = (np.arange(n) + 0.5) * h - n * h / 2
    AA, BB = np.meshgrid(c1, c1, indexing="ij")
    disc = AA ** 2 + BB ** 2 < R ** 2        # the bins of section_grid, in the same order
    with np.errstate(invalid="ignore", divide="ignore"):
        void = np.where(n_in > 0, 1.0 - sol / n_in, np.nan)[disc]
    return a, b, pts, void


def run(run, out, source="auto", bin=1e-3, max_frames=40):
    h = bin
    t0, why = window_start(run)
    has_grains = os.path.exists(os.path.join(run.path, "particles.pvd")) or \
        os.path.isdir(os.path.join(run.path, "dump"))
    box = plane = None
    if source in ("auto", "fluid"):
        box, plane, how = fields.fluid_means(run, t0, max_frames)
        has_ff = plane is not None and "fluid_fraction" in plane.arrays
        if source == "fluid" and not has_ff:
            raise SystemExit(f"{run.path}: no fluid images with a fluid_fraction array")
        if source == "auto":
            source = "fluid" if has_ff else "grains"
    if source == "grains" and not has_grains:
        raise ir.Skip("no particle outputs and no fluid fluid_fraction images")
    sections = fields.default_sections(run.pipe)
    sec_rows = []
    if source == "fluid":
        X, Z, inside = fields.plane_cells(run.pipe, plane)
        ff = plane.arrays["fluid_fraction"][:, 0, :]
        void = np.where(inside, ff, np.nan)
        xc, zc = X[0], Z[:, 0]
        for label, s in sections:
            a, b, pts, _ = fields.section_grid(run.pipe, s, h)
            v = fields.trilinear(box, "fluid_fraction", pts) if box is not None else \
                np.full(len(a), np.nan)
            sec_rows += [(label, s, *r) for r in zip(a, b, pts[:, 0], pts[:, 1], pts[:, 2], v)]
        what = how
        n_frames = float("nan")
        if how.startswith("driver"):
            t0 = float(run.case.get("output", {}).get("average_start", float("nan")))
            why = "the driver's running means from output.average_start"
    else:
        frames = [fr for fr in run.particle_frames() if fr.time >= t0 - 1e-12]
        xc, zc, void, _ = plane_void(run, frames, h)
        for label, s in sections:
            a, b, pts, v = section_void(run, frames, h, s)
            sec_rows += [(label, s, *r) for r in zip(a, b, pts[:, 0], pts[:, 1], pts[:, 2], v)]
        what = f"grain positions, {len(frames)} frames, {why}"
        n_frames = len(frames)
    Xg, Zg = np.meshgrid(xc, zc)
    keep = np.isfinite(void)
    ir.write_csv(os.path.join(out, NAME + ".csv"), ["x", "z", "void_fraction", "source"],
                 [(x, z, v, source) for x, z, v in zip(Xg[keep], Zg[keep], void[keep])])
    ir.write_csv(os.path.join(out, NAME + "_sections.csv"),
                 ["section", "s", "a", "b", "x", "y", "z", "void_fraction", "source"],
                 [r + (source,) for r in sec_rows])
    mean_void = float(np.nanmean(void)) if keep.any() else float("nan")
    summary = [
        ("void_source", source, "-", what),
        ("void_window_start", t0, "s", why),
        ("void_frames", n_frames, "-", "particle frames averaged (grains source)"),
        ("void_bin", h, "m", "bin size (grains source)"),
        ("void_mean_y0", mean_void, "-", "mean over the in-pipe bins of the plane y = 0"),
        ("void_min_y0", float(np.nanmin(void)) if keep.any() else float("nan"), "-",
         "smallest bin value in the plane y = 0"),
    ]
    ir.write_summary(os.path.join(out, NAME + "_summary.csv"), summary)
    plot(run, out, xc, zc, void, sec_rows, sections, "void fraction", f"{source}: {what}",
         NAME, vmin=0.0, vmax=1.0, cmap="viridis")
    return summary


def plot(run, out, xc, zc, field, sec_rows, sections, label, title, name, vmin, vmax, cmap):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ns = len(sections)
    ncol = 4
    nrow = int(np.ceil(ns / ncol))
    fig = plt.figure(figsize=(11, max(5.5, 2.6 * nrow + 1)))
    gs = fig.add_gridspec(nrow, ncol + 2)
    ax0 = fig.add_subplot(gs[:, :2])
    dx = xc[1] - xc[0] if len(xc) > 1 else 1e-3
    dz = zc[1] - zc[0] if len(zc) > 1 else 1e-3
    im = ax0.imshow(np.ma.masked_invalid(field), origin="lower", cmap=cmap, vmin=vmin, vmax=vmax,
                    extent=(xc[0] - dx / 2, xc[-1] + dx / 2, zc[0] - dz / 2, zc[-1] + dz / 2))
    run.pipe.draw_xz(ax0, lw=0.6)
    for lab, s in sections:
        c, t, eb, ea = run.pipe.section_frame(s)
        p1, p2 = c + run.pipe.radius * eb, c - run.pipe.radius * eb
        ax0.plot([p1[0], p2[0]], [p1[2], p2[2]], "w-", lw=0.8)
    ax0.set_title(f"{label}, plane y = 0", fontsize=9)
    fig.colorbar(im, ax=ax0, shrink=0.7, label=label)
    R = run.pipe.radius
    for k, (lab, s) in enumerate(sections):
        ax = fig.add_subplot(gs[k // ncol, 2 + k % ncol])
        rows = [r for r in sec_rows if r[0] == lab]
        a = np.array([r[2] for r in rows])
        b = np.array([r[3] for r in rows])
        v = np.array([r[7] for r in rows], float)
        if len(a):
            h = np.min(np.diff(np.unique(a))) if len(np.unique(a)) > 1 else 1e-3
            n = int(np.ceil(2 * R / h - 1e-9))
            grid = np.full((n, n), np.nan)
            ia = np.clip(((a + n * h / 2) / h).astype(int), 0, n - 1)
            ib = np.clip(((b + n * h / 2) / h).astype(int), 0, n - 1)
            grid[ia, ib] = v
            # seen from downstream: b (e_across) to the right, a (e_bend, outer wall) down
            ax.imshow(np.ma.masked_invalid(grid), origin="upper", cmap=cmap, vmin=vmin,
                      vmax=vmax, extent=(-n * h / 2, n * h / 2, n * h / 2, -n * h / 2))
        ax.add_patch(plt.Circle((0, 0), R, fc="none", ec="k", lw=0.6))
        ax.set_xlim(-R, R)
        ax.set_ylim(R, -R)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"{lab}\n(s = {s * 1e3:.1f} mm)", fontsize=7)
        if k == 0:
            ax.set_xlabel("b (e_across) ->", fontsize=6)
            ax.set_ylabel("a (e_bend, outer wall) ->", fontsize=6)
    fig.suptitle(title, fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=120)
    plt.close(fig)


def _args(ap):
    ap.add_argument("--source", choices=["auto", "grains", "fluid"], default="auto")
    ap.add_argument("--bin", type=float, default=1e-3, help="bin size (m, default 1 mm)")
    ap.add_argument("--max-frames", type=int, default=40,
                    help="fluid images averaged at most (fluid source)")


def main():
    return ir.analysis_main(__doc__, run, _args)


if __name__ == "__main__":
    main()
