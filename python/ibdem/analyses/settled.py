"""Settled grains in the elbow against time: count, coordination number and lattice order (the
paper, §4: "a large number of particles settles in the elbow region ... forming a crystal-like
lattice that persists in time"; its Figs. 9-10 and the contact network of settled grains).

Definitions (all per particle output time t):
  elbow        grains whose nearest centreline point lies on the first bend or within
               --margin (default 0.5 D) of arc length before or after it;
  settled      a grain whose speed |v| stayed below v_s (--v-settle, default 0.005 m/s, 1/12 of
               the paper's smallest water velocity 0.06 m/s, about 1 grain diameter per
               1.2 s) in every output frame of the window [t - T_s, t], T_s = --t-settle
               (default 0.5 s), and that is present in all those frames;
  coordination Z_gg: grain-grain contacts of the grain, from vtk/contacts_<step>.vtp of the
               same step (line ends matched bit for bit to the grain centres); Z = Z_gg + its
               grain-wall contacts. Without a contact file: overlap |x_i - x_j| < r_i + r_j
               (and centre distance + r > D/2 for the wall), the DEM's own contact condition;
  neighbours   N_b: grains (settled or not) with centre distance < r_c = 1.2 d (d the grain
               diameter; past the first peak of g(r) of a dense packing of spheres, before its
               second at sqrt(3) d);
  q6           local bond-orientational order of Steinhardt, Nelson & Ronchetti, Phys. Rev. B
               28 (1983) 784: q6(i) = sqrt(4 pi / 13 sum_m |q6m(i)|^2), q6m(i) = (1 / N_b)
               sum_j Y6m(r_ij). By the addition theorem of spherical harmonics this equals
               q6(i) = sqrt(sum_j sum_k P6(r_ij . r_ik / |r_ij| |r_ik|)) / N_b, P6 the Legendre
               polynomial, which is what is computed. Reference values: FCC 0.575, HCP 0.485,
               BCC (8 neighbours) 0.628, simple cubic 0.354; it is trivially 1 for N_b <= 2, so
               mean_q6 is over settled grains with N_b >= 4, and a grain is "crystal-like" when
               N_b >= 6 and q6 >= 0.45 (between the dense crystals and disordered packings,
               ~0.3-0.4 at these N_b).

Outputs: settled.csv (time, grains_elbow, settled_elbow, settled_pipe, mean_z_gg, mean_z,
max_z_gg, mean_neighbours, mean_q6, fraction_z_ge6, fraction_crystal; the means and fractions
are over the settled grains in the elbow, nan when there are none; then over the whole elbow bed:
elbow_speed_median, elbow_speed_p10, elbow_mean_q6, elbow_fraction_crystal,
elbow_roll_ratio_median = |omega| r / |v|), settled_summary.csv (also, over the last --drift-window s, the bed's drift
speed along the pipe and how much of the Coulomb limit its contacts use: the fraction of its
wall and grain-grain contacts at |F_t| >= 0.95 mu |F_n| and the median |F_t| / (mu |F_n|)),
settled.png.
"""
import os
import sys

import numpy as np

from ibdem import reader as ir

NAME = "settled"


def p6(c):
    return (231.0 * c ** 6 - 315.0 * c ** 4 + 105.0 * c ** 2 - 5.0) / 16.0


def q6_local(x, idx, r_c):
    """(q6, N_b) of the grains idx among all centres x."""
    q = np.full(len(idx), np.nan)
    nb = np.zeros(len(idx), int)
    for n, i in enumerate(idx):
        d = x - x[i]
        r = np.linalg.norm(d, axis=1)
        m = (r < r_c) & (r > 0)
        nb[n] = m.sum()
        if nb[n]:
            u = d[m] / r[m, None]
            q[n] = np.sqrt(max(p6(np.clip(u @ u.T, -1, 1)).sum(), 0.0)) / nb[n]
    return q, nb


def coordination(fr, cfr, pipe):
    """(Z_gg, Z_wall) per grain of frame fr, from contact frame cfr (same step) or overlaps."""
    zgg = np.zeros(fr.n, int)
    zw = np.zeros(fr.n, int)
    if cfr is not None:
        i, j = ir.contact_indices(fr, cfr)
        if (i >= 0).all() and ((j >= 0) | (cfr.wall == 1)).all():
            np.add.at(zgg, i[cfr.wall == 0], 1)
            np.add.at(zgg, j[cfr.wall == 0], 1)
            np.add.at(zw, i[cfr.wall == 1], 1)
            return zgg, zw
    for a in range(fr.n):
        d = np.linalg.norm(fr.x - fr.x[a], axis=1)
        m = d < fr.radius + fr.radius[a]
        m[a] = False
        zgg[a] = m.sum()
    if fr.n:
        _, dist, _ = pipe.locate(fr.x)
        zw[:] = dist + fr.radius > pipe.radius
    return zgg, zw


