#!/usr/bin/python3
"""make_grains.py: the grain positions of the settling-tube packs as CSV files for the case files
(cases/validation/settling_tube/pack_grains.csv, bed_grains.csv), the same doubles as the former
driver settling_tube.cpp computed (same formulas, same order of operations; repr prints each
double exactly).

  pack: 48 grains in 4 layers of 12 (a ring of 9 at radius D/2 - d/2 - 0.1 mm and a triangle of 3
        at radius 1.0175 d / sqrt 3, odd layers turned by 20 and 60 degrees), layer pitch
        12 V_p / (phi_p A), phi_p = 0.46, the pack's top d below the lid (L - floor - d), L = 256 mm;
  bed:  49 grains resting on the floor: 4 such layers at pitch 6.2 mm from floor + d/2 + 0.1 mm,
        and one on the axis above (the fluidised bed; it does not depend on the tube length).

  /usr/bin/python3 validation/settling_tube/make_grains.py     # rewrites both files
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "..", "cases", "validation", "settling_tube")
D, d, floor = 0.0254, 0.006, 0.004


def add_layer(xs, z, layer):
    r_ring = 0.5 * D - 0.5 * d - 1e-4
    r_tri = 1.0175 * d / math.sqrt(3.0)
    deg = math.pi / 180.0
    turn_ring, turn_tri = (layer % 2) * 20.0 * deg, (layer % 2) * 60.0 * deg
    for k in range(9):
        a = turn_ring + k * 40.0 * deg
        xs.append((r_ring * math.cos(a), r_ring * math.sin(a), z))
    for k in range(3):
        a = turn_tri + 30.0 * deg + k * 120.0 * deg
        xs.append((r_tri * math.cos(a), r_tri * math.sin(a), z))


def pack(length=0.256, phi_p=0.46):
    vp, area = math.pi * d * d * d / 6.0, math.pi * D * D / 4.0
    pitch = 12.0 * vp / (phi_p * area)
    top = length - floor - d
    xs = []
    for l in range(4):
        add_layer(xs, top - (3.5 - l) * pitch - 0.5 * pitch, l)
    return xs


def bed():
    r, pitch = 0.5 * d, 6.2e-3
    xs = []
    for l in range(4):
        add_layer(xs, floor + r + 1e-4 + l * pitch, l)
    xs.append((0.0, 0.0, floor + r + 1e-4 + 4 * pitch))
    return xs


def write(name, xs, what):
    with open(os.path.join(OUT, name), "w") as f:
        f.write("x,y,z\n")  # m; ids 0, 1, ... in this order; at rest, diameter particles.diameter
        for x in xs:
            f.write(",".join(repr(float(c)) for c in x) + "\n")
    print(f"{name}: {len(xs)} grains ({what})")


if __name__ == "__main__":
    write("pack_grains.csv", pack(), "the pack, phi_p = 0.46, 256 mm tube")
    write("bed_grains.csv", bed(), "the bed on the floor")
