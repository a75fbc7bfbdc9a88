"""The MAC face velocities of a run's time-averaged fluid (fluid_mean.vti), and their sampler:
the Python twin of src/analysis/mac_sampler (MacSampler), for post-processing a run folder.

fluid_mean.vti holds cell-centred means, each component the mean of the cell's two MAC faces
normal to it (docs/outputs.md). The face values are recovered exactly (to round-off) from them:
along each grid line a run of fluid cells is bounded by faces whose value is known, a closed
face (a fluid cell next to a solid one, or a wall face of the box) holds 0, so marching from
such a face, u_face(m + 1) = 2 u_cell(m) - u_face(m), gives every face of the run (from its
other end when it starts on an inflow or outflow face of the box; a run open at both ends, from
an inflow to an outflow face, cannot be recovered: ValueError). A run closed at both ends checks
itself: the march must end at 0 (`residual`).

The face states are those of src/grid/fluid_mask (FaceState): active between two fluid cells
or between a fluid cell and an outflow face of the box; inflow on an inflow face next to a fluid
cell; inactive (value 0) otherwise. The sampler is MacSampler's: component c at x trilinear on
its own staggered lattice, over the nodes that are not inactive, weights renormalised, the
returned weight the fluid share of the stencil (1 in the interior, < 1 within about h of the
wall, 0 where no node is fluid).

    field = MacField.from_image(read_vti("RUN/fluid_mean.vti"), inlet=(0, 0), outlet=(2, 1))
    u, w = field.velocity(points)       # (n, 3) m/s, (n,) weights
"""
import numpy as np

INACTIVE, ACTIVE, INFLOW = 0, 1, 2
GHOST = 2  # ghost layers of the solver's layout (grid::Grid, default 2): the clamp of the lattice