def settled_elbow_flags(run, frames, v_settle=0.005, t_settle=0.5, margin=None):
    """Per frame: (settled, elbow) boolean arrays over its grains. settled = |v| < v_settle in
    every frame of the last t_settle; elbow = nearest centreline point on the first bend or
    within `margin` (default 0.5 D) of arc length of it. Also returns the elbow's arc-length
    range (lo, hi). Shared with mitigation.py."""
    margin = 0.5 * run.pipe.diameter if margin is None else margin
    br = run.pipe.bend_range()
    lo, hi = (br[0] - margin, br[1] + margin) if br else (-np.inf, np.inf)
    slow_since = {}  # id -> time of the first frame of the current run of slow frames
    out = []
    for fr in frames:
        now = {}
        for gid, v in zip(fr.id.tolist(), fr.speed()):
            if v < v_settle:
                now[gid] = slow_since.get(gid, fr.time)
        slow_since = now
        settled = np.array([fr.time - slow_since.get(g, np.inf) >= t_settle - 1e-9
                            for g in fr.id.tolist()], bool)
        if fr.n:
            s, _, _ = run.pipe.locate(fr.x)
            elbow = (s >= lo) & (s <= hi)
        else:
            elbow = np.zeros(0, bool)
        out.append((settled, elbow))
    return out, (lo, hi)


def bed_drift(run, frames, lo, hi, window):
    """How the elbow bed moved over the last `window` seconds: of the grains in the elbow
    [lo, hi] at its start, the fraction still there at its end, and the median arc-length drift
    speed of those that stayed (and the count at the start, and the start time). A resting
    lattice keeps ~all its grains and drifts ~0; a bed that slides or creeps on loses grains
    and drifts at its speed, which an instantaneous speed cannot tell (a grain can jiggle in
    place, and grains crossing the region are fast)."""
    if not frames:
        return np.nan, np.nan, 0, np.nan
    end = frames[-1]
    start = min(frames, key=lambda f: abs(f.time - (end.time - window)))
    if end.time - start.time <= 0 or not start.n:
        return np.nan, np.nan, 0, start.time
    s0, _, _ = run.pipe.locate(start.x)
    at_end = {g: i for i, g in enumerate(end.id.tolist())}
    s1_all = run.pipe.locate(end.x)[0] if end.n else np.zeros(0)
    pick = [i for i, g in enumerate(start.id.tolist()) if lo <= s0[i] <= hi]
    if not pick:
        return np.nan, np.nan, 0, start.time
    kept = [i for i in pick if start.id[i] in at_end and lo <= s1_all[at_end[start.id[i]]] <= hi]
    drift = np.nan
    if kept:
        s1 = s1_all[[at_end[start.id[i]] for i in kept]]
        drift = float(np.median((s1 - s0[kept]) / (end.time - start.time)))
    return len(kept) / len(pick), drift, len(pick), start.time


def mobilisation(run, frames, cmap, lo, hi, window):
    """How much of the Coulomb limit the elbow bed's contacts use over the last `window` s:
    per contact of a grain in the elbow [lo, hi] (arc length), m = |F_t| / (mu |F_n|), mu the
    pair's friction (grain-wall: the smaller of the particles' and the wall's). Returns, for
    grain-wall and grain-grain contacts, the fraction at the limit (m >= 0.95: sliding; the
    LIGGGHTS cap lets the damping push m slightly above 1) and the median m; nan without
    contact files with tangential forces."""
    case = run.case
    mu_p = float(case.get("particles", {}).get("friction", 0.25))
    mu_w = min(mu_p, float(case.get("wall", {}).get("friction", mu_p)))
    if not frames:
        return [np.nan] * 4
    t_end = frames[-1].time
    m_w, m_g = [], []
    for fr in frames:
        if fr.time < t_end - window - 1e-9 or not fr.n:
            continue
        cf = cmap.get(fr.step)
        if cf is None or "tangential_force" not in cf.extra:
            continue
        ft = np.linalg.norm(np.asarray(cf.extra["tangential_force"]).reshape(-1, 3), axis=1)
        fn = np.abs(cf.normal_force)
        i, _ = ir.contact_indices(fr, cf)
        s_arc, _, _ = run.pipe.locate(fr.x)
        ok = (i >= 0) & (fn > 0)
        inb = np.zeros(len(i), bool)
        inb[ok] = (s_arc[i[ok]] >= lo) & (s_arc[i[ok]] <= hi)
        w = inb & (cf.wall == 1)
        g = inb & (cf.wall == 0)
        m_w += list(ft[w] / (mu_w * fn[w]))
        m_g += list(ft[g] / (mu_p * fn[g]))
    out = []
    for m in (m_w, m_g):
        m = np.array(m)
        out += [float((m >= 0.95).mean()), float(np.median(m))] if len(m) else [np.nan] * 2
    return out


