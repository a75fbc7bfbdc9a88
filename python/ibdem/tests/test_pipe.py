"""ibdem.pipe: closed forms of the paper's elbow, locate() == query() inside the pipe, and the
shared points of data/pipe_points.csv (compared with the C++ PipePath by
tests/unit/geometry/python_points_test.cpp) reproduced by the current code (1e-13 m)."""
import csv
import math
import unittest

import numpy as np

from ibdem.pipe import PipeGeometry
from ibdem.tests import pipe_cases


class PipeTest(unittest.TestCase):
    def test_elbow_closed_forms(self):
        g = PipeGeometry.from_case({})
        D = 0.0254
        self.assertAlmostEqual(g.length, 2.5 * D + 0.5 * math.pi * D + 5 * D, places=15)
        np.testing.assert_allclose(g.outlet, [3.5 * D, 0, 6 * D], atol=1e-15)
        s, d, k = g.locate([[0.0635, 0.0, 0.0254]])  # the bend's centre: distance Rc
        self.assertAlmostEqual(d[0], D, places=14)
        s, sd, k = g.query([[-0.01, 0.0, 0.005]])  # before the inlet: the extended axis
        self.assertAlmostEqual(s[0], -0.01, places=15)
        self.assertAlmostEqual(sd[0], 0.005 - D / 2, places=15)
        self.assertEqual(k[0], -1)

    def test_locate_equals_query_inside(self):
        for name in pipe_cases.PIPES:
            g = pipe_cases.geometry(name)
            x = pipe_cases.points(name)
            ins = g.inside(x)
            s0, d0, _ = g.locate(x)
            s1, sd1, _ = g.query(x)
            np.testing.assert_allclose(s0[ins], s1[ins], atol=1e-13)
            np.testing.assert_allclose(d0[ins] - g.radius, sd1[ins], atol=1e-13)

    def test_shared_points_file_is_current(self):
        with open(pipe_cases.PATH) as f:
            stored = list(csv.reader(f))[1:]
        fresh = pipe_cases.table()
        self.assertEqual(len(stored), len(fresh))
        for a, b in zip(stored, fresh):
            self.assertEqual(a[0], b[0])
            np.testing.assert_allclose([float(v) for v in a[1:6]], [float(v) for v in b[1:6]],
                                       atol=1e-13)
            self.assertEqual(a[6:], b[6:])


if __name__ == "__main__":
    unittest.main()