class MacField:
    """Face velocities u[c] (shape n + 1 along c, n along the others) and face states of a box
    of cells h from origin; `fluid` the cell mask (nx, ny, nz)."""

    def __init__(self, origin, h, n, faces, states, fluid, residual=0.0):
        self.origin = np.asarray(origin, float)
        self.h = float(h)
        self.n = tuple(int(v) for v in n)
        self.faces, self.states, self.fluid = faces, states, fluid
        self.residual = residual  # largest |march end| on runs closed at both ends, m/s

    # ------------------------------------------------------------------ construction
    @staticmethod
    def face_states(fluid, c, inlet=None, outlet=None):
        """States of the c-faces (n + 1 along c) of a cell mask fluid (nx, ny, nz): inlet and
        outlet are (axis, side) of the box's inflow and outflow faces (None: none)."""
        f = np.moveaxis(fluid, c, 0)
        n = f.shape[0]
        st = np.zeros((n + 1,) + f.shape[1:], np.int8)
        st[1:n] = np.where(f[:-1] & f[1:], ACTIVE, INACTIVE)
        for box, kind in ((inlet, INFLOW), (outlet, ACTIVE)):
            if box is None or box[0] != c:
                continue
            if box[1] == 0:
                st[0] = np.where(f[0], kind, INACTIVE)
            else:
                st[n] = np.where(f[n - 1], kind, INACTIVE)
        return np.moveaxis(st, 0, c)

    @classmethod
    def from_cells(cls, origin, h, cell_velocity, fluid, inlet=None, outlet=None):
        """From cell-centred velocities (nx, ny, nz, 3) and the fluid cell mask (nx, ny, nz)."""
        fluid = np.asarray(fluid, bool)
        n = fluid.shape
        faces, states = [], []
        residual = 0.0
        for c in range(3):
            st = np.moveaxis(cls.face_states(fluid, c, inlet, outlet), c, 0)
            uc = np.moveaxis(np.where(fluid, cell_velocity[..., c], 0.0), c, 0)
            fl = np.moveaxis(fluid, c, 0)
            m_n = uc.shape[0]
            # per cell: its run of fluid cells began on an open box face (inflow, outflow)
            run_open = np.zeros(fl.shape, bool)
            run_open[0] = fl[0] & (st[0] != INACTIVE)
            for m in range(1, m_n):
                run_open[m] = run_open[m - 1] & fl[m] & (st[m] != INACTIVE)
            if (run_open[m_n - 1] & (st[m_n] != INACTIVE)).any():
                raise ValueError(f"component {c}: a run of fluid cells open at both box faces "
                                 "(inflow and outflow): its faces cannot be recovered")
            fwd = np.zeros(st.shape)
            bwd = np.zeros(st.shape)
            for m in range(m_n):  # forward: from the closed low face of each run
                nxt = 2.0 * uc[m] - fwd[m]
                fwd[m + 1] = np.where(st[m + 1] != INACTIVE, nxt, 0.0)
                check = fl[m] & (st[m + 1] == INACTIVE) & ~run_open[m]
                if check.any():  # a run closed at both ends ends at 0
                    residual = max(residual, float(np.abs(nxt[check]).max()))
            for m in range(m_n - 1, -1, -1):  # backward: from the closed high face
                bwd[m] = np.where(st[m] != INACTIVE, 2.0 * uc[m] - bwd[m + 1], 0.0)
            open_face = np.zeros(st.shape, bool)  # face m: the high face of cell m - 1
            open_face[0] = run_open[0]
            open_face[1:] = run_open
            u = np.where(open_face, bwd, fwd)
            u = np.where(st == INACTIVE, 0.0, u)
            faces.append(np.moveaxis(u, 0, c))
            states.append(np.moveaxis(st, 0, c))
        return cls(origin, h, n, faces, states, fluid, residual)

    @classmethod
    def from_image(cls, img, inlet=None, outlet=None, velocity="mean_velocity",
                   fraction="mean_fluid_fraction"):
        """From an ImageData of ibdem.reader.read_vti (fluid_mean.vti: arrays (nz, ny, nx, ...));
        a cell is fluid where its fluid fraction is > 0."""
        vel = np.transpose(img.arrays[velocity], (2, 1, 0, 3))
        fluid = np.transpose(img.arrays[fraction], (2, 1, 0)) > 0.0
        return cls.from_cells(img.origin, float(img.spacing[0]), vel, fluid, inlet, outlet)

    # ------------------------------------------------------------------ sampling
    def _face(self, c, idx):
        """Values and states of c-faces at integer slots idx (k, 3), ghost slots inactive."""
        shape = self.faces[c].shape
        ok = np.ones(len(idx), bool)
        for a in range(3):
            ok &= (idx[:, a] >= 0) & (idx[:, a] < shape[a])
        v = np.zeros(len(idx))
        s = np.zeros(len(idx), np.int8)
        j = idx[ok]
        v[ok] = self.faces[c][j[:, 0], j[:, 1], j[:, 2]]
        s[ok] = self.states[c][j[:, 0], j[:, 1], j[:, 2]]
        return v, s

    def component(self, c, x):
        """MacSampler::component for points x (k, 3): (values, weights)."""
        x = np.atleast_2d(np.asarray(x, float))
        i0 = np.zeros((len(x), 3), np.int64)
        f = np.zeros((len(x), 3))
        for a in range(3):
            shift = 0.0 if a == c else 0.5
            q = (x[:, a] - self.origin[a]) / self.h - shift
            m = np.floor(q).astype(np.int64)
            m = np.clip(m, -GHOST, self.n[a] + GHOST - 2)
            i0[:, a] = m
            f[:, a] = np.clip(q - m, 0.0, 1.0)
        total = np.zeros(len(x))
        wsum = np.zeros(len(x))
        wout = np.zeros(len(x))
        for dk in (0, 1):
            for dj in (0, 1):
                for di in (0, 1):
                    idx = i0 + np.array([di, dj, dk])
                    w = ((f[:, 0] if di else 1.0 - f[:, 0]) * (f[:, 1] if dj else 1.0 - f[:, 1])
                         * (f[:, 2] if dk else 1.0 - f[:, 2]))
                    v, s = self._face(c, idx)
                    out = s == INACTIVE
                    wout += np.where(out, w, 0.0)
                    total += np.where(out, 0.0, w * v)
                    wsum += np.where(out, 0.0, w)
        weight = np.where(wsum <= 0.0, 0.0,
                          np.where(wout == 0.0, 1.0, np.clip(1.0 - wout, 0.0, 1.0)))
        value = np.where(wsum > 0.0, total / np.where(wsum > 0.0, wsum, 1.0), 0.0)
        return value, weight

    def velocity(self, x):
        """MacSampler::velocity for points x (k, 3): (u (k, 3), weight = the smallest of the
        three components')."""
        x = np.atleast_2d(np.asarray(x, float))
        u = np.zeros((len(x), 3))
        w = np.ones(len(x))
        for c in range(3):
            u[:, c], wc = self.component(c, x)
            w = np.minimum(w, wc)
        return u, w

    def cell_centre(self, i, j, k):
        return self.origin + (np.array([i, j, k], float) + 0.5) * self.h
