"""Pipe sections: the velocity of a MAC field (ibdem.mac_sampler.MacField) on cross-sections of
the pipe: the Python twin of src/analysis/pipe_sections (the same frames, stations, sample
points and summaries), for post-processing a run folder.

Section frame at arc length s (ibdem.pipe.PipeGeometry.section_frame): centre c(s), tangent t,
e_bend = t x b / |t x b| (b the first bend's plane normal: toward the outer wall of the bend),
e_across = t x e_bend; a point of the section is c + a e_bend + b e_across, |(a, b)| < R.
"""
import numpy as np


def elbow_profile_stations(pipe):
    """The stations of the elbow-flow validation: x = 1.5 D and 2.4 D from the inlet, the elbow
    exit (the end of the first bend), and 1, 2, 4 D after it: [(name, s), ...]."""
    D = pipe.diameter
    b = pipe.bend_range()
    if b is None:
        raise ValueError("the pipe has no bend")
    exit_s = b[1]
    return [("x=1.5D", 1.5 * D), ("x=2.4D", 2.4 * D), ("exit", exit_s),
            ("exit+1D", exit_s + 1.0 * D), ("exit+2D", exit_s + 2.0 * D),
            ("exit+4D", exit_s + 4.0 * D)]


def sample_diameters(pipe, field, s, n):
    """Axial velocity on the two diameters of the section at s, n points each at
    r_m = -R + (m + 1/2) D / n: {"frame": (c, t, e_bend, e_across), "bend_plane": {...},
    "across": {...}}, each {"r", "x", "axial", "weight"}."""
    c, t, eb, ea = pipe.section_frame(s)
    R = pipe.radius
    out = {"frame": (c, t, eb, ea)}
    for name, e in (("bend_plane", eb), ("across", ea)):
        r = -R + (np.arange(n) + 0.5) * 2.0 * R / n
        x = c[None, :] + r[:, None] * e[None, :]
        u, w = field.velocity(x)
        out[name] = {"r": r, "x": x, "axial": u @ t, "weight": w}
    return out


def sample_secondary(pipe, field, s, n):
    """In-plane velocity over the section at s on an n x n grid of section coordinates
    a_i, b_j = -R + (i + 1/2) D / n (index m = i + n j): dict of arrays a, b, x, u_bend,
    u_across, u_axial, weight, inside (points with a^2 + b^2 >= R^2 outside: zeros)."""
    c, t, eb, ea = pipe.section_frame(s)
    R = pipe.radius
    q = -R + (np.arange(n) + 0.5) * 2.0 * R / n
    a = np.tile(q, n)
    b = np.repeat(q, n)
    x = c[None, :] + a[:, None] * eb[None, :] + b[:, None] * ea[None, :]
    inside = a * a + b * b < R * R
    u = np.zeros((len(a), 3))
    w = np.zeros(len(a))
    if inside.any():
        u[inside], w[inside] = field.velocity(x[inside])
    zero = ~inside
    out = {"frame": (c, t, eb, ea), "n": n, "a": a, "b": b, "x": x, "inside": inside,
           "u_bend": u @ eb, "u_across": u @ ea, "u_axial": u @ t, "weight": w}
    for k in ("u_bend", "u_across", "u_axial"):
        out[k][zero] = 0.0
    return out


def summarize(flow, min_weight=0.0):
    """Strength of the secondary flow over the inside points with weight >= min_weight (and
    > 0): max in-plane speed and where (a, b), mean in-plane speed, mean axial velocity,
    points counted."""
    ok = flow["inside"] & (flow["weight"] >= min_weight) & (flow["weight"] > 0.0)
    r = {"max_speed": 0.0, "a_at_max": 0.0, "b_at_max": 0.0, "mean_speed": 0.0,
         "mean_axial": 0.0, "points": int(ok.sum())}
    if not ok.any():
        return r
    idx = np.flatnonzero(ok)
    sp = np.hypot(flow["u_bend"][idx], flow["u_across"][idx])
    k = int(np.argmax(sp))  # the first of the largest, as the C++ loop (strictly greater)
    r.update(max_speed=float(sp[k]), a_at_max=float(flow["a"][idx[k]]),
             b_at_max=float(flow["b"][idx[k]]),
             mean_speed=float(sp.sum() / len(idx)),
             mean_axial=float(flow["u_axial"][idx].sum() / len(idx)))
    return r
