"""The pipes and points shared by the Python and the C++ geometry tests.

`PIPES` mirrors tests/unit/geometry/python_points_test.cpp (the same specs, by name);
`points(name)` draws the query points of a pipe (fixed seed) and `table()` the rows of
data/pipe_points.csv: the Python answers, which the C++ test compares with PipePath::query and
test_pipe.py with a fresh evaluation. Regenerate the file with
`/usr/bin/python3 -m ibdem.tests.pipe_cases` (from python/) after a deliberate change.
"""
import os

import numpy as np

from ibdem.pipe import PipeGeometry

PIPES = {
    # the paper's elbow (PipeSpec::paper_elbow)
    "elbow": dict(diameter=0.0254, origin=[0, 0, 0], direction=[1, 0, 0],
                  path=[{"straight": 0.0635}, {"bend": 90.0, "radius": 0.0254,
                                               "toward": [0, 0, 1]}, {"straight": 0.127}]),
    # an oblique S-bend: straight, 60 degrees one way, 120 degrees another, straight
    "s_bend": dict(diameter=0.02, origin=[0.01, -0.02, 0.03], direction=[1, 1, 0],
                   path=[{"straight": 0.05}, {"bend": 60.0, "radius": 0.04, "toward": [0, 0, 1]},
                         {"bend": 120.0, "radius": 0.03, "toward": [0, 1, -1]},
                         {"straight": 0.02}]),
    # a path that starts and ends with a bend (rays beyond both ends)
    "bends_only": dict(diameter=0.01, origin=[0, 0, 0], direction=[0, 0, 1],
                       path=[{"bend": 45.0, "radius": 0.02, "toward": [1, 0, 0]},
                             {"bend": 200.0, "radius": 0.025, "toward": [0, 1, 0]}]),
}

N_POINTS = 300


def geometry(name):
    p = PIPES[name]
    return PipeGeometry(p["diameter"], p["origin"], p["direction"], p["path"])


def points(name):
    """N_POINTS points: half near the wall (|d - R| < R/2 about random centreline points), the
    rest in the bounding box of the centreline grown by 2 D (ends included)."""
    g = geometry(name)
    rng = np.random.default_rng(20261220)
    s = rng.uniform(-0.1 * g.length, 1.1 * g.length, N_POINTS // 2)
    c, _ = g.centreline(np.clip(s, 0, g.length))
    dirs = rng.normal(size=(len(s), 3))
    dirs /= np.linalg.norm(dirs, axis=1)[:, None]
    near = c + dirs * g.radius * rng.uniform(0.5, 1.5, len(s))[:, None]
    cl, _ = g.centreline(np.linspace(0, g.length, 200))
    lo, hi = cl.min(axis=0) - 2 * g.diameter, cl.max(axis=0) + 2 * g.diameter
    box = rng.uniform(lo, hi, (N_POINTS - len(s), 3))
    return np.vstack([near, box])


HEADER = ["pipe", "x", "y", "z", "s", "signed_distance", "segment", "inside"]


def table():
    rows = []
    for name in PIPES:
        g = geometry(name)
        x = points(name)
        s, sd, k = g.query(x)
        ins = g.inside(x)
        for i in range(len(x)):
            rows.append([name, *(repr(float(v)) for v in x[i]), repr(float(s[i])),
                         repr(float(sd[i])), str(int(k[i])), str(int(ins[i]))])
    return rows


PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "pipe_points.csv")

if __name__ == "__main__":
    with open(PATH, "w") as f:
        f.write(",".join(HEADER) + "\n")
        for r in table():
            f.write(",".join(r) + "\n")
    print(f"wrote {PATH}")
