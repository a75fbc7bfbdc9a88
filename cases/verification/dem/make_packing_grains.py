#!/usr/bin/python3
"""make_packing_grains.py: the 300 initial grain positions of the elbow packing
(elbow_packing.toml), the same as the LIGGGHTS peer run's (../shared/peers/liggghts-elbow/
2_elbow_packing/make_initial.py, seed 20240611: grains placed from the inlet along the
centreline on rotated cross-section patterns, >= 0.2 mm apart, >= 0.5 mm from the wall and the
inlet cap, at rest), written as elbow_packing_grains.csv (x, y, z in m, 9 significant digits as
that script writes its initial_positions.csv and init.data).

  /usr/bin/python3 cases/verification/dem/make_packing_grains.py [--peers ../shared/peers]
"""
import argparse
import os
import sys

sys.dont_write_bytecode = True  # nothing written into the peers folder

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..", "..")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--peers", default=os.path.join(ROOT, "..", "shared", "peers"),
                    help="the peers folder holding liggghts-elbow/")
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--seed", type=int, default=20240611)
    a = ap.parse_args()
    sys.path.insert(0, os.path.join(a.peers, "liggghts-elbow", "2_elbow_packing"))
    sys.path.insert(0, os.path.join(a.peers, "liggghts-elbow", "geometry"))
    import make_initial  # noqa: E402  (the peer's placement, unchanged)
    pts = make_initial.place(a.n, a.seed)
    out = os.path.join(HERE, "elbow_packing_grains.csv")
    with open(out, "w") as f:
        f.write("x,y,z\n")
        for q in pts:
            f.write("%.9e,%.9e,%.9e\n" % q)
    print(f"{out}: {len(pts)} grains, highest centre z = {max(q[2] for q in pts):.4f} m")


if __name__ == "__main__":
    main()
