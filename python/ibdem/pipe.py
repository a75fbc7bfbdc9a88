"""The pipe of a run in Python: centreline of straight and bend segments ([pipe] of case.toml,
docs/case-file.md), nearest centreline point, pipe outline in a plane, cross-section frames.

Same construction as src/geometry/pipe_path (DESIGN §2): the centreline starts at pipe.origin
along pipe.direction; { straight = L } goes straight for L; { bend = angle_deg, radius = Rc,
toward = w } turns by the angle on a circle of radius Rc whose centre lies at Rc n0 from the
start, n0 the unit component of w normal to the incoming tangent t0. The paper's elbow: 2.5 D
along +x from the origin, a 90 degree bend of Rc = 1 D up to +z (centre (0.0635, 0, 0.0254)),
5 D straight up; D = 25.4 mm.

Cross-section frame (as src/analysis/pipe_sections.hpp): tangent t, e_bend = t x b / |t x b|
with b = t0 x n0 of the first bend (toward the bend's outer wall), e_across = t x e_bend. For the
paper's elbow e_bend = -z in the horizontal leg, +x in the vertical leg; e_across = +y.
"""
import math

import numpy as np


def _unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


class Segment:
    def __init__(self, kind, s0, length, p0, t0, **kw):
        self.kind, self.s0, self.length, self.p0, self.t0 = kind, s0, length, p0, t0
        self.__dict__.update(kw)

    def point(self, u):
        """Centreline point and tangent at local arc length u in [0, length]."""
        u = np.asarray(u, float)[..., None]
        if self.kind == "straight":
            return self.p0 + u * self.t0, np.broadcast_to(self.t0, u.shape[:-1] + (3,))
        phi = u / self.rc
        p = self.centre - self.rc * np.cos(phi) * self.n0 + self.rc * np.sin(phi) * self.t0
        t = np.sin(phi) * self.n0 + np.cos(phi) * self.t0
        return p, t

    def nearest(self, x):
        """Local arc length u of the nearest centreline point of this segment to points x."""
        rel = x - (self.p0 if self.kind == "straight" else self.centre)
        if self.kind == "straight":
            return np.clip(rel @ self.t0, 0.0, self.length)
        a = rel @ (-self.n0)
        b = rel @ self.t0
        phi = np.arctan2(b, a)
        # angles beyond the bend's range map to the nearer end
        phi = np.where(phi < -0.5 * (2 * math.pi - self.angle), phi + 2 * math.pi, phi)
        return np.clip(phi, 0.0, self.angle) * self.rc


