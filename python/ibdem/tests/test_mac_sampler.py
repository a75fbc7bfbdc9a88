"""ibdem.mac_sampler: the MAC faces come back from their cell-centred means (round-off), and the
sampler interpolates a linear field exactly where its stencil is all fluid, with weight 1, and
renormalises next to the wall (weight < 1)."""
import unittest

import numpy as np

from ibdem.mac_sampler import ACTIVE, INACTIVE, INFLOW, MacField


def tube(n=(12, 10, 10), h=1.0):
    """A square duct along x: fluid where |y|, |z| < 3.5 h around the box centre; inflow at
    x low, outflow at x high."""
    c = np.array(n, float) * h / 2
    yc = (np.arange(n[1]) + 0.5) * h - c[1]
    zc = (np.arange(n[2]) + 0.5) * h - c[2]
    fl = (np.abs(yc)[None, :, None] < 3.5 * h) & (np.abs(zc)[None, None, :] < 3.5 * h)
    return np.broadcast_to(fl, n).copy()


class MacSamplerTest(unittest.TestCase):
    def test_faces_recovered_from_cell_means(self):
        rng = np.random.default_rng(1)
        fluid = tube()
        fluid[-1] = False  # the duct closed before the box's x high face
        n = fluid.shape
        faces = []
        for c in range(3):
            st = MacField.face_states(fluid, c, inlet=(0, 0))
            u = np.where(st != INACTIVE, rng.normal(size=st.shape), 0.0)
            faces.append(u)
            if c == 0:
                self.assertTrue((st[0][fluid[0]] == INFLOW).all())
                self.assertTrue((st[1][fluid[0]] == ACTIVE).all())
        cells = np.zeros(n + (3,))
        for c in range(3):
            lo = [slice(None)] * 3
            hi = [slice(None)] * 3
            lo[c], hi[c] = slice(0, n[c]), slice(1, n[c] + 1)
            cells[..., c] = np.where(fluid, 0.5 * (faces[c][tuple(lo)] + faces[c][tuple(hi)]), 0)
        f = MacField.from_cells([0, 0, 0], 1.0, cells, fluid, inlet=(0, 0))
        for c in range(3):
            np.testing.assert_allclose(f.faces[c], faces[c], atol=1e-12)
        self.assertLess(f.residual, 1e-12)
        # open at both ends (inflow to outflow): refused
        with self.assertRaises(ValueError):
            MacField.from_cells([0, 0, 0], 1.0, cells, tube(), inlet=(0, 0), outlet=(0, 1))

    def test_linear_field_exact_inside_and_weights(self):
        fluid = np.ones((8, 8, 8), bool)
        fluid[:, :, 0] = False  # a solid layer at z low
        h = 0.5
        f_lin = lambda x: 0.3 + 2.0 * x[..., 0] - 1.0 * x[..., 1] + 0.5 * x[..., 2]
        faces, states = [], []
        for c in range(3):
            st = MacField.face_states(fluid, c)
            idx = np.indices(st.shape).astype(float)
            pos = (idx + 0.5) * h
            pos[c] -= 0.5 * h
            u = np.where(st != INACTIVE, f_lin(np.moveaxis(pos, 0, -1)), 0.0)
            faces.append(u)
            states.append(st)
        m = MacField([0, 0, 0], h, fluid.shape, faces, states, fluid)
        x = np.array([[2.1, 1.7, 2.3], [1.9, 2.2, 1.6]])
        u, w = m.velocity(x)
        np.testing.assert_allclose(u, np.stack([f_lin(x)] * 3, axis=1), atol=1e-13)
        np.testing.assert_array_equal(w, [1.0, 1.0])
        _, w_wall = m.velocity([[2.0, 2.0, 0.6]])  # next to the solid layer
        self.assertLess(w_wall[0], 1.0)


if __name__ == "__main__":
    unittest.main()