def run(run, out, v_settle=0.005, t_settle=0.5, margin=None, r_cut=1.2, drift_window=3.0):
    frames = run.particle_frames()
    cmap = {c.step: c for c in run.contact_frames()}
    d = run.grain_diameter
    margin = 0.5 * run.pipe.diameter if margin is None else margin
    flags, (lo, hi) = settled_elbow_flags(run, frames, v_settle, t_settle, margin)
    rows = []
    for fr, (settled, elbow) in zip(frames, flags):
        spd = fr.speed()
        se = np.flatnonzero(settled & elbow)
        row = [fr.time, int(elbow.sum()), len(se), int(settled.sum())]
        if len(se):
            zgg, zw = coordination(fr, cmap.get(fr.step), run.pipe)
            q, nb = q6_local(fr.x, se, r_cut * d)
            z = zgg[se] + zw[se]
            ok = nb >= 4
            row += [zgg[se].mean(), z.mean(), int(zgg[se].max()), nb.mean(),
                    q[ok].mean() if ok.any() else np.nan, (zgg[se] >= 6).mean(),
                    ((nb >= 6) & (q >= 0.45)).mean()]
        else:
            row += [np.nan, np.nan, 0, np.nan, np.nan, np.nan, np.nan]
        # the whole elbow bed, settled or not: how fast its grains move and how ordered it is
        # (a bed can be a lattice that creeps)
        ee = np.flatnonzero(elbow)
        if len(ee):
            q, nb = q6_local(fr.x, ee, r_cut * d)
            ok = nb >= 4
            # rolling (|omega| r = |v|) or sliding (|omega| r << |v|)
            roll = (np.linalg.norm(fr.omega[ee], axis=1) * fr.radius[ee] /
                    np.maximum(spd[ee], 1e-12)) if fr.omega is not None else np.full(len(ee), np.nan)
            row += [float(np.median(spd[ee])), float(np.percentile(spd[ee], 10)),
                    q[ok].mean() if ok.any() else np.nan,
                    ((nb >= 6) & (q >= 0.45)).mean(), float(np.median(roll))]
        else:
            row += [np.nan] * 5
        rows.append(row)
    header = ["time", "grains_elbow", "settled_elbow", "settled_pipe", "mean_z_gg", "mean_z",
              "max_z_gg", "mean_neighbours", "mean_q6", "fraction_z_ge6", "fraction_crystal",
              "elbow_speed_median", "elbow_speed_p10", "elbow_mean_q6", "elbow_fraction_crystal",
              "elbow_roll_ratio_median"]
    ir.write_csv(os.path.join(out, NAME + ".csv"), header, rows)
    a = np.array(rows, float).reshape(-1, len(header))
    last = a[-1] if len(a) else np.full(len(header), np.nan)
    summary = [
        ("settled_elbow_end", int(last[2]), "-",
         f"grains in the elbow with |v| < {v_settle} m/s for >= {t_settle} s, last frame"),
        ("settled_elbow_max", int(np.nanmax(a[:, 2])) if len(a) else 0, "-", "largest over time"),
        ("settled_pipe_end", int(last[3]), "-", "settled grains anywhere in the pipe, last frame"),
        ("mean_z_gg_end", last[4], "-", "mean grain-grain coordination of settled elbow grains"),
        ("mean_z_end", last[5], "-", "the same with wall contacts"),
        ("mean_q6_end", last[8], "-", "mean Steinhardt q6 (settled elbow grains, N_b >= 4)"),
        ("fraction_crystal_end", last[10], "-", "fraction with N_b >= 6 and q6 >= 0.45"),
        ("elbow_s_range", f"{lo:.6g}:{hi:.6g}", "m", "arc-length range of the elbow region"),
        ("elbow_speed_median_end", last[11], "m/s",
         "median |v| of all grains in the elbow, last frame"),
        ("elbow_speed_p10_end", last[12], "m/s", "its 10th percentile"),
        ("elbow_mean_q6_end", last[13], "-",
         "mean q6 of all grains in the elbow (N_b >= 4), last frame"),
        ("elbow_fraction_crystal_end", last[14], "-",
         "fraction of all elbow grains with N_b >= 6 and q6 >= 0.45, last frame"),
    ]
    kept, drift, n_drift, t0 = bed_drift(run, frames, lo, hi, drift_window)
    summary += [
        ("elbow_roll_ratio_median_end", last[15], "-",
         "median |omega| r / |v| of the elbow grains, last frame (1 rolling, 0 sliding)"),
        ("elbow_kept_fraction", kept, "-",
         f"of the {n_drift} grains in the elbow at t = {t0:.6g} s, the fraction still there "
         f"{drift_window} s later (a resting lattice: ~1)"),
        ("elbow_drift_speed_median", drift, "m/s",
         "median arc-length drift (s_end - s_start) / T of those kept (a resting lattice: ~0)"),
    ]
    mob = mobilisation(run, frames, cmap, lo, hi, drift_window)
    summary += [
        ("elbow_wall_contacts_at_limit", mob[0], "-",
         f"over the last {drift_window} s, the fraction of the elbow grains' wall contacts at "
         "the Coulomb limit, |F_t| >= 0.95 mu |F_n| (sliding)"),
        ("elbow_wall_mobilisation_median", mob[1], "-", "median |F_t| / (mu |F_n|) of those"),
        ("elbow_grain_contacts_at_limit", mob[2], "-",
         "the same for their grain-grain contacts"),
        ("elbow_grain_mobilisation_median", mob[3], "-", "median |F_t| / (mu |F_n|) of those"),
    ]
    ir.write_summary(os.path.join(out, NAME + "_summary.csv"), summary)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(3, 1, figsize=(7, 7.5), sharex=True)
    t = a[:, 0]
    ax[0].plot(t, a[:, 1], "0.5", label="grains in the elbow")
    ax[0].plot(t, a[:, 2], "k-", label="settled in the elbow")
    ax[0].plot(t, a[:, 3], "b:", label="settled in the pipe")
    ax[0].set_ylabel("grains")
    tw = ax[0].twinx()
    tw.plot(t, a[:, 11], "r-", lw=0.8, label="median |v| in the elbow")
    tw.plot(t, a[:, 12], "r:", lw=0.8, label="10th percentile")
    tw.axhline(v_settle, color="r", lw=0.5, ls="--")
    tw.set_ylabel("speed (m/s)", color="r")
    tw.legend(fontsize=7, loc="lower right")
    ax[1].plot(t, a[:, 4], "k-", label="mean Z grain-grain")
    ax[1].plot(t, a[:, 5], "r-", label="mean Z with wall")
    ax[1].plot(t, a[:, 7], "g--", label=f"mean neighbours (< {r_cut} d)")
    ax[1].set_ylabel("coordination")
    ax[2].plot(t, a[:, 8], "k-", label="mean q6 (N_b >= 4)")
    ax[2].plot(t, a[:, 10], "m-", label="fraction crystal-like")
    ax[2].plot(t, a[:, 9], "c--", label="fraction Z_gg >= 6")
    ax[2].plot(t, a[:, 13], "0.4", lw=0.8, label="mean q6, whole elbow bed")
    for ref, lab in ((0.575, "FCC"), (0.485, "HCP")):
        ax[2].axhline(ref, color="0.7", lw=0.6, ls=":")
        ax[2].text(t[0] if len(t) else 0, ref, lab, fontsize=6, color="0.5", va="bottom")
    ax[2].set_ylabel("order")
    ax[2].set_xlabel("t (s)")
    for x in ax:
        x.legend(fontsize=7, loc="upper left")
    fig.suptitle(f"settled: |v| < {v_settle} m/s for {t_settle} s; elbow: bend +- "
                 f"{margin * 1e3:.1f} mm", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, NAME + ".png"), dpi=120)
    plt.close(fig)
    return summary


def _args(ap):
    ap.add_argument("--v-settle", type=float, default=0.005, help="settled speed (m/s)")
    ap.add_argument("--t-settle", type=float, default=0.5, help="settled duration (s)")
    ap.add_argument("--margin", type=float, default=None,
                    help="elbow region: bend +- this arc length (m, default 0.5 D)")
    ap.add_argument("--drift-window", type=float, default=3.0,
                    help="the elbow bed's drift is measured over the last this many s")
    ap.add_argument("--r-cut", type=float, default=1.2,
                    help="neighbour cut-off in grain diameters (default 1.2)")


def main():
    return ir.analysis_main(__doc__, run, _args)


if __name__ == "__main__":
    main()