class PipeGeometry:
    def __init__(self, diameter, origin, direction, path):
        self.diameter = float(diameter)
        self.radius = 0.5 * self.diameter
        p = np.asarray(origin, float)
        t = _unit(direction)
        s = 0.0
        self.segments = []
        self.bend_normal = None
        for item in path:
            if "straight" in item:
                L = float(item["straight"])
                self.segments.append(Segment("straight", s, L, p.copy(), t.copy()))
                p = p + L * t
            else:
                ang = math.radians(float(item["bend"]))
                rc = float(item.get("radius", self.diameter))
                w = np.asarray(item.get("toward", [0.0, 0.0, 1.0]), float)
                n0 = _unit(w - (w @ t) * t)
                seg = Segment("bend", s, ang * rc, p.copy(), t.copy(), rc=rc, angle=ang, n0=n0,
                              centre=p + rc * n0)
                self.segments.append(seg)
                if self.bend_normal is None:
                    self.bend_normal = _unit(np.cross(t, n0))
                p, t = seg.point(seg.length)
                p, t = np.asarray(p), _unit(t)
            s += self.segments[-1].length
        self.length = s
        self.outlet = p

    @classmethod
    def from_case(cls, case):
        pipe = case.get("pipe", {})
        path = pipe.get("path") or [
            {"straight": 0.0635}, {"bend": 90.0, "radius": 0.0254, "toward": [0, 0, 1]},
            {"straight": 0.127}]
        return cls(pipe.get("diameter", 0.0254), pipe.get("origin", [0, 0, 0]),
                   pipe.get("direction", [1, 0, 0]), path)

    # --- queries ---------------------------------------------------------------------------
    def centreline(self, s):
        """Centreline points and unit tangents at arc lengths s (clamped to [0, length])."""
        s = np.atleast_1d(np.asarray(s, float))
        p = np.zeros(s.shape + (3,))
        t = np.zeros(s.shape + (3,))
        for seg in self.segments:
            m = (s >= seg.s0) & (s <= seg.s0 + seg.length) if seg is not self.segments[-1] \
                else s >= seg.s0
            if seg is self.segments[0]:
                m |= s < seg.s0
            if m.any():
                pp, tt = seg.point(np.clip(s[m] - seg.s0, 0.0, seg.length))
                p[m], t[m] = pp, tt
        return p, t

    def locate(self, x):
        """For points x (n, 3): arc length s of the nearest centreline point, distance r from
        the centreline, and the index of the segment holding that point."""
        x = np.atleast_2d(np.asarray(x, float))
        best_d = np.full(len(x), np.inf)
        best_s = np.zeros(len(x))
        best_k = np.zeros(len(x), int)
        for k, seg in enumerate(self.segments):
            u = seg.nearest(x)
            c, _ = seg.point(u)
            d = np.linalg.norm(x - c, axis=1)
            better = d < best_d
            best_d[better], best_s[better], best_k[better] = d[better], seg.s0 + u[better], k
        return best_s, best_d, best_k

    def query(self, x):
        """The wall query of src/geometry/pipe_path (PipePath::query) for points x (n, 3):
        arc length s of the nearest point of the *extended* centreline (the end tangents
        continued straight beyond the inlet and the outlet: s < 0 before the inlet, s > length
        past the outlet), the signed wall distance |x - c(s)| - R (negative inside) and the
        segment index (-1 before the inlet, len(segments) past the outlet). Inside the pipe,
        between its end planes, s and the distance equal locate()'s."""
        x = np.atleast_2d(np.asarray(x, float))
        s, d, k = self.locate(x)
        n = len(self.segments)
        first, last = self.segments[0], self.segments[-1]
        p_end, t_end = last.point(last.length)
        p_end, t_end = np.asarray(p_end).reshape(3), np.asarray(t_end).reshape(3)
        # the rays beyond the ends (a straight end segment is itself extended)
        for p0, t0, sign, seg_index, s_at in ((first.p0, first.t0, -1.0, -1, 0.0),
                                              (p_end, t_end, 1.0, n, self.length)):
            tau = np.maximum(sign * ((x - p0) @ t0), 0.0)
            c = p0 + (sign * tau)[:, None] * t0
            dr = np.linalg.norm(x - c, axis=1)
            better = (dr < d) & (tau > 0.0)
            d[better] = dr[better]
            s[better] = s_at + sign * tau[better]
            k[better] = seg_index
        return s, d - self.radius, k

    def inside(self, x):
        """Points inside the pipe: within R of the centreline and between the inlet and the
        outlet planes."""
        x = np.atleast_2d(np.asarray(x, float))
        s, d, k = self.locate(x)
        first, last = self.segments[0], self.segments[-1]
        _, t_end = last.point(last.length)
        ok = d < self.radius
        ok &= ~((k == 0) & ((x - first.p0) @ first.t0 < 0.0))
        ok &= ~((k == len(self.segments) - 1) &
                ((x - self.outlet) @ np.asarray(t_end).reshape(3) > 0.0))
        return ok

    def section_frame(self, s):
        """(centre, tangent, e_bend, e_across) of the cross-section at arc length s."""
        c, t = self.centreline([s])
        c, t = c[0], t[0]
        b = self.bend_normal if self.bend_normal is not None else np.array([0.0, 1.0, 0.0])
        eb = np.cross(t, b)
        if np.linalg.norm(eb) < 1e-9:
            eb = np.cross(t, [0.0, 1.0, 0.0])
        eb = _unit(eb)
        return c, t, eb, np.cross(t, eb)

    def inlet_frame(self):
        """(t, e1, e2) at the inlet as PipePath::inlet_frame: e2 = unit component of +z normal
        to t (of the first bend's toward if the inlet is vertical), e1 = e2 x t."""
        seg0 = self.segments[0]
        t = seg0.t0
        z = np.array([0.0, 0.0, 1.0])
        up = z - (z @ t) * t
        if np.linalg.norm(up) < 1e-9:
            up = np.cross(t, [1.0, 0.0, 0.0]) if abs(t[0]) < 0.9 else np.cross(t, [0, 1.0, 0])
            for seg in self.segments:
                if seg.kind == "bend":
                    w = seg.n0 - (seg.n0 @ t) * t
                    if np.linalg.norm(w) > 1e-9:
                        up = w
                    break
        e2 = _unit(up)
        return t, np.cross(e2, t), e2

    def bend_range(self):
        """(s0, s1) of the first bend segment, or None."""
        for seg in self.segments:
            if seg.kind == "bend":
                return seg.s0, seg.s0 + seg.length
        return None

    def last_straight(self):
        """(s0, s1) of the last segment if it is straight (the paper's vertical leg), or None."""
        seg = self.segments[-1]
        return (seg.s0, seg.s0 + seg.length) if seg.kind == "straight" else None

    # --- drawing ---------------------------------------------------------------------------
    def outline_xz(self, n=400):
        """The two wall lines of the pipe in the plane y = 0 (the bend plane of the paper's
        elbow) as (x, z) arrays, and the inlet/outlet end lines: wall = c +- R n, n the in-plane
        normal of the tangent (for a pipe lying in y = 0 this is the exact wall section)."""
        s = np.linspace(0.0, self.length, n)
        c, t = self.centreline(s)
        nrm = np.column_stack([-t[:, 2], np.zeros(len(s)), t[:, 0]])
        ln = np.linalg.norm(nrm, axis=1)
        ln[ln < 1e-12] = 1.0
        nrm /= ln[:, None]
        w1 = c + self.radius * nrm
        w2 = c - self.radius * nrm
        return (w1[:, [0, 2]], w2[:, [0, 2]])

    def draw_xz(self, ax, color="k", lw=1.0):
        w1, w2 = self.outline_xz()
        ax.plot(w1[:, 0], w1[:, 1], color=color, lw=lw)
        ax.plot(w2[:, 0], w2[:, 1], color=color, lw=lw)
        for k in (0, -1):
            ax.plot([w1[k, 0], w2[k, 0]], [w1[k, 1], w2[k, 1]], color=color, lw=0.5 * lw,
                    ls="--")
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
